// The job runner with /bin/sh as the executable: order, skipping, reuse,
// reruns and all-or-nothing stdout files.
#include "reproduce/runner.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "motiongen/mocap/error.h"

namespace motiongen::reproduce {
namespace {

namespace fs = std::filesystem;

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("motiongen-runner-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    settings_.executable = "/bin/sh";
    settings_.dir = dir_.string();
    settings_.parallel = 2;
    settings_.build_files = {build_file()};
    std::ofstream(build_file()) << "build 1";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string build_file() const { return path("build-id"); }
  // A job running `script` in /bin/sh, done when `creates` exists.
  Job sh(const std::string& name, const std::string& script, const std::string& creates = {},
         std::vector<std::string> after = {}) const {
    Job job;
    job.name = name;
    job.title = name;
    job.args = {"-c", "cd " + dir_.string() + " && " + script};
    job.creates = creates.empty() ? "" : path(creates);
    job.after = std::move(after);
    return job;
  }
  static std::string read(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
  RunSettings settings_;
};

TEST(JobStatus, Names) {
  EXPECT_STREQ(job_status_name(JobStatus::pending), "pending");
  EXPECT_STREQ(job_status_name(JobStatus::running), "running");
  EXPECT_STREQ(job_status_name(JobStatus::done), "done");
  EXPECT_STREQ(job_status_name(JobStatus::reused), "reused");
  EXPECT_STREQ(job_status_name(JobStatus::failed), "failed");
  EXPECT_STREQ(job_status_name(JobStatus::skipped), "skipped");
  EXPECT_TRUE(succeeded(JobStatus::reused));
  EXPECT_FALSE(succeeded(JobStatus::skipped));
  EXPECT_TRUE(missing(JobStatus::failed));
  EXPECT_FALSE(missing(JobStatus::done));
}

TEST_F(RunnerTest, RunsDependenciesFirst) {
  // Listed before what it waits for; fails unless a.txt is already there.
  std::vector<Job> jobs = {sh("b", "test -f a.txt && cat a.txt > b.txt", "b.txt", {"c", "a"}),
                           sh("a", "sleep 0.2; echo first > a.txt", "a.txt"), sh("c", "echo c > c.txt", "c.txt")};
  run_jobs(jobs, settings_);
  for (const Job& job : jobs) EXPECT_EQ(job.status, JobStatus::done) << job.name;
  EXPECT_EQ(read(path("b.txt")), "first\n");
}

TEST_F(RunnerTest, AFailingJobSkipsItsDependants) {
  std::vector<Job> jobs = {sh("a", "exit 3"), sh("b", "echo b > b.txt", "b.txt", {"a"}),
                           sh("c", "echo c > c.txt", "c.txt", {"b"}), sh("d", "echo d > d.txt", "d.txt")};
  run_jobs(jobs, settings_);
  EXPECT_EQ(jobs[0].status, JobStatus::failed);
  EXPECT_EQ(jobs[1].status, JobStatus::skipped);
  EXPECT_EQ(jobs[2].status, JobStatus::skipped);
  EXPECT_EQ(jobs[3].status, JobStatus::done);
  EXPECT_FALSE(fs::exists(path("b.txt")));
  EXPECT_FALSE(fs::exists(path("logs/a.cmd"))) << "a failed job's command is not recorded";
}

TEST_F(RunnerTest, ExitZeroWithoutItsOutputIsAFailure) {
  std::vector<Job> jobs = {sh("a", "true", "never.txt")};
  run_jobs(jobs, settings_);
  EXPECT_EQ(jobs[0].status, JobStatus::failed);
}

TEST_F(RunnerTest, ReusesWhenTheCommandIsUnchangedAndRerunsWhenItChanged) {
  std::vector<Job> jobs = {sh("a", "echo run >> count.txt; echo x > a.txt", "a.txt")};
  run_jobs(jobs, settings_);
  ASSERT_EQ(jobs[0].status, JobStatus::done);
  std::vector<Job> again = {sh("a", "echo run >> count.txt; echo x > a.txt", "a.txt")};
  run_jobs(again, settings_);
  EXPECT_EQ(again[0].status, JobStatus::reused);
  EXPECT_EQ(read(path("count.txt")), "run\n");
  std::vector<Job> changed = {sh("a", "echo run >> count.txt; echo y > a.txt", "a.txt")};
  run_jobs(changed, settings_);
  EXPECT_EQ(changed[0].status, JobStatus::done);
  EXPECT_EQ(read(path("count.txt")), "run\nrun\n");
  EXPECT_EQ(read(path("a.txt")), "y\n");
}

TEST_F(RunnerTest, ReusesNothingWhenForced) {
  std::vector<Job> jobs = {sh("a", "echo x > a.txt", "a.txt")};
  run_jobs(jobs, settings_);
  settings_.force = true;
  std::vector<Job> again = {sh("a", "echo x > a.txt", "a.txt")};
  run_jobs(again, settings_);
  EXPECT_EQ(again[0].status, JobStatus::done);
}

TEST_F(RunnerTest, ANewBuildRerunsResultsButKeepsModels) {
  auto plan = [&](const std::string& key) {
    std::vector<Job> jobs = {sh("model", "echo m > model.txt", "model.txt"),
                             sh("result", "echo r > result.txt", "result.txt", {"model"})};
    jobs[0].keep_across_builds = true;
    jobs[0].reuse_key = key;
    return jobs;
  };
  std::vector<Job> first = plan("recipe 1\n");
  run_jobs(first, settings_);
  ASSERT_EQ(first[1].status, JobStatus::done);
  fs::last_write_time(build_file(), fs::last_write_time(build_file()) + std::chrono::seconds(5));  // a rebuild
  std::vector<Job> rebuilt = plan("recipe 1\n");
  run_jobs(rebuilt, settings_);
  EXPECT_EQ(rebuilt[0].status, JobStatus::reused);
  EXPECT_EQ(rebuilt[1].status, JobStatus::done);
  std::vector<Job> new_recipe = plan("recipe 2\n");
  run_jobs(new_recipe, settings_);
  EXPECT_EQ(new_recipe[0].status, JobStatus::done);
}

TEST_F(RunnerTest, StdoutFileIsWrittenWholeOrNotAtAll) {
  Job ok = sh("ok", "echo '{\"a\": 1}'");
  ok.stdout_file = ok.creates = path("ok.json");
  Job broken = sh("broken", "echo partial; exit 1");
  broken.stdout_file = broken.creates = path("broken.json");
  std::ofstream(broken.stdout_file) << "an earlier result";
  std::vector<Job> jobs = {ok, broken};
  run_jobs(jobs, settings_);
  EXPECT_EQ(jobs[0].status, JobStatus::done);
  EXPECT_EQ(read(path("ok.json")), "{\"a\": 1}\n");
  EXPECT_EQ(jobs[1].status, JobStatus::failed);
  EXPECT_FALSE(fs::exists(path("broken.json"))) << "a rerun job's old output is not trusted";
  EXPECT_FALSE(fs::exists(path("broken.json.tmp")));
  EXPECT_FALSE(fs::exists(path("ok.json.tmp")));
  EXPECT_TRUE(fs::exists(path("logs/ok.cmd")));
  EXPECT_FALSE(fs::exists(path("logs/ok.cmd.pending")));
}

// run_jobs in a child process (its own process group), SIGKILLed with its
// jobs once `started` exists: the runner killed in the middle of a job.
void run_and_kill(std::vector<Job> jobs, const RunSettings& settings, const std::string& started) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::setpgid(0, 0);
    try {
      run_jobs(jobs, settings);
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  ::setpgid(child, child);
  for (int i = 0; i < 1000 && !fs::exists(started); ++i) ::usleep(10000);
  ASSERT_TRUE(fs::exists(started));
  ::kill(-child, SIGKILL);
  ::waitpid(child, nullptr, 0);
}

TEST_F(RunnerTest, AJobKilledMidwayIsNotReused) {
  // Its output appears before the job is done (like a folder of files); with
  // the file `slow` present it is killed in between.
  const auto job = [&] {
    return sh("a", "echo part > a.txt; if [ -f slow ]; then touch started; sleep 30; fi; echo rest >> a.txt", "a.txt");
  };
  std::vector<Job> first = {job()};
  run_jobs(first, settings_);
  ASSERT_TRUE(fs::exists(path("logs/a.cmd")));
  std::ofstream(path("slow")) << "";
  RunSettings forced = settings_;
  forced.force = true;
  run_and_kill({job()}, forced, path("started"));
  EXPECT_EQ(read(path("a.txt")), "part\n");
  EXPECT_FALSE(fs::exists(path("logs/a.cmd"))) << "the record of the earlier run vouches for nothing now";
  fs::remove(path("slow"));
  std::vector<Job> again = {job()};
  run_jobs(again, settings_);
  EXPECT_EQ(again[0].status, JobStatus::done);
  EXPECT_EQ(read(path("a.txt")), "part\nrest\n");
}

TEST_F(RunnerTest, AStdoutJobKilledMidwayLeavesNoResult) {
  Job job = sh("r", "echo '{\"a\":'; touch started; sleep 30; echo '1}'");
  job.stdout_file = job.creates = path("r.json");
  run_and_kill({job}, settings_, path("started"));
  EXPECT_FALSE(fs::exists(path("r.json")));
  EXPECT_FALSE(fs::exists(path("logs/r.cmd")));
  Job quick = sh("r", "echo '{\"a\":1}'");
  quick.stdout_file = quick.creates = path("r.json");
  std::vector<Job> again = {quick};
  run_jobs(again, settings_);
  EXPECT_EQ(again[0].status, JobStatus::done);
  EXPECT_EQ(read(path("r.json")), "{\"a\":1}\n");
}

TEST_F(RunnerTest, StderrGoesToTheLog) {
  std::vector<Job> jobs = {sh("a", "echo oops >&2; echo x > a.txt", "a.txt")};
  run_jobs(jobs, settings_);
  EXPECT_EQ(read(path("logs/a.log")), "oops\n");
}

TEST_F(RunnerTest, UnknownDependencyOrCycleThrows) {
  std::vector<Job> unknown = {sh("a", "true", "", {"nothing"})};
  EXPECT_THROW(run_jobs(unknown, settings_), Error);
  std::vector<Job> cycle = {sh("a", "true", "", {"b"}), sh("b", "true", "", {"a"})};
  EXPECT_THROW(run_jobs(cycle, settings_), Error);
}

TEST_F(RunnerTest, AnExecutableThatCannotStartThrows) {
  settings_.executable = path("no-such-program");
  std::vector<Job> jobs = {sh("a", "true")};
  EXPECT_THROW(run_jobs(jobs, settings_), Error);
}

}  // namespace
}  // namespace motiongen::reproduce

// Child processes through posix_spawn, reaped with waitpid; the command line
// of each successful job is recorded beside its log for reuse.
#include "reproduce/runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "reproduce/format.h"

extern char** environ;

namespace motiongen::reproduce {

const char* job_status_name(JobStatus status) {
  switch (status) {
    case JobStatus::pending:
      return "pending";
    case JobStatus::running:
      return "running";
    case JobStatus::done:
      return "done";
    case JobStatus::reused:
      return "reused";
    case JobStatus::failed:
      return "failed";
    case JobStatus::skipped:
      return "skipped";
  }
  return "?";
}

namespace {

namespace fs = std::filesystem;

// "build SIZE TIME" per file (0 0 for a missing one).
std::string build_fingerprint(const std::vector<std::string>& files) {
  std::string build;
  for (const std::string& file : files) {
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    const auto time = fs::last_write_time(file, ec).time_since_epoch().count();
    build += "build " + std::to_string(ec ? 0 : size) + " " + std::to_string(ec ? 0 : time) + "\n";
  }
  return build;
}

struct Running {
  pid_t pid;
  std::size_t job;
  std::chrono::steady_clock::time_point start;
};

// Flushes a file's data, or a folder's entries (renames), to the disk; best effort.
void sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// The child stays in the run's process group (killing the group ends the
// jobs too) and inherits the folder lock's descriptor (reproduce/lock.h).
pid_t spawn(const Job& job, const RunSettings& settings, const std::string& log) {
  std::vector<std::string> argv_strings = {settings.executable};
  argv_strings.insert(argv_strings.end(), job.args.begin(), job.args.end());
  std::vector<char*> argv;
  for (auto& arg : argv_strings) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out = job.stdout_file.empty() ? log : job.stdout_file + ".tmp";
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(),
                                   O_WRONLY | O_CREAT | (job.stdout_file.empty() ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, settings.executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw Error("reproduce: cannot start " + settings.executable);
  return pid;
}

}  // namespace

void run_jobs(std::vector<Job>& jobs, const RunSettings& settings) {
  const std::string logs = settings.dir + "/logs";
  fs::create_directories(logs);
  std::vector<Running> running;
  std::size_t finished = 0;
  auto find = [&](const std::string& name) -> Job* {
    for (Job& job : jobs)
      if (job.name == name) return &job;
    return nullptr;
  };
  const std::string build = build_fingerprint(settings.build_files);
  auto report = [&](const Job& job) {
    ++finished;
    const std::string time =
        job.status == JobStatus::done ? " (" + std::to_string(static_cast<int>(job.seconds + 0.5)) + " s)" : "";
    std::fprintf(stderr, "[%zu/%zu] %-8s %s%s\n", finished, jobs.size(), job_status_name(job.status), job.title.c_str(),
                 time.c_str());
  };
  auto cmd_file_of = [&](const Job& job) { return logs + "/" + job.name + ".cmd"; };
  while (finished < jobs.size()) {
    bool started = false;
    for (std::size_t i = 0; i < jobs.size() && static_cast<int>(running.size()) < settings.parallel; ++i) {
      Job& job = jobs[i];
      if (job.status != JobStatus::pending) continue;
      bool ready = true, blocked = false;
      for (const std::string& name : job.after) {
        const Job* dependency = find(name);
        if (!dependency) throw Error("reproduce: job '" + job.name + "' waits for an unknown job '" + name + "'");
        if (missing(dependency->status))
          blocked = true;
        else if (!succeeded(dependency->status))
          ready = false;
      }
      if (blocked) {
        job.status = JobStatus::skipped;
        report(job);
        started = true;
        continue;
      }
      if (!ready) continue;
      const std::string cmd_file = cmd_file_of(job);
      const std::string cmd = join(job.args, "\n") + "\n" + (job.keep_across_builds ? job.reuse_key : build);
      std::error_code ec;
      if (!settings.force && !job.creates.empty() && fs::exists(job.creates, ec)) {
        std::string recorded;
        try {
          recorded = read_file(cmd_file);
        } catch (const Error&) {
        }
        if (recorded == cmd) {
          job.status = JobStatus::reused;
          report(job);
          started = true;
          continue;
        }
      }
      if (!job.creates.empty()) fs::remove(job.creates, ec);  // never reuse a half-trusted output
      // The record vouches for the output of the run that wrote it: gone before
      // that output is replaced, so a run killed here leaves nothing reusable.
      fs::remove(cmd_file, ec);
      sync_path(logs);
      std::fprintf(stderr, "         start    %s\n", job.title.c_str());
      const pid_t pid = spawn(job, settings, logs + "/" + job.name + ".log");
      running.push_back({pid, i, std::chrono::steady_clock::now()});
      job.status = JobStatus::running;
      write_file_atomic(cmd_file + ".pending", cmd);
      started = true;
    }
    if (running.empty()) {
      if (!started && finished < jobs.size()) throw Error("reproduce: jobs wait on each other");
      continue;
    }
    int wait_status = 0;
    const pid_t pid = waitpid(-1, &wait_status, 0);
    if (pid < 0) throw Error("reproduce: waitpid failed");
    const auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.pid == pid; });
    if (it == running.end()) continue;
    Job& job = jobs[it->job];
    job.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
    running.erase(it);
    const bool exited_ok = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
    std::error_code ec;
    const std::string cmd_file = cmd_file_of(job);
    if (exited_ok && !job.stdout_file.empty()) {
      sync_path(job.stdout_file + ".tmp");
      fs::rename(job.stdout_file + ".tmp", job.stdout_file, ec);
      sync_path(fs::path(job.stdout_file).parent_path().string());
    }
    if (exited_ok && !ec && (job.creates.empty() || fs::exists(job.creates))) {
      job.status = JobStatus::done;
      fs::rename(cmd_file + ".pending", cmd_file, ec);  // after the output is on disk
      sync_path(logs);
    } else {
      job.status = JobStatus::failed;
      if (!job.stdout_file.empty()) fs::remove(job.stdout_file + ".tmp", ec);
      fs::remove(cmd_file + ".pending", ec);
    }
    report(job);
  }
}

}  // namespace motiongen::reproduce

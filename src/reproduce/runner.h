// The job runner of `motiongen reproduce`: command lines run as child
// processes in dependency order, a few side by side, with reuse of what an
// earlier run made when its recorded command line is unchanged.
#pragma once

#include <string>
#include <vector>

namespace motiongen::reproduce {

enum class JobStatus { pending, running, done, reused, failed, skipped };

// "pending", "running", "done", "reused", "failed", "skipped".
const char* job_status_name(JobStatus status);

// done or reused: the job's output is there and trusted.
inline bool succeeded(JobStatus status) { return status == JobStatus::done || status == JobStatus::reused; }
// failed or skipped: the job has no output.
inline bool missing(JobStatus status) { return status == JobStatus::failed || status == JobStatus::skipped; }

struct Job {
  std::string name;                 // also the stem of its log and command files
  std::string title;                // progress text
  std::vector<std::string> args;    // arguments after the executable
  std::string stdout_file;          // "" : stdout goes to the log
  std::string creates;              // the file whose presence means done
  std::vector<std::string> after;   // jobs that must succeed first
  bool keep_across_builds = false;  // trained models: reused after a rebuild; results: rerun
  // keep_across_builds jobs: what else must match the last run for reuse
  // (generator trainings: the version of the default recipe).
  std::string reuse_key;
  // Filled in by the runner:
  JobStatus status = JobStatus::pending;
  double seconds = 0;
};

struct RunSettings {
  std::string executable;  // every job runs `executable args...`
  std::string dir;         // logs go to DIR/logs
  int parallel = 1;        // jobs side by side
  bool force = false;      // rerun everything, reuse nothing
  // The files whose size and time identify the build (a result is reused
  // only while they are unchanged).
  std::vector<std::string> build_files;
};

// Runs the jobs in dependency order, each as `executable args...` with stdout
// into its stdout_file (written to FILE.tmp, renamed into place on success)
// and stderr into DIR/logs/NAME.log. A job waiting for a failed or skipped job
// is skipped. A job whose `creates` file exists and whose command line (plus,
// for keep_across_builds, its reuse_key, else the build) is the one recorded in
// DIR/logs/NAME.cmd by its last successful run is reused unless `force`; the
// record is removed when the job starts and written only once it succeeded.
// Progress goes to stderr. Throws Error for an unknown dependency, a cycle or
// a child that cannot be started.
void run_jobs(std::vector<Job>& jobs, const RunSettings& settings);

}  // namespace motiongen::reproduce

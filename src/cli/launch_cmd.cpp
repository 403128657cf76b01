// `motiongen launch --nproc N -- COMMAND...`: a data-parallel training run on
// this machine: N copies of this executable, ranks 0 .. N-1 of one run that
// meet at a file store in a new temporary folder.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/torch_args.h"
#include "motiongen/mocap/error.h"

extern char** environ;

namespace motiongen::cli {

namespace {

struct LaunchArgs {
  int nproc = 2;
  double grace = 0;  // seconds the other ranks get after one fails (0: their --timeout plus 10)
  std::vector<std::string> command;
};

std::string self_path() {
  const std::string exe = executable_path();
  if (exe.empty()) throw Error("cannot find this executable (/proc/self/exe)");
  return exe;
}

// "exited with status 3", "was killed by signal 9".
std::string status_text(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "ended with wait status " + std::to_string(status);
}

int exit_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

double timeout_in(const std::vector<std::string>& cmd) {
  double t = generator::Distributed{}.timeout_seconds;
  for (std::size_t i = 0; i < cmd.size(); ++i) {
    if (cmd[i] == "--timeout" && i + 1 < cmd.size()) t = std::strtod(cmd[i + 1].c_str(), nullptr);
    if (cmd[i].rfind("--timeout=", 0) == 0) t = std::strtod(cmd[i].c_str() + 10, nullptr);
  }
  return std::clamp(t, 1.0, 86400.0);
}

// The ranks, for a SIGINT/SIGTERM/SIGHUP to launch to reach them too.
volatile sig_atomic_t g_ranks = 0;
pid_t g_pids[256];
void forward_signal(int sig) {
  for (sig_atomic_t i = 0; i < g_ranks; ++i) ::kill(g_pids[i], sig);
}

int run_launch(const LaunchArgs& a) {
  const std::vector<std::string>& cmd = a.command;
  const bool train = cmd.size() >= 2 && cmd[0] == "generator" && cmd[1] == "train";
  const bool bench = cmd.size() >= 3 && cmd[0] == "eval" && cmd[1] == "benchmark" && cmd[2] == "cmu-mocap";
  if (!train && !bench)
    throw Error("launch runs `generator train ...` or `eval benchmark cmu-mocap ...` (after --), not '" +
                (cmd.empty() ? std::string() : cmd[0]) + "'");
  for (const std::string& c : cmd)
    if (c == "--world-size" || c == "--rank" || c == "--rendezvous" || c.rfind("--world-size=", 0) == 0 ||
        c.rfind("--rank=", 0) == 0 || c.rfind("--rendezvous=", 0) == 0)
      throw Error("launch sets " + c + " itself: leave it out of the command");
  char dir_template[] = "/tmp/motiongen-launch-XXXXXX";
  if (!::mkdtemp(dir_template)) throw Error("cannot make a temporary folder for the rendezvous");
  const std::string dir = dir_template;
  const std::string exe = self_path();
  std::vector<pid_t> pids;
  struct sigaction sa {};
  sa.sa_handler = forward_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
  for (int r = 0; r < a.nproc; ++r) {
    std::vector<std::string> args{exe};
    args.insert(args.end(), cmd.begin(), cmd.end());
    for (const std::string& s : {std::string("--world-size"), std::to_string(a.nproc), std::string("--rank"),
                                 std::to_string(r), std::string("--rendezvous"), "file://" + dir + "/store"})
      args.push_back(s);
    std::vector<char*> argv;
    for (std::string& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (::posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
      for (pid_t p : pids) ::kill(p, SIGKILL);
      for (pid_t p : pids) ::waitpid(p, nullptr, 0);
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
      throw Error("cannot start rank " + std::to_string(r), exe);
    }
    pids.push_back(pid);
    g_pids[r] = pid;
    g_ranks = static_cast<sig_atomic_t>(r + 1);
  }
  // Waits for every rank; after the first failure the others get the grace
  // period to end (they fail within their timeout, naming the rank), then
  // are stopped.
  const double grace = std::min(a.grace > 0 ? a.grace : timeout_in(cmd) + 10, 86400.0);
  int first_failed = -1, code = 0, running = a.nproc;
  std::vector<bool> done(static_cast<std::size_t>(a.nproc), false);
  auto deadline = std::chrono::steady_clock::time_point::max();
  while (running > 0) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, first_failed < 0 ? 0 : WNOHANG);
    if (pid > 0) {
      int r = 0;
      while (r < a.nproc && pids[static_cast<std::size_t>(r)] != pid) ++r;
      if (r == a.nproc) continue;
      done[static_cast<std::size_t>(r)] = true;
      --running;
      if (status != 0 && first_failed < 0) {
        first_failed = r;
        code = exit_code(status);
        std::fprintf(stderr, "motiongen launch: rank %d %s\n", r, status_text(status).c_str());
        deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(grace * 1000));
      }
      continue;
    }
    if (pid < 0 && errno == EINTR) continue;  // a signal, forwarded to the ranks
    if (pid < 0) break;
    if (std::chrono::steady_clock::now() > deadline) {
      for (int r = 0; r < a.nproc; ++r)
        if (!done[static_cast<std::size_t>(r)]) {
          std::fprintf(stderr, "motiongen launch: stopping rank %d (still running %.0f s after rank %d failed)\n", r,
                       grace, first_failed);
          ::kill(pids[static_cast<std::size_t>(r)], SIGKILL);
        }
      deadline = std::chrono::steady_clock::time_point::max();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return code;
}

}  // namespace

void add_launch(CLI::App& app, Registry& registry) {
  auto a = std::make_shared<LaunchArgs>();
  CLI::App* launch = app.add_subcommand(
      "launch",
      "Run a data-parallel training on this machine: N ranks of `generator train` or `eval benchmark cmu-mocap`");
  launch->add_option("--nproc", a->nproc, "ranks to start (default " + std::to_string(a->nproc) + ")")
      ->check(CLI::Range(1, 256));
  launch
      ->add_option("--grace", a->grace,
                   "seconds the other ranks get to end after one fails, before they are stopped (default: the "
                   "command's --timeout plus 10)")
      ->check(CLI::NonNegativeNumber);
  launch->add_option("COMMAND", a->command, "-- then the training command and its options, without `motiongen`")
      ->required();
  launch->positionals_at_end();
  registry.commands.emplace_back(launch, [a] { return run_launch(*a); });
}

}  // namespace motiongen::cli

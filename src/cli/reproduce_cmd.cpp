// `motiongen reproduce`: builds the plan of jobs from the manifest, runs them
// and writes the report (src/cli/reproduce_report.cpp).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <set>

#include "cli/commands.h"
#include "cli/reproduce.h"
#include "generator/generator.h"
#include "mocap/amc.h"
#include "mocap/asf.h"
#include "mocap/dataset.h"
#include "mocap/error.h"
#include "mocap/io.h"
#include "mocap/manifest.h"

extern char** environ;

namespace motiongen::cli {

ReproduceConfig ReproduceConfig::make(const std::string& mode) {
  ReproduceConfig c;
  c.mode = mode;
  if (mode == "full") {
    c.model_minutes = 5;
    c.grid_minutes = 2.5;
    c.disc_repeats = 10;
    c.disc_variants = true;
    c.recon_stride = 1;
    c.repair_cases = 4;
    c.benchmark_minutes = 12;
  } else if (mode == "tiny") {  // the test config: seconds, not minutes
    c.model_minutes = 0.01;
    c.grid_minutes = 0.01;
    c.epochs = 1;
    c.hidden = 8;
    c.grid_layers = {1, 2};
    c.grid_units = {4, 8};
    c.disc_repeats = 1;
    c.recon_stride = 16;
    c.repair_cases = 1;
    c.benchmark_minutes = 0;
  } else if (mode != "quick") {
    throw Error("unknown reproduction mode '" + mode + "'");
  }
  return c;
}

namespace {

namespace fs = std::filesystem;

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string fmt_minutes(double m) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", m);
  return b;
}

}  // namespace

void run_jobs(std::vector<Job>& jobs, const std::string& exe, const std::string& dir, int parallel, bool force) {
  const std::string logs = dir + "/logs";
  fs::create_directories(logs);
  struct Running {
    pid_t pid;
    std::size_t job;
    std::chrono::steady_clock::time_point t0;
  };
  std::vector<Running> running;
  std::size_t finished = 0;
  auto find = [&](const std::string& name) -> Job* {
    for (Job& j : jobs)
      if (j.name == name) return &j;
    return nullptr;
  };
  // The build: size and time of the executable and the torch module beside it.
  std::string build;
  for (const std::string& f : {exe, (fs::path(exe).parent_path() / "libmotiongen_torch_commands.so").string()}) {
    std::error_code ec;
    const auto size = fs::file_size(f, ec);
    const auto time = fs::last_write_time(f, ec).time_since_epoch().count();
    build += "build " + std::to_string(ec ? 0 : size) + " " + std::to_string(ec ? 0 : time) + "\n";
  }
  auto done_ok = [](const Job& j) { return j.status == "done" || j.status == "reused"; };
  auto report = [&](const Job& j) {
    ++finished;
    std::fprintf(stderr, "[%zu/%zu] %-8s %s%s\n", finished, jobs.size(), j.status.c_str(), j.title.c_str(),
                 j.status == "done" ? (" (" + std::to_string(static_cast<int>(j.seconds + 0.5)) + " s)").c_str() : "");
  };
  while (finished < jobs.size()) {
    bool started = false;
    for (std::size_t i = 0; i < jobs.size() && static_cast<int>(running.size()) < parallel; ++i) {
      Job& j = jobs[i];
      if (!j.status.empty()) continue;
      bool ready = true, blocked = false;
      for (const std::string& a : j.after) {
        const Job* d = find(a);
        if (!d) throw Error("reproduce: job '" + j.name + "' waits for an unknown job '" + a + "'");
        if (d->status == "failed" || d->status == "skipped") blocked = true;
        else if (!done_ok(*d)) ready = false;
      }
      if (blocked) {
        j.status = "skipped";
        report(j);
        started = true;
        continue;
      }
      if (!ready) continue;
      const std::string cmd_file = logs + "/" + j.name + ".cmd";
      const std::string cmd = join(j.args, "\n") + "\n" + (j.keep_across_builds ? j.reuse_key : build);
      std::error_code ec;
      if (!force && !j.creates.empty() && fs::exists(j.creates, ec)) {
        std::string old;
        try {
          old = read_file(cmd_file);
        } catch (const Error&) {
        }
        if (old == cmd) {
          j.status = "reused";
          report(j);
          started = true;
          continue;
        }
      }
      if (!j.creates.empty()) fs::remove(j.creates, ec);  // never reuse a half-trusted output
      std::fprintf(stderr, "         start    %s\n", j.title.c_str());
      std::vector<std::string> argv_s = {exe};
      argv_s.insert(argv_s.end(), j.args.begin(), j.args.end());
      std::vector<char*> argv;
      for (auto& a : argv_s) argv.push_back(a.data());
      argv.push_back(nullptr);
      posix_spawn_file_actions_t fa;
      posix_spawn_file_actions_init(&fa);
      const std::string log = logs + "/" + j.name + ".log";
      const std::string out = j.stdout_file.empty() ? log : j.stdout_file + ".tmp";
      posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | (j.stdout_file.empty() ? O_APPEND : O_TRUNC), 0644);
      posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
      pid_t pid = 0;
      const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
      posix_spawn_file_actions_destroy(&fa);
      if (rc != 0) throw Error("reproduce: cannot start " + exe);
      running.push_back({pid, i, std::chrono::steady_clock::now()});
      j.status = "running";
      write_file_atomic(cmd_file + ".pending", cmd);
      started = true;
    }
    if (running.empty()) {
      if (!started && finished < jobs.size()) throw Error("reproduce: jobs wait on each other");
      continue;
    }
    int st = 0;
    const pid_t pid = waitpid(-1, &st, 0);
    if (pid < 0) throw Error("reproduce: waitpid failed");
    const auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.pid == pid; });
    if (it == running.end()) continue;
    Job& j = jobs[it->job];
    j.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->t0).count();
    running.erase(it);
    const bool ok = WIFEXITED(st) && WEXITSTATUS(st) == 0;
    std::error_code ec;
    const std::string cmd_file = logs + "/" + j.name + ".cmd";
    if (ok && !j.stdout_file.empty()) fs::rename(j.stdout_file + ".tmp", j.stdout_file, ec);
    if (ok && !ec && (j.creates.empty() || fs::exists(j.creates))) {
      j.status = "done";
      fs::rename(cmd_file + ".pending", cmd_file, ec);
    } else {
      j.status = "failed";
      if (!j.stdout_file.empty()) fs::remove(j.stdout_file + ".tmp", ec);
      fs::remove(cmd_file + ".pending", ec);
    }
    report(j);
  }
}

namespace {

struct ReproduceArgs {
  std::string manifest, out, benchmark_data, mode_override;
  bool quick = false, force = false;
  int threads = 2;
  unsigned seed = 1;
};

// A trial split in time: the first 70 % for training, the last 30 % for
// testing, one window (240 frames, the paper's) between them.
struct TimeSplit {
  std::string style, trial;  // e.g. "slow walk", "91_10"
};

// Writes the time-split parts of the long takes as AMC files with their own
// manifest; returns the split trial ids (e.g. 91_10) that were present.
std::vector<std::string> write_time_splits(const Manifest& m, const std::vector<TimeSplit>& splits, const std::string& dir) {
  std::vector<std::string> present;
  std::string tsv = "path\tdataset\tsubject\ttrial\tstyle\tskeleton\tframes\tfps\tvalues_per_frame\n";
  std::vector<std::pair<std::string, std::string>> files;
  for (const TimeSplit& s : splits) {
    DatasetFilter f;
    f.styles = {s.style};
    f.trials = {s.trial};
    const auto clips = load_dataset(m, m.root, f);
    for (const DatasetClip& c : clips) {
      const int n = c.clip.frames();
      const int train = static_cast<int>(0.7 * n), gap = 240;
      if (n - train - gap < 2) continue;
      const std::string sub = c.row->subject;
      const std::string asf_rel = "cmu/" + sub + "/" + sub + ".asf";
      if (std::none_of(files.begin(), files.end(), [&](const auto& f) { return f.first == dir + "/" + asf_rel; }))
        files.emplace_back(dir + "/" + asf_rel, write_asf(*c.clip.skeleton()));
      const std::pair<std::string, std::pair<int, int>> parts[2] = {{"train", {0, train}}, {"test", {train + gap, n - train - gap}}};
      for (const auto& [part, range] : parts) {
        const std::string rel = "cmu/" + sub + "/" + s.trial + "-" + part + ".amc";
        files.emplace_back(dir + "/" + rel, write_amc(frame_range(c.clip, range.first, range.second)));
        tsv += rel + "\tCMU\t" + sub + "\t" + c.row->trial + "-" + part + "\t" + s.style + "\t" + asf_rel + "\t" +
               std::to_string(range.second) + "\t" + fmt_minutes(c.clip.fps()) + "\t62\n";
      }
      present.push_back(s.trial);
    }
  }
  files.emplace_back(dir + "/MANIFEST.tsv", tsv);
  for (const auto& f : files) fs::create_directories(fs::path(f.first).parent_path());
  write_files_atomic(files);
  return present;
}

int run_reproduce(const ReproduceArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  ReproduceContext ctx;
  ctx.config = ReproduceConfig::make(!a.mode_override.empty() ? a.mode_override : a.quick ? "quick" : "full");
  const ReproduceConfig& c = ctx.config;
  ctx.dir = fs::absolute(a.out).lexically_normal().string();
  ctx.manifest = fs::absolute(a.manifest).lexically_normal().string();
  ctx.seed = a.seed;
  ctx.command = "motiongen reproduce --manifest " + a.manifest + " --out " + a.out + (a.quick ? " --quick" : "") +
                " --threads " + std::to_string(a.threads) + " --seed " + std::to_string(a.seed);
  const Manifest m = load_manifest(ctx.manifest);
  std::string bench = a.benchmark_data;
  if (bench.empty()) bench = (fs::path(m.root) / "prediction" / "cmu_mocap").string();
  std::error_code ec;
  ctx.benchmark_data = fs::is_directory(fs::path(bench) / "test", ec) ? fs::absolute(bench).lexically_normal().string() : "";
  fs::create_directories(ctx.dir + "/results");
  fs::create_directories(ctx.dir + "/models");
  fs::create_directories(ctx.dir + "/bank");
  std::set<std::string> have;  // trial ids in the manifest
  for (const auto& r : m.rows)
    if (!r.trial.empty()) have.insert(trial_id(r));
  auto present = [&](const std::vector<std::string>& trials, const std::string& what) {
    std::vector<std::string> out;
    for (const auto& t : trials)
      if (have.count(t)) out.push_back(t);
    if (out.size() < trials.size())
      ctx.notes.push_back(what + ": " + std::to_string(trials.size() - out.size()) + " of its trials are not in the manifest (" +
                          join(trials, ",") + ")");
    return out;
  };
  const std::string S = std::to_string(a.seed), S2 = std::to_string(a.seed + 1);
  const std::string R = ctx.dir + "/results/", M = ctx.dir + "/models/", B = ctx.dir + "/bank/";
  const std::string derived = ctx.dir + "/data";
  const auto walk_train = present({"35_04", "35_05", "35_06", "35_07", "35_08", "35_09", "35_10", "35_11"}, "walk training set");
  const auto walk_test = present({"35_01", "35_02", "35_03", "02_01", "02_02"}, "held-out walks");
  const auto run_train = present({"09_01", "09_02", "09_03", "09_04", "09_05", "09_06", "09_07"}, "run training set");
  const auto run_test = present({"09_08", "09_09"}, "held-out runs");
  const auto slow_test = present({"07_04", "07_05", "08_04"}, "held-out slow walks");
  const auto leap = present({"49_04"}, "run -> leap clip (Fig. 9)");
  const auto splits = write_time_splits(m, {{"slow walk", "91_10"}, {"slow walk", "91_27"}, {"slow walk", "104_35"},
                                            {"walk (uneven terrain)", "03_03"}, {"walk (uneven terrain)", "03_04"}},
                                        derived);
  if (splits.size() < 5) ctx.notes.push_back("Table 4: only " + std::to_string(splits.size()) + " of the 5 long takes are in the manifest");
  auto parts_of = [&](const std::vector<std::string>& trials, const std::string& part) {
    std::vector<std::string> out;
    for (const auto& t : trials)
      if (std::find(splits.begin(), splits.end(), t) != splits.end()) out.push_back(t + "-" + part);
    return out;
  };
  const std::string DM = derived + "/MANIFEST.tsv";

  std::vector<Job> jobs;
  auto train = [&](const std::string& name, const std::string& title, const std::string& manifest, const std::string& style,
                   const std::vector<std::string>& trials, const std::string& out, const std::string& arch, const std::string& seed,
                   double minutes, int layers, int hidden, int window) {
    Job j{name, title, {"generator", "train", "--manifest", manifest, "--style", style, "--trials", join(trials, ","), "-o", out,
                        "--arch", arch, "--seed", seed, "--threads", "1", "--max-minutes", fmt_minutes(minutes), "--epochs",
                        std::to_string(c.epochs), "--layers", std::to_string(layers), "--hidden", std::to_string(hidden)},
          "", out, {}, true, "", 0, ""};
    if (window > 0) j.args.insert(j.args.end(), {"--window", std::to_string(window)});
    // A model of an older default recipe is retrained, not reused.
    j.reuse_key = "generator recipe " + std::to_string(generator::kRecipeVersion) + "\n";
    jobs.push_back(j);
  };
  auto json_job = [&](const std::string& name, const std::string& title, std::vector<std::string> args, std::vector<std::string> after) {
    jobs.push_back({name, title, std::move(args), R + name + ".json", R + name + ".json", std::move(after), false, "", 0, ""});
  };
  // Discriminator (Section 2): CMU random splits + leave-one-subject-out, HDM05 leave-one-actor-out + open set.
  for (const std::string ds : {"cmu", "hdm05"}) {
    // The paper's configuration (1-s windows, one template per style), our
    // default (2-s windows, 4 template sets per style), and the flip-free
    // features with DBA.
    std::vector<std::pair<std::string, std::vector<std::string>>> variants = {
        {"paper", {"--window", "120", "--stride", "60", "--templates", "1"}}, {"default", {}}};
    if (c.disc_variants) variants.push_back({"expmap-dba", {"--features", "expmap", "--template", "dba", "--templates", "1"}});
    // HDM05's best measured setting (README): 2.5-s windows, band 5.
    if (c.disc_variants && ds == "hdm05")
      variants.push_back({"expmap-dba-w300", {"--features", "expmap", "--template", "dba", "--templates", "1", "--window", "300",
                                              "--stride", "150", "--band", "5"}});
    // The same with the root's speed and vertical velocity as two more DOF.
    if (c.disc_variants)
      variants.push_back({"root-motion", ds == "cmu" ? std::vector<std::string>{"--root-motion"}
                                                     : std::vector<std::string>{"--features", "expmap", "--template", "dba",
                                                                                "--templates", "1", "--window", "300", "--stride",
                                                                                "150", "--band", "5", "--root-motion"}});
    for (const auto& [v, extra] : variants) {
      const std::string name = "disc-" + ds + "-" + v, out = ctx.dir + "/" + name;
      Job j{name, "discriminator evaluation, " + ds + " (" + v + ")",
            {"eval", "discriminator", "--manifest", ctx.manifest, "--dataset", ds, "--out", out, "--seed", S, "--repeats",
             std::to_string(c.disc_repeats), "--threads", "1"},
            "", out + "/summary.json", {}, false, "", 0, ""};
      j.args.insert(j.args.end(), extra.begin(), extra.end());
      jobs.push_back(j);
    }
  }
  jobs.push_back({"disc-model", "discriminator model for `run` (walk, slow walk, run)",
                  {"discriminator", "train", "--manifest", ctx.manifest, "--styles", "walk,slow walk,run", "-o", ctx.dir + "/discriminator.disc",
                   "--threads", "1"},
                  "", ctx.dir + "/discriminator.disc", {}, true, "", 0, ""});
  // Generator models: the bank (residual, seed S) and the comparisons.
  const double bm = c.model_minutes;
  const int H = c.hidden;
  if (!walk_train.empty()) {
    train("gen-walk-residual", "generator walk (residual, seed " + S + ")", ctx.manifest, "walk", walk_train, B + "walk.gen", "residual", S, bm, 2, H, 0);
    train("gen-walk-residual-seed2", "generator walk (residual, seed " + S2 + ")", ctx.manifest, "walk", walk_train, M + "walk-residual-seed2.gen", "residual", S2, bm, 2, H, 0);
    train("gen-walk-paper", "generator walk (paper)", ctx.manifest, "walk", walk_train, M + "walk-paper.gen", "paper", S, bm, 2, H, 0);
  }
  if (!run_train.empty()) {
    train("gen-run-residual", "generator run (residual)", ctx.manifest, "run", run_train, B + "run.gen", "residual", S, bm, 2, H, 0);
    // The paper's 240-frame window is longer than every CMU run (128-152 frames): 100 frames here.
    train("gen-run-paper", "generator run (paper, window 100)", ctx.manifest, "run", run_train, M + "run-paper.gen", "paper", S, bm, 2, H, 100);
  }
  const auto slow_parts = parts_of({"91_10", "91_27", "104_35"}, "train"), uneven_parts = parts_of({"03_03", "03_04"}, "train");
  // Styles with few takes (slow walk: 3 takes of 2 subjects; uneven terrain:
  // 2) also train on copies played at other tempi and mirrored left for right.
  const std::vector<std::string> tempo_copies = {"--tempo", "0.8,1,1.25"}, mirror_copies = {"--mirror", "1"};
  // A slow gait cycle is longer: slow walks see 1 s of input instead of 0.5 s,
  // and learn at a lower rate (their best epoch came within the first two).
  const std::vector<std::string> slow_recipe = {"--window", "120", "--lr", "3e-4"};
  const auto with = [&](std::vector<std::string> extra) {
    jobs.back().args.insert(jobs.back().args.end(), extra.begin(), extra.end());
  };
  if (!slow_parts.empty()) {
    train("gen-slow-residual", "generator slow walk (residual, 70 % of the long takes)", DM, "slow walk", slow_parts, B + "slow-walk.gen", "residual", S, bm, 2, H, 0);
    with(tempo_copies);
    with(mirror_copies);
    with(slow_recipe);
    train("gen-slow-residual-seed2", "generator slow walk (residual, seed " + S2 + ")", DM, "slow walk", slow_parts, M + "slow-walk-residual-seed2.gen", "residual", S2, bm, 2, H, 0);
    with(tempo_copies);
    with(mirror_copies);
    with(slow_recipe);
    train("gen-slow-paper", "generator slow walk (paper)", DM, "slow walk", slow_parts, M + "slow-walk-paper.gen", "paper", S, bm, 2, H, 0);
  }
  if (!uneven_parts.empty()) {
    train("gen-uneven-residual", "generator uneven-terrain walk (residual)", DM, "walk (uneven terrain)", uneven_parts, M + "uneven-residual.gen", "residual", S, bm, 2, H, 0);
    with(tempo_copies);
    with(mirror_copies);
    train("gen-uneven-paper", "generator uneven-terrain walk (paper)", DM, "walk (uneven terrain)", uneven_parts, M + "uneven-paper.gen", "paper", S, bm, 2, H, 0);
  }
  // Table 1: capacity at equal time budget (residual recipe, walk).
  if (!walk_train.empty())
    for (int L : c.grid_layers)
      for (int U : c.grid_units) {
        const std::string tag = std::to_string(L) + "x" + std::to_string(U);
        train("grid-" + tag, "Table 1 model " + tag, ctx.manifest, "walk", walk_train, M + "grid-" + tag + ".gen", "residual", S, c.grid_minutes, L, U, 0);
        const std::vector<std::string> rec = {"eval", "reconstruction", M + "grid-" + tag + ".gen", "--manifest", ctx.manifest, "--style", "walk",
                                              "--stride", std::to_string(c.recon_stride * 2), "--json", "--trials"};
        auto tr = rec, te = rec;
        tr.push_back(join(walk_train, ","));
        te.push_back(join(walk_test, ","));
        json_job("table1-" + tag + "-train", "Table 1 " + tag + " R^2 (training clips)", tr, {"grid-" + tag});
        if (!walk_test.empty()) json_job("table1-" + tag + "-test", "Table 1 " + tag + " R^2 (held-out clips)", te, {"grid-" + tag});
      }
  // Goal runs: held-out walks and slow walks, rollout error next to the four baselines.
  auto gen_eval = [&](const std::string& name, const std::string& title, const std::string& model, const std::string& manifest,
                      const std::string& style, const std::vector<std::string>& trials, int seed_frames, const std::string& horizons,
                      const std::string& after) {
    json_job(name, title, {"eval", "generator", model, "--manifest", manifest, "--style", style, "--trials", join(trials, ","),
                           "--seed-frames", std::to_string(seed_frames), "--horizons", horizons, "--json"}, {after});
  };
  if (!walk_train.empty() && !walk_test.empty()) {
    gen_eval("goal-walk-residual", "goal: held-out walks, residual seed " + S, B + "walk.gen", ctx.manifest, "walk", walk_test, 120, "50,100,200", "gen-walk-residual");
    gen_eval("goal-walk-residual-seed2", "goal: held-out walks, residual seed " + S2, M + "walk-residual-seed2.gen", ctx.manifest, "walk", walk_test, 120, "50,100,200", "gen-walk-residual-seed2");
    gen_eval("goal-walk-paper", "goal: held-out walks, paper", M + "walk-paper.gen", ctx.manifest, "walk", walk_test, 120, "50,100,200", "gen-walk-paper");
  }
  if (!slow_parts.empty() && !slow_test.empty()) {
    gen_eval("goal-slow-residual", "goal: slow walks of other subjects, residual seed " + S, B + "slow-walk.gen", ctx.manifest, "slow walk", slow_test, 120, "50,100,200", "gen-slow-residual");
    gen_eval("goal-slow-residual-seed2", "goal: slow walks of other subjects, residual seed " + S2, M + "slow-walk-residual-seed2.gen", ctx.manifest, "slow walk", slow_test, 120, "50,100,200", "gen-slow-residual-seed2");
    gen_eval("goal-slow-paper", "goal: slow walks of other subjects, paper", M + "slow-walk-paper.gen", ctx.manifest, "slow walk", slow_test, 120, "50,100,200", "gen-slow-paper");
  }
  // What each ingredient of the residual recipe is worth: the recipe with one switched off.
  if (!walk_train.empty() && !walk_test.empty())
    for (const auto& [tag, extra] : std::vector<std::pair<std::string, std::vector<std::string>>>{
             {"no-rollout", {"--rollout", "1"}}, {"full-rate", {"--rate-step", "1"}}, {"absolute", {"--relative-mean", "0"}},
             {"no-clipping", {"--clip-grad", "0"}}, {"world-root", {"--root-frame", "world"}}}) {
      if (tag == "world-root" && c.mode == "quick") continue;  // --quick stays under 10 minutes
      train("ablation-" + tag, "ablation: walk residual, " + tag, ctx.manifest, "walk", walk_train, M + "walk-" + tag + ".gen", "residual", S, bm, 2, H, 0);
      jobs.back().args.insert(jobs.back().args.end(), extra.begin(), extra.end());
      gen_eval("goal-walk-" + tag, "ablation: held-out walks, " + tag, M + "walk-" + tag + ".gen", ctx.manifest, "walk", walk_test, 120, "50,100,200", "ablation-" + tag);
    }
  // The ingredients aimed at new performers, on the slow walks of new subjects:
  // the slow-walk recipe with one switched off.
  if (!slow_parts.empty() && !slow_test.empty() && c.mode != "quick")
    for (const auto& [tag, pieces] : std::vector<std::pair<std::string, std::vector<std::vector<std::string>>>>{
             {"world-root", {{"--root-frame", "world"}, tempo_copies, mirror_copies, slow_recipe}},
             {"no-tempo", {mirror_copies, slow_recipe}},
             {"no-mirror", {tempo_copies, slow_recipe}},
             {"short-window", {tempo_copies, mirror_copies}}}) {
      train("ablation-slow-" + tag, "ablation: slow walk residual, " + tag, DM, "slow walk", slow_parts, M + "slow-walk-" + tag + ".gen", "residual", S, bm, 2, H, 0);
      for (const auto& piece : pieces) with(piece);
      gen_eval("goal-slow-" + tag, "ablation: slow walks of other subjects, " + tag, M + "slow-walk-" + tag + ".gen", ctx.manifest, "slow walk", slow_test, 120, "50,100,200", "ablation-slow-" + tag);
    }
  // Table 4: the last 30 % of the long takes.
  if (!slow_parts.empty()) {
    const auto tp = parts_of({"91_10", "91_27", "104_35"}, "test");
    gen_eval("table4-slow-residual", "Table 4 slow walk (residual)", B + "slow-walk.gen", DM, "slow walk", tp, 240, "100,200,400", "gen-slow-residual");
    gen_eval("table4-slow-paper", "Table 4 slow walk (paper)", M + "slow-walk-paper.gen", DM, "slow walk", tp, 240, "100,200,400", "gen-slow-paper");
  }
  if (!uneven_parts.empty()) {
    const auto tp = parts_of({"03_03", "03_04"}, "test");
    gen_eval("table4-uneven-residual", "Table 4 uneven terrain (residual)", M + "uneven-residual.gen", DM, "walk (uneven terrain)", tp, 240, "100,200,400", "gen-uneven-residual");
    gen_eval("table4-uneven-paper", "Table 4 uneven terrain (paper)", M + "uneven-paper.gen", DM, "walk (uneven terrain)", tp, 240, "100,200,400", "gen-uneven-paper");
  }
  // Table 5 and Figs. 8/9: one-step reconstruction of held-out clips.
  auto recon = [&](const std::string& name, const std::string& title, const std::string& model, const std::string& style,
                   const std::vector<std::string>& trials, const std::string& curve, const std::string& after, int stride) {
    json_job(name, title, {"eval", "reconstruction", model, "--manifest", ctx.manifest, "--style", style, "--trials", join(trials, ","),
                           "--stride", std::to_string(stride), "--curve", curve, "--json"}, {after});
  };
  if (!walk_train.empty() && !walk_test.empty()) {
    recon("table5-walk-residual", "Table 5 walk (residual)", B + "walk.gen", "walk", walk_test, "rradius.rx", "gen-walk-residual", c.recon_stride);
    recon("table5-walk-paper", "Table 5 walk (paper)", M + "walk-paper.gen", "walk", walk_test, "rradius.rx", "gen-walk-paper", c.recon_stride);
  }
  if (!run_train.empty() && !run_test.empty()) {
    recon("table5-run-residual", "Table 5 run (residual)", B + "run.gen", "run", run_test, "rradius.rx", "gen-run-residual", 1);
    recon("table5-run-paper", "Table 5 run (paper)", M + "run-paper.gen", "run", run_test, "rradius.rx", "gen-run-paper", 1);
  }
  if (!run_train.empty() && !leap.empty())
    recon("fig9-run-leap", "Fig. 9: r-humerus across run -> leap (49_04)", B + "run.gen", "run (mixed with leap)", leap, "rhumerus.rx", "gen-run-residual", 1);
  // Transitions and repair.
  if (!walk_train.empty() && !run_train.empty()) {
    // A transition job waits for the whole bank (the slow-walk model too, when there is one).
    std::vector<std::string> bank_jobs = {"gen-walk-residual", "gen-run-residual"};
    if (!slow_parts.empty()) bank_jobs.push_back("gen-slow-residual");
    if (!walk_test.empty())
      json_job("transitions-walk-run", "transitions walk -> run", {"eval", "transitions", "--bank", B, "--manifest", ctx.manifest, "--styles", "walk,run",
               "--trials", join(walk_test, ","), "--frames", "240", "--seed-frames", "120", "--json"}, bank_jobs);
    if (!run_test.empty())
      json_job("transitions-run-walk", "transitions run -> walk", {"eval", "transitions", "--bank", B, "--manifest", ctx.manifest, "--styles", "run,walk",
               "--trials", join(run_test, ","), "--frames", "240", "--seed-frames", "120", "--json"}, bank_jobs);
  }
  if (!walk_train.empty() && !walk_test.empty())
    json_job("repair-walk", "repair of masked joints (held-out walks)", {"eval", "repair", B + "walk.gen", "--manifest", ctx.manifest, "--style", "walk",
             "--trials", join(walk_test, ","), "--cases", std::to_string(c.repair_cases), "--seed", S, "--json"}, {"gen-walk-residual"});
  // The CMU-Mocap prediction benchmark (issue 6).
  if (!ctx.benchmark_data.empty()) {
    std::vector<std::string> args = {"eval", "benchmark", "cmu-mocap", "--data", ctx.benchmark_data, "--out", ctx.dir + "/benchmark",
                                      "--seed", S, "--threads", "1", "--json"};
    if (c.benchmark_minutes > 0) args.insert(args.end(), {"--max-minutes", fmt_minutes(c.benchmark_minutes)});
    else args.insert(args.end(), {"--hidden", "8", "--epochs", "1", "--max-train-files", "1"});  // tiny
    json_job("benchmark-cmu-mocap", "CMU-Mocap prediction benchmark (model trained on its train split)", args, {});
  }
  else
    ctx.notes.push_back("CMU-Mocap benchmark: no prediction/cmu_mocap folder beside the manifest");
  std::fprintf(stderr, "reproduce (%s): %zu jobs, %d side by side, models trained under %s min each (Table 1: %s min)\n", c.mode.c_str(),
               jobs.size(), a.threads, fmt_minutes(c.model_minutes).c_str(), fmt_minutes(c.grid_minutes).c_str());
  const std::string exe = fs::canonical("/proc/self/exe").string();
  run_jobs(jobs, exe, ctx.dir, a.threads, a.force);
  ctx.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_reproduction_report(ctx, jobs);
  int failed = 0;
  for (const Job& j : jobs) failed += j.status == "failed" || j.status == "skipped";
  std::printf("report: %s/index.html (and report.md)\nbank: %s\ndiscriminator: %s/discriminator.disc\n", ctx.dir.c_str(), B.c_str(),
              ctx.dir.c_str());
  if (failed) {
    print_error(std::to_string(failed) + " of " + std::to_string(jobs.size()) + " jobs failed or were skipped; see " + ctx.dir + "/logs");
    return 1;
  }
  return 0;
}

}  // namespace

void add_reproduce(CLI::App& app, Registry& registry) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* r = app.add_subcommand("reproduce", "Train what is needed, run every experiment of the paper our data allows, write a report");
  r->add_option("--manifest", a->manifest, "MANIFEST.tsv of the data (e.g. ../shared/mocap/MANIFEST.tsv)")->required();
  r->add_option("--out", a->out, "folder for models, results and the report")->required();
  r->add_flag("--quick", a->quick, "short time budgets (under 10 minutes on 2 cores)");
  r->add_option("--threads", a->threads, "jobs side by side (default 2)")->check(CLI::PositiveNumber);
  r->add_option("--seed", a->seed, "seed of every training and split (default 1)");
  r->add_option("--benchmark-data", a->benchmark_data, "CMU-Mocap benchmark folder (default: prediction/cmu_mocap beside the manifest)");
  r->add_flag("--force", a->force, "retrain and rerun everything (default: reuse what an earlier run made)");
  r->add_option("--mode", a->mode_override, "")->group("")->check(CLI::IsMember({"quick", "full", "tiny"}));
  registry.commands.emplace_back(r, [a] { return run_reproduce(*a); });
}

}  // namespace motiongen::cli

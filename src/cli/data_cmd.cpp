// `motiongen data fetch cmu`, `motiongen data index`.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "motiongen/data/fetch.h"
#include "motiongen/data/index.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/io.h"

namespace motiongen::cli {
namespace {

struct FetchArgs {
  std::string subjects, trials, to, base_url = data::FetchSettings{}.base_url, index, list;
};

int run_fetch(const FetchArgs& a) {
  data::FetchSettings s;
  s.subjects = split_list(a.subjects);
  s.trials = split_list(a.trials);
  s.to = a.to;
  s.base_url = a.base_url;
  s.index = a.index;
  s.list = a.list;
  // Nothing asked for: the default set that comes with motiongen.
  if (s.subjects.empty() && s.trials.empty() && s.list.empty()) s.list = MOTIONGEN_DEFAULT_CMU_SET;
  const bool tty = stderr_is_terminal();
  const data::FetchReport r = data::fetch_cmu(s, [tty](const std::string& m) {
    if (tty) std::fprintf(stderr, "%s\n", m.c_str());
  });
  for (const std::string& m : r.missing) std::fprintf(stderr, "motiongen: warning: missing %s\n", m.c_str());
  std::printf("fetched %d files, %d already present, %zu missing; wrote %s (%d rows)\n", r.downloaded,
              r.already_present, r.missing.size(), r.manifest.c_str(), r.manifest_rows);
  return r.missing.empty() ? 0 : 1;
}

struct IndexArgs {
  std::string dir, out, labels, dataset;
  int threads = 2;
};

int run_index(const IndexArgs& a) {
  data::IndexSettings s;
  s.dir = a.dir;
  s.labels = a.labels;
  s.dataset = a.dataset;
  s.threads = a.threads;
  const bool tty = stderr_is_terminal();
  const data::IndexReport r = data::index_folder(s, [tty](int done, int total) {
    if (!tty) return;
    const int width = 40, filled = total ? done * width / total : width;
    std::fprintf(stderr, "\r[%s%s] %d/%d files", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\n");
  });
  for (const std::string& m : r.skipped) std::fprintf(stderr, "motiongen: warning: skipped %s\n", m.c_str());
  write_file_atomic(a.out, r.manifest);
  std::printf("wrote %s (%d ASF, %d AMC, %d BVH; %zu skipped)\n", a.out.c_str(), r.asf, r.amc, r.bvh, r.skipped.size());
  return r.skipped.empty() ? 0 : 1;
}

}  // namespace

void add_data(CLI::App& app, Registry& registry) {
  CLI::App* group = app.add_subcommand("data", "Get motion data");
  group->require_subcommand(1);
  CLI::App* fetch = group->add_subcommand("fetch", "Download motion data");
  fetch->require_subcommand(1);
  auto a = std::make_shared<FetchArgs>();
  CLI::App* cmu =
      fetch->add_subcommand("cmu", "CMU trials (each subject's ASF and AMC files), checked, with a MANIFEST.tsv");
  cmu->add_option("--subjects", a->subjects,
                  "subjects, comma-separated (their trials are probed 01, 02, ... up to the first missing)");
  cmu->add_option("--trials", a->trials, "trials, comma-separated (e.g. 35_01,09_05)");
  cmu->add_option("--to", a->to, "destination folder")->required();
  cmu->add_option("--list", a->list,
                  "trial<TAB>style file: fetch these trials with these labels (default, when no "
                  "--subjects or --trials: " MOTIONGEN_DEFAULT_CMU_SET ")");
  cmu->add_option("--base-url", a->base_url, "site with the subjects/NN/ layout")->capture_default_str();
  cmu->add_option("--index", a->index, "trial<TAB>description file for the style labels (default: unknown)");
  cmu->footer(
      "Exit 0 when everything asked for was fetched or already there, 1 when files were missing (each named on "
      "stderr), 2 on bad arguments or when the site cannot be reached (one line).");
  registry.commands.emplace_back(cmu, [a] { return run_fetch(*a); });

  auto ia = std::make_shared<IndexArgs>();
  CLI::App* index = group->add_subcommand("index", "Write a MANIFEST.tsv for a folder tree of ASF/AMC/BVH files");
  index->add_option("DIR", ia->dir, "the folder tree (the manifest's paths are relative to it)")->required();
  index->add_option("-o,--output", ia->out, "the manifest to write (e.g. DIR/MANIFEST.tsv)")->required();
  index->add_option("--labels", ia->labels, "trial<TAB>style file for the style column (default: unknown)");
  index->add_option("--dataset", ia->dataset, "the dataset column (default: the first folder, CMU / HDM05)");
  index->add_option("--threads", ia->threads, "files read side by side")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  index->footer("Exit 0 when every file was read, 1 when some were skipped (each named on stderr; no row).");
  registry.commands.emplace_back(index, [ia] { return run_index(*ia); });
}

}  // namespace motiongen::cli

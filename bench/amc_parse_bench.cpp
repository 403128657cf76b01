// AMC parse throughput on the shared real files, against a plain
// std::istringstream parse of the same bytes in the same run (one core).
//
// usage: amc_parse_bench [DATA_DIR] [--reps N] [--tsv FILE]
// Prints MB/s for both parsers and their ratio; --tsv writes the figures as
// data (name, bytes, seconds, mb_per_s) for a separate plotting step.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/manifest.h"

using namespace motiongen;

namespace {

struct Input {
  std::string bytes;
  std::shared_ptr<const Skeleton> skeleton;
};

// The plain way: getline + istringstream per line, map lookup per bone.
std::size_t reference_parse(const std::string& bytes, const Skeleton& sk, std::vector<float>& out) {
  std::unordered_map<std::string, int> bone;
  for (int b = 0; b < sk.bone_count(); ++b) bone.emplace(sk.bone(b).name, b);
  const std::size_t channels = static_cast<std::size_t>(sk.channel_count());
  out.clear();
  std::istringstream in(bytes);
  std::string line, name;
  std::size_t frames = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#' || line[0] == ':') continue;
    std::istringstream ls(line);
    if (std::isdigit(static_cast<unsigned char>(line[0]))) {
      long n;
      ls >> n;
      ++frames;
      out.resize(frames * channels);
      continue;
    }
    ls >> name;
    const Bone& b = sk.bone(bone.at(name));
    float* row = out.data() + (frames - 1) * channels + static_cast<std::size_t>(b.first_channel);
    for (std::size_t d = 0; d < b.dofs.size(); ++d) ls >> row[d];
  }
  return frames;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = MOTIONGEN_DATA_DIR;
  std::string tsv;
  int reps = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--tsv") && i + 1 < argc)
      tsv = argv[++i];
    else
      data = argv[i];
  }
  const Manifest m = load_manifest(data + "/MANIFEST.tsv");
  std::map<std::string, std::shared_ptr<const Skeleton>> skeletons;
  std::vector<Input> inputs;
  std::size_t total = 0;
  for (const ManifestRow& r : m.rows) {
    if (extension_of(r.path) != "amc") continue;
    auto& sk = skeletons[r.skeleton];
    if (!sk) sk = load_asf(data + "/" + r.skeleton);
    inputs.push_back({read_file(data + "/" + r.path), sk});
    total += inputs.back().bytes.size();
  }
  const double mb = static_cast<double>(total) / 1e6;
  std::printf("%zu AMC files, %.1f MB in memory, best of %d runs, one thread\n", inputs.size(), mb, reps);

  // Check both parsers agree before timing them.
  std::vector<float> ref;
  for (const Input& in : inputs) {
    const Clip c = parse_amc(in.bytes, in.skeleton);
    reference_parse(in.bytes, *in.skeleton, ref);
    if (ref != c.data()) {
      std::fprintf(stderr, "amc_parse_bench: the parsers disagree\n");
      return 1;
    }
  }
  double best_ours = 1e30, best_ref = 1e30;
  std::size_t frames = 0;
  for (int r = 0; r < reps; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    for (const Input& in : inputs) frames += static_cast<std::size_t>(parse_amc(in.bytes, in.skeleton).frames());
    best_ours = std::min(best_ours, seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    for (const Input& in : inputs) frames += reference_parse(in.bytes, *in.skeleton, ref);
    best_ref = std::min(best_ref, seconds_since(t0));
  }
  std::printf("%-26s %8.1f MB/s  (%.3f s)\n", "motiongen parse_amc", mb / best_ours, best_ours);
  std::printf("%-26s %8.1f MB/s  (%.3f s)\n", "istringstream reference", mb / best_ref, best_ref);
  std::printf("ratio %.1fx; goal >= 200 MB/s: %s\n", best_ref / best_ours, mb / best_ours >= 200 ? "met" : "NOT met");
  if (!tsv.empty()) {
    const std::string body = "name\tbytes\tseconds\tmb_per_s\nparse_amc\t" + std::to_string(total) + "\t" +
                             std::to_string(best_ours) + "\t" + std::to_string(mb / best_ours) + "\nistringstream\t" +
                             std::to_string(total) + "\t" + std::to_string(best_ref) + "\t" +
                             std::to_string(mb / best_ref) + "\n";
    write_file_atomic(tsv, body);
  }
  return frames > 0 ? 0 : 1;
}

#include "motiongen/mocap/motion_file.h"

#include <filesystem>
#include <map>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/manifest.h"

namespace motiongen {

namespace fs = std::filesystem;

namespace {
std::map<std::string, MotionReader>& readers() {
  static std::map<std::string, MotionReader> r;
  return r;
}
}  // namespace

std::string find_asf_for(const std::string& amc_path) {
  const fs::path amc(amc_path);
  const std::string stem = amc.stem().string();
  std::vector<std::string> tried;
  {
    const fs::path same_name = amc.parent_path() / (stem + ".asf");
    tried.push_back(same_name.string());
    std::error_code ec;
    if (fs::is_regular_file(same_name, ec)) return same_name.string();
  }
  std::size_t cut = stem.find('_');
  for (int k = 0; k < 2 && cut != std::string::npos; ++k) {
    const fs::path candidate = amc.parent_path() / (stem.substr(0, cut) + ".asf");
    tried.push_back(candidate.string());
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    cut = stem.find('_', cut + 1);
  }
  std::error_code ec;
  fs::path dir = fs::absolute(amc, ec).parent_path();
  const fs::path file = fs::absolute(amc, ec);
  for (int up = 0; up < 5 && !dir.empty(); ++up) {
    const fs::path manifest = dir / "MANIFEST.tsv";
    if (fs::is_regular_file(manifest, ec)) {
      const Manifest m = load_manifest(manifest.string());
      if (const ManifestRow* row = m.find_file(file.string()); row && !row->skeleton.empty())
        return (dir / row->skeleton).lexically_normal().string();
      tried.push_back(manifest.string() + " (no skeleton listed)");
      break;
    }
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  std::string msg = "no skeleton (ASF) found for this AMC; pass --asf PATH";
  if (!tried.empty()) {
    msg += " (looked for ";
    for (std::size_t i = 0; i < tried.size(); ++i) msg += (i ? ", " : "") + tried[i];
    msg += ")";
  }
  throw Error(msg, amc_path);
}

Clip load_motion(const std::string& path, const LoadOptions& options, std::string* asf_used) {
  const std::string ext = extension_of(path);
  if (ext == "amc") {
    const std::string data = read_file(path);  // a missing AMC is reported before a missing ASF
    const std::string asf = options.asf ? *options.asf : find_asf_for(path);
    if (asf_used) *asf_used = asf;
    auto skeleton = load_asf(asf);
    try {
      return parse_amc(data, std::move(skeleton), options.fps);
    } catch (const Error& e) {
      rethrow_with_file(e, path);
    }
  }
  if (ext == "bvh") {
    return load_bvh(path);
  }
  if (ext == "asf") {
    auto skeleton = load_asf(path);
    return Clip(skeleton, skeleton->channel_names(), options.fps.value_or(kDefaultAmcFps), {}, skeleton->units().angle);
  }
  if (const auto it = readers().find(ext); it != readers().end()) return it->second(path, options);
  std::string known = ".amc, .bvh";
  for (const auto& [e, reader] : readers()) known += ", ." + e;
  throw Error("unknown file type '." + ext + "' (expected " + known + " or .asf)", path);
}

void register_motion_reader(const std::string& ext, MotionReader reader) { readers()[ext] = reader; }

std::vector<std::string> save_motion(const Clip& clip, const std::string& path, const SaveOptions& options) {
  const std::string ext = extension_of(path);
  if (ext != "amc" && ext != "bvh") throw Error("output must end in .amc or .bvh, not '." + ext + "'", path);
  if (!clip.skeleton()) throw Error("the clip has no skeleton", path);
  const bool from_bvh = clip.skeleton()->convention() == Convention::bvh;
  std::vector<std::pair<std::string, std::string>> files;
  if (ext == "bvh") {
    files.emplace_back(path, write_bvh(from_bvh ? clip : acclaim_to_bvh(clip)));
  } else {
    const Clip amc = from_bvh ? bvh_to_acclaim(clip) : clip;
    files.emplace_back(path, write_amc(amc));
    if (from_bvh || options.asf) files.emplace_back(replace_extension(path, "asf"), write_asf(*amc.skeleton()));
  }
  write_files_atomic(files);
  std::vector<std::string> written;
  for (const auto& f : files) written.push_back(f.first);
  return written;
}

}  // namespace motiongen

// `motiongen view`: serves a page on 127.0.0.1 that plays clips as 3D
// skeletons side by side (web/, three.js from npm).
#include <httplib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"

namespace motiongen::cli {
namespace {

namespace fs = std::filesystem;

struct ViewArgs {
  std::vector<std::string> files, labels;
  std::string asf;
  double input_fps = 0;
  int port = 8080;
};

std::string web_dir() {
  if (const char* env = std::getenv("MOTIONGEN_WEB_DIR"); env && *env) return env;
  return MOTIONGEN_WEB_DIR;
}

// The label of a clip: --label, else "style" of the JSON record beside it
// (what `motiongen run` writes), else its file name.
std::string label_for(const std::string& file, const ViewArgs& a, std::size_t k) {
  if (k < a.labels.size()) return a.labels[k];
  const std::string record = replace_extension(file, "json");
  std::error_code ec;
  if (fs::is_regular_file(record, ec)) {
    try {
      const auto j = nlohmann::json::parse(read_file(record));
      if (j.contains("style") && j["style"].is_string()) return j["style"].get<std::string>();
    } catch (const std::exception&) {
    }
  }
  return fs::path(file).filename().string();
}

int run_view(const ViewArgs& a) {
  nlohmann::json clips = nlohmann::json::array();
  for (std::size_t k = 0; k < a.files.size(); ++k) {
    LoadOptions opt;
    if (!a.asf.empty()) opt.asf = a.asf;
    if (a.input_fps > 0) opt.fps = a.input_fps;
    const Clip clip = load_motion(a.files[k], opt);  // any rig: drawn as its own skeleton
    if (clip.frames() == 0) throw Error("no frames to play", a.files[k]);
    const JointPositions p = forward_kinematics(clip);
    std::vector<float> xyz;
    xyz.reserve(p.xyz.size() * 3);
    for (const Vec3& v : p.xyz) {
      xyz.push_back(static_cast<float>(std::round(v.x * 1000) / 1000));
      xyz.push_back(static_cast<float>(std::round(v.y * 1000) / 1000));
      xyz.push_back(static_cast<float>(std::round(v.z * 1000) / 1000));
    }
    clips.push_back({{"label", label_for(a.files[k], a, k)},
                     {"file", a.files[k]},
                     {"fps", clip.fps()},
                     {"frames", clip.frames()},
                     {"names", p.names},
                     {"parents", p.parents},
                     {"positions", xyz}});
  }
  const std::string body = clips.dump();
  const std::string web = web_dir();
  const std::string three = web + "/node_modules/three/build/three.module.js";
  std::error_code ec;
  if (!fs::is_regular_file(three, ec))
    throw Error("three.js is not installed (run scripts/setup.sh, which runs npm in web/)", three);
  httplib::Server server;
  auto file = [](const std::string& path, const char* type) {
    return [path, type](const httplib::Request&, httplib::Response& res) { res.set_content(read_file(path), type); };
  };
  server.Get("/", file(web + "/index.html", "text/html"));
  server.Get("/viewer.js", file(web + "/viewer.js", "text/javascript"));
  server.Get("/three.module.js", file(three, "text/javascript"));
  server.Get("/clips.json",
             [&body](const httplib::Request&, httplib::Response& res) { res.set_content(body, "application/json"); });
  const int port =
      a.port == 0 ? server.bind_to_any_port("127.0.0.1") : (server.bind_to_port("127.0.0.1", a.port) ? a.port : -1);
  if (port <= 0) throw Error("cannot listen on 127.0.0.1:" + std::to_string(a.port) + " (in use? try --port 0)");
  std::printf("serving http://127.0.0.1:%d/ (%zu clip%s; Ctrl-C to stop)\n", port, a.files.size(),
              a.files.size() == 1 ? "" : "s");
  std::fflush(stdout);
  server.listen_after_bind();
  return 0;
}

}  // namespace

void add_view(CLI::App& app, Registry& registry) {
  auto a = std::make_shared<ViewArgs>();
  CLI::App* v = app.add_subcommand("view", "Play clips as 3D skeletons side by side in the browser (127.0.0.1)");
  v->add_option("FILE", a->files, "AMC or BVH clips (a BVH of any rig is drawn as its own skeleton)")->required();
  v->add_option("--asf", a->asf, "skeleton for the AMC files");
  v->add_option("--input-fps", a->input_fps, "frame rate of the AMC files (default: their '# fps' comment, else 120)")
      ->check(CLI::PositiveNumber);
  v->add_option("--label", a->labels,
                "label of each clip, in order (default: the style in FILE.json, else the file name)");
  v->add_option("--port", a->port, "port on 127.0.0.1 (default " + number_text(a->port) + "; 0: any free port)");
  registry.commands.emplace_back(v, [a] { return run_view(*a); });
}

}  // namespace motiongen::cli

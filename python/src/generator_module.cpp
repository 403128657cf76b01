// motiongen._generator: the style generators (libtorch), banks, repair and
// the recognise -> generate pipeline. Imported on first use by the package.
#include <nlohmann/json.hpp>

#include "bindings.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/error.h"
#include "motiongen/pipeline/pipeline.h"
#include "motiongen/retarget/rig_clip.h"
#include "motiongen/scene/scene.h"

namespace motiongen::python {
namespace {

using generator::Model;
using Parts = std::vector<std::pair<const Model*, int>>;

struct PyBank {
  generator::Bank bank;
  std::string dir;
};

// The clip as a generator reads a seed (`motiongen generate`): as it is on
// the model's skeleton, else retargeted (a leading rest frame dropped).
ClipPtr continue_parts(const PyClip& seed, const Parts& parts, std::optional<int> seed_frames) {
  retarget::RigClip input =
      retarget::for_model(seed.clip, seed.path.empty() ? "<clip>" : seed.path, parts.front().first->skeleton());
  if (seed_frames) {
    if (*seed_frames < 1 || *seed_frames > input.model.frames())
      throw Error("seed_frames " + std::to_string(*seed_frames) + " is not within the clip's " +
                  std::to_string(input.model.frames()) + " frames");
    input.model = frame_range(input.model, 0, *seed_frames);
    input.rig = frame_range(input.rig, 0, *seed_frames);
  }
  return make_clip(pipeline::continue_clip(input, parts).model);
}

py::dict settings_dict(const generator::Settings& s) {
  py::dict d;
  d["arch"] = generator::arch_name(s.arch);
  d["layers"] = s.layers;
  d["hidden"] = s.hidden;
  d["window"] = s.window;
  d["rate_step"] = s.rate_step;
  d["rollout"] = s.rollout;
  d["root_frame"] = generator::root_frame_name(s.root);
  d["seed"] = s.seed;
  return d;
}

}  // namespace
}  // namespace motiongen::python

PYBIND11_MODULE(_generator, m) {
  namespace py = pybind11;
  using namespace motiongen;
  using namespace motiongen::python;
  m.doc() = "motiongen's style generators (libtorch), banks, repair and the pipeline";
  const py::module_ core = py::module_::import("motiongen._core");
  register_errors(core.attr("Error"));
  scene::register_scene_readers();  // this module's own copy of the readers' registry

  py::class_<Model, std::shared_ptr<Model>>(m, "Generator", "A style's generator: continues a clip for any length.")
      .def_static(
          "load", [](const std::string& path) { return std::make_shared<Model>(Model::load(path)); }, py::arg("path"),
          py::call_guard<py::gil_scoped_release>(), "Reads a model file written by `motiongen generator train`.")
      .def_property_readonly("style", &Model::style)
      .def_property_readonly("fps", &Model::fps, "the clip rate it was trained on")
      .def_property_readonly("settings", [](const Model& g) { return settings_dict(g.settings()); })
      .def_property_readonly("feature_names", &Model::feature_names)
      .def(
          "continue_",
          [](const Model& g, const PyClip& seed, int frames, std::optional<int> seed_frames) {
            if (frames < 1) throw Error("frames must be positive");
            py::gil_scoped_release release;
            return continue_parts(seed, {{&g, frames}}, seed_frames);
          },
          py::arg("clip"), py::arg("frames"), py::arg("seed_frames") = py::none(),
          "The clip (its first `seed_frames`, default all) followed by `frames` new frames at its rate, on the "
          "model's skeleton: what `motiongen generate MODEL CLIP --frames N` writes. A clip of another rig is "
          "retargeted onto the model's skeleton first.")
      .def("__repr__", [](const Model& g) {
        return "<motiongen.Generator '" + g.style() + "' " + generator::arch_name(g.settings().arch) + ">";
      });

  py::class_<PyBank, std::shared_ptr<PyBank>>(m, "Bank", "A folder of generator models, one per style.")
      .def(py::init([](const std::string& dir) {
             py::gil_scoped_release release;
             return std::make_shared<PyBank>(PyBank{generator::load_bank(dir), dir});
           }),
           py::arg("dir"))
      .def_property_readonly("styles",
                             [](const PyBank& b) {
                               std::vector<std::string> s;
                               for (const Model& g : b.bank.models) s.push_back(g.style());
                               return s;
                             })
      .def(
          "__getitem__",
          [](std::shared_ptr<PyBank> b, const std::string& style) {
            const Model* g = b->bank.find(style);
            if (!g)
              throw py::key_error("no model of style '" + style + "' in the bank (it has: " + b->bank.style_list() +
                                  ")");
            return std::shared_ptr<Model>(b, const_cast<Model*>(g));  // lives as long as the bank
          },
          py::arg("style"))
      .def(
          "generate",
          [](const PyBank& b, const PyClip& seed, const std::vector<std::pair<std::string, int>>& parts,
             std::optional<int> seed_frames) {
            Parts use;
            for (const auto& [style, n] : parts) {
              const Model* g = b.bank.find(style);
              if (!g)
                throw Error("no model of style '" + style + "' in the bank (it has: " + b.bank.style_list() + ")",
                            b.dir);
              if (n < 1) throw Error("frames of '" + style + "' must be positive");
              use.emplace_back(g, n);
            }
            if (use.empty()) throw Error("generate needs at least one (style, frames) part");
            py::gil_scoped_release release;
            return continue_parts(seed, use, seed_frames);
          },
          py::arg("seed"), py::arg("parts"), py::arg("seed_frames") = py::none(),
          "The seed followed by each (style, frames) part in turn, with smooth seams: what `motiongen generate "
          "--bank DIR --styles walk:480,...` writes.")
      .def("__repr__", [](const PyBank& b) { return "<motiongen.Bank '" + b.dir + "': " + b.bank.style_list() + ">"; });

  m.def(
      "repair",
      [](const Model& g, const PyClip& clip, const std::vector<std::string>& bones, int start, int stop) {
        if (stop <= start) throw Error("repair: stop must be after start");
        py::gil_scoped_release release;
        return make_clip(generator::repair(g, clip.clip, bones, start, stop - 1), clip.path);
      },
      py::arg("generator"), py::arg("clip"), py::arg("bones"), py::arg("start"), py::arg("stop"),
      "The clip with the channels of `bones` over frames [start, stop) (0-based) filled in by the generator's "
      "continuation of the frames before, corrected to meet the true values after the gap. The clip must be at "
      "the model's rate and on its skeleton.");

  m.def(
      "run",
      [](const std::string& clip, const std::string& discriminator, const std::string& bank, int frames,
         const std::string& style, const std::string& asf, int threads) {
        pipeline::PipelineSettings s;
        s.clip = clip;
        s.asf = asf;
        s.discriminator = discriminator;
        s.bank = bank;
        s.frames = frames;
        s.style = style;
        s.threads = threads;
        pipeline::PipelineResult r;
        {
          py::gil_scoped_release release;
          r = pipeline::run_pipeline(s);
        }
        py::dict out = py::module_::import("json").attr("loads")(pipeline::result_json(r, ""));
        out["output"] = r.style_generated.empty() ? py::object(py::none()) : py::cast(make_clip(r.output));
        return out;
      },
      py::arg("clip"), py::arg("discriminator"), py::arg("bank"), py::arg("frames"), py::arg("style") = "",
      py::arg("asf") = "", py::arg("threads") = 1,
      "The pipeline of `motiongen run`: recognise the clip file, continue it in its style with the bank's "
      "generator. A dict of the fields `run --json` prints; 'output' is the Clip (the input followed by the new "
      "frames), or None when the clip is not in the database.");
}

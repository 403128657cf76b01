// motiongen.Discriminator (load, train, save, recognize) and motiongen.Recognizer
// (the files `discriminator train` chooses by inner cross-validation).
#include <algorithm>
#include <nlohmann/json.hpp>

#include "bindings.h"
#include "motiongen/discriminator/discriminator.h"
#include "motiongen/discriminator/recognize_clip.h"
#include "motiongen/discriminator/settings_json.h"
#include "motiongen/mocap/error.h"
#include "motiongen/recognition/recognizer.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::python {
namespace {

using discriminator::Model;

py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// The clip as the model reads it: as it is on the model's skeleton, else retargeted
// through the skeleton map its joint names fit (as `motiongen recognize` reads a file).
retarget::RigClip for_model(const PyClip& c, const Model& model) {
  return retarget::for_model(c.clip, c.path.empty() ? "<clip>" : c.path, model.skeleton);
}

discriminator::Settings settings_from(const py::dict& overrides) {
  nlohmann::json j = discriminator::settings_json(discriminator::Settings{});
  for (const auto& [key, value] : overrides) {
    const std::string k = py::str(key);
    if (!j.contains(k)) {
      std::string known;
      for (const auto& item : j.items()) known += (known.empty() ? "" : ", ") + item.key();
      throw Error("unknown discriminator setting '" + k + "' (settings: " + known + ")");
    }
    j[k] = nlohmann::json::parse(py::module_::import("json").attr("dumps")(value).cast<std::string>());
  }
  try {
    return discriminator::settings_from_json(j);
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("discriminator settings: ") + e.what());
  }
}

}  // namespace

void bind_discriminator(py::module_& m) {
  py::class_<Model, std::shared_ptr<Model>>(m, "Discriminator",
                                            "The style discriminator: mean templates, crucial joints, voting.")
      .def_static(
          "load", [](const std::string& path) { return std::make_shared<Model>(discriminator::load(path)); },
          py::arg("path"), py::call_guard<py::gil_scoped_release>(),
          "Reads a model file written by `motiongen discriminator train` (or save()).")
      .def_static(
          "train",
          [](const std::vector<ClipPtr>& clips, const std::vector<std::string>& labels,
             std::optional<std::vector<std::string>> trials, std::optional<std::vector<std::string>> subjects,
             py::dict settings) {
            if (clips.size() != labels.size())
              throw Error("train: " + std::to_string(clips.size()) + " clips but " + std::to_string(labels.size()) +
                          " labels");
            if (trials && trials->size() != clips.size()) throw Error("train: one trial id per clip");
            if (subjects && subjects->size() != clips.size()) throw Error("train: one subject per clip");
            const discriminator::Settings s = settings_from(settings);
            std::vector<discriminator::TrainingClip> data;
            std::vector<std::string> styles;
            for (std::size_t i = 0; i < clips.size(); ++i) {
              const std::string id =
                  trials ? (*trials)[i] : (clips[i]->path.empty() ? std::to_string(i) : clips[i]->path);
              data.push_back({id, subjects ? (*subjects)[i] : id, labels[i], clips[i]->clip});
              if (std::find(styles.begin(), styles.end(), labels[i]) == styles.end()) styles.push_back(labels[i]);
            }
            py::gil_scoped_release release;
            return std::make_shared<Model>(discriminator::train(data, styles, s));
          },
          py::arg("clips"), py::arg("labels"), py::arg("trials") = py::none(), py::arg("subjects") = py::none(),
          py::arg("settings") = py::dict(),
          "Trains on AMC clips of one skeleton layout, one label (style) per clip; styles in order of first "
          "appearance. `trials`: the id of each clip's recording (cross-validation folds never split one; "
          "default: its path); `subjects` likewise. `settings`: overrides by name, e.g. {'window': 120, "
          "'templates_per_style': 1} (the names `motiongen discriminator show --json` prints).")
      .def(
          "save", [](const Model& model, const std::string& path) { discriminator::save(model, path); },
          py::arg("path"), py::call_guard<py::gil_scoped_release>(), "Writes the model file (whole or not at all).")
      .def_property_readonly("styles", [](const Model& model) { return model.styles; })
      .def_property_readonly("crucial_joints", [](const Model& model) { return model.crucial_joints; })
      .def_property_readonly("fps", [](const Model& model) { return model.fps; })
      .def_property_readonly("settings",
                             [](const Model& model) { return to_python(discriminator::settings_json(model.settings)); })
      .def(
          "recognize",
          [](const Model& model, const PyClip& clip, const std::string& rule, int threads) {
            const discriminator::Rule r = discriminator::rule_from_name(rule);
            nlohmann::json j;
            {
              py::gil_scoped_release release;
              const retarget::RigClip input = for_model(clip, model);
              j = discriminator::recognition_json(model, discriminator::recognize_clip(model, input, r, threads),
                                                  input);
            }
            return to_python(j);
          },
          py::arg("clip"), py::arg("rule") = "calibrated", py::arg("threads") = 1,
          "The fields of `motiongen recognize --json` as a dict (Python's Recognition wraps it).")
      .def("__repr__", [](const Model& model) {
        std::string s;
        for (const std::string& st : model.styles) s += (s.empty() ? "" : ", ") + st;
        return "<motiongen.Discriminator styles: " + s + ">";
      });

  using recognition::Recognizer;
  py::class_<Recognizer, std::shared_ptr<Recognizer>>(
      m, "Recognizer", "A recognizer file: the method `discriminator train` chose, with its per-style limits.")
      .def_static(
          "load",
          [](const std::string& path, int threads) {
            return std::make_shared<Recognizer>(recognition::load_recognizer(path, threads));
          },
          py::arg("path"), py::arg("threads") = 1, py::call_guard<py::gil_scoped_release>(),
          "Reads a recognizer file (`motiongen discriminator train`'s default output).")
      .def_property_readonly("styles", &Recognizer::styles)
      .def_property_readonly("method", [](const Recognizer& r) { return r.method->spec().label(); })
      .def(
          "recognize",
          [](const Recognizer& r, const PyClip& clip) {
            std::string j;
            {
              py::gil_scoped_release release;
              const retarget::RigClip input =
                  retarget::for_model(clip.clip, clip.path.empty() ? "<clip>" : clip.path, r.skeleton);
              j = recognition::recognition_json(r, recognition::recognize_rig_clip(r, input), input);
            }
            return py::module_::import("json").attr("loads")(j);
          },
          py::arg("clip"), "The fields of `motiongen recognize --json` as a dict (Python's Recognition wraps it).")
      .def("__repr__", [](const Recognizer& r) { return "<motiongen.Recognizer " + r.method->spec().label() + ">"; });
}

}  // namespace motiongen::python

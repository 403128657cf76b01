// motiongen.Clip, motiongen.Skeleton, load / load_many / save / concat.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "bindings.h"
#include "motiongen/gltf/gltf.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "motiongen/mocap/rotations.h"
#include "motiongen/render/render.h"

namespace motiongen::python {
namespace {

using SkeletonPtr = std::shared_ptr<Skeleton>;  // Python's holder; the skeleton is never changed

SkeletonPtr skeleton_of(const Clip& clip) { return std::const_pointer_cast<Skeleton>(clip.skeleton()); }

ClipPtr load_one(const std::string& path, const std::optional<std::string>& asf, const std::optional<double>& fps) {
  LoadOptions options;
  options.asf = asf;
  options.fps = fps;
  return make_clip(load_motion(path, options), path);
}

std::vector<ClipPtr> load_many(const std::vector<std::string>& paths, int threads,
                               const std::optional<std::string>& asf, const std::optional<double>& fps) {
  const int n = static_cast<int>(paths.size());
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(n, 1));
  std::vector<ClipPtr> out(paths.size());
  std::atomic<int> next{0};
  std::exception_ptr failure;
  int failed_at = n;
  std::mutex mutex;
  const auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        out[static_cast<std::size_t>(i)] = load_one(paths[static_cast<std::size_t>(i)], asf, fps);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < failed_at) failed_at = i, failure = std::current_exception();  // the first file in order fails
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  } catch (...) {  // no thread to start: the running ones finish the list with this one
  }
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return out;
}

// frames x points x 3, double.
py::array_t<double> positions(const PyClip& c) {
  JointPositions p;
  {
    py::gil_scoped_release release;
    p = forward_kinematics(c.clip);
  }
  py::array_t<double> a({static_cast<py::ssize_t>(p.frames), static_cast<py::ssize_t>(p.points), py::ssize_t{3}});
  double* d = a.mutable_data();
  for (const Vec3& v : p.xyz) *d++ = v.x, *d++ = v.y, *d++ = v.z;
  return a;
}

py::array_t<double> rotations(const PyClip& c, const std::string& kind, const std::string& space) {
  const RotationForm form = rotation_form_from_name(kind);
  const RotationSpace where = rotation_space_from_name(space);
  std::vector<Mat3> r;
  {
    py::gil_scoped_release release;
    r = joint_rotations(c.clip, where);
  }
  const py::ssize_t frames = c.clip.frames(), bones = c.clip.skeleton()->bone_count();
  std::vector<py::ssize_t> shape = {frames, bones};
  if (form == RotationForm::matrix) {
    shape.push_back(3);
    shape.push_back(3);
  } else {
    shape.push_back(rotation_form_size(form));
  }
  py::array_t<double> a(shape);
  double* d = a.mutable_data();
  const int k = rotation_form_size(form);
  for (const Mat3& m : r) rotation_values(m, form, d), d += k;
  return a;
}

// Python slice bounds: negatives count from the end, clamped to the clip.
int slice_bound(std::optional<long long> v, int frames, int fallback) {
  if (!v) return fallback;
  const long long x = *v < 0 ? *v + frames : *v;
  return static_cast<int>(std::clamp<long long>(x, 0, frames));
}

ClipPtr from_values(const SkeletonPtr& skeleton, py::array_t<float, py::array::c_style | py::array::forcecast> values,
                    double fps, std::optional<std::vector<std::string>> names, const std::string& angle_unit) {
  if (!skeleton) throw Error("from_values needs a skeleton");
  if (values.ndim() != 2) throw Error("values must be a frames x channels array");
  std::vector<std::string> channels = names ? *names : skeleton->channel_names();
  if (static_cast<py::ssize_t>(channels.size()) != values.shape(1))
    throw Error("values have " + std::to_string(values.shape(1)) + " channels, the names " +
                std::to_string(channels.size()));
  if (angle_unit != "degrees" && angle_unit != "radians") throw Error("angle_unit must be degrees or radians");
  std::vector<float> data(values.data(), values.data() + values.size());
  return make_clip(Clip(skeleton, std::move(channels), fps, std::move(data),
                        angle_unit == "degrees" ? AngleUnit::degrees : AngleUnit::radians));
}

}  // namespace

void bind_clip(py::module_& m) {
  py::class_<Skeleton, SkeletonPtr>(m, "Skeleton", "A validated, immutable skeleton (ASF or BVH hierarchy).")
      .def_property_readonly("name", &Skeleton::name)
      .def_property_readonly(
          "convention", [](const Skeleton& s) { return s.convention() == Convention::acclaim ? "acclaim" : "bvh"; },
          "'acclaim' (ASF: bones from their parent's end) or 'bvh' (joints at offsets)")
      .def_property_readonly(
          "bones",
          [](const Skeleton& s) {
            std::vector<std::string> names;
            for (const Bone& b : s.bones()) names.push_back(b.name);
            return names;
          },
          "bone (BVH: joint) names; every parent comes before its children, index 0 is the root")
      .def_property_readonly(
          "parents",
          [](const Skeleton& s) {
            std::vector<int> p;
            for (const Bone& b : s.bones()) p.push_back(b.parent);
            return p;
          },
          "parent index of each bone, -1 for the root")
      .def_property_readonly(
          "offsets",
          [](const Skeleton& s) {
            py::array_t<double> a({static_cast<py::ssize_t>(s.bone_count()), py::ssize_t{3}});
            double* d = a.mutable_data();
            for (const Bone& b : s.bones()) *d++ = b.offset.x, *d++ = b.offset.y, *d++ = b.offset.z;
            return a;
          },
          "bones x 3: ASF direction * length (the bone's vector in the rest pose), BVH OFFSET")
      .def_property_readonly("channel_names", &Skeleton::channel_names, "'bone.dof' of every channel, in order")
      .def_property_readonly(
          "points",
          [](const Skeleton& s) {
            const auto view = std::shared_ptr<const Skeleton>(std::shared_ptr<const Skeleton>{}, &s);
            return forward_kinematics(Clip::zeros(view, 120, 0)).names;
          },
          "names of the points Clip.positions() returns: ASF bone ends; BVH joints, then '<joint>.end' sites")
      .def_property_readonly(
          "point_parents",
          [](const Skeleton& s) {
            const auto view = std::shared_ptr<const Skeleton>(std::shared_ptr<const Skeleton>{}, &s);
            return forward_kinematics(Clip::zeros(view, 120, 0)).parents;
          },
          "parent point of each point, -1 for the root")
      .def_property_readonly(
          "length_unit", [](const Skeleton& s) { return s.units().length; }, "the ASF's length scale (1 for BVH)")
      .def("__repr__", [](const Skeleton& s) {
        return "<motiongen.Skeleton '" + s.name() + "' " + (s.convention() == Convention::acclaim ? "acclaim" : "bvh") +
               ", " + std::to_string(s.bone_count()) + " bones, " + std::to_string(s.channel_count()) + " channels>";
      });

  py::class_<PyClip, ClipPtr>(m, "Clip",
                              "Motion: a frames x channels float32 matrix, its channel names, rate and skeleton.")
      .def_static("from_values", &from_values, py::arg("skeleton"), py::arg("values"), py::arg("fps"),
                  py::arg("channel_names") = py::none(), py::arg("angle_unit") = "degrees",
                  "A clip from a frames x channels array (copied); channel names default to the skeleton's.")
      .def_property_readonly(
          "values",
          [](py::object self) {
            PyClip& c = self.cast<PyClip&>();
            return py::array_t<float>(
                {static_cast<py::ssize_t>(c.clip.frames()), static_cast<py::ssize_t>(c.clip.channels())},
                c.clip.data().data(), self);
          },
          "frames x channels float32, a writable view of the clip's own buffer (no copy): writing to it "
          "changes the clip. Angles in degrees (radians where the file said so), translations in skeleton units.")
      .def_property_readonly("channel_names", [](const PyClip& c) { return c.clip.channel_names(); })
      .def_property_readonly("fps", [](const PyClip& c) { return c.clip.fps(); })
      .def_property_readonly("frames", [](const PyClip& c) { return c.clip.frames(); })
      .def_property_readonly(
          "duration", [](const PyClip& c) { return c.clip.duration_seconds(); }, "seconds")
      .def_property_readonly(
          "angle_unit",
          [](const PyClip& c) { return c.clip.angle_unit() == AngleUnit::degrees ? "degrees" : "radians"; })
      .def_property_readonly("skeleton", [](const PyClip& c) { return skeleton_of(c.clip); })
      .def_property_readonly(
          "path", [](const PyClip& c) { return c.path; }, "the file it was read from ('' if none)")
      .def("__len__", [](const PyClip& c) { return c.clip.frames(); })
      .def("positions", &positions,
           "frames x points x 3 float64 world positions by forward kinematics, in skeleton units "
           "(points: Skeleton.points). Needs the skeleton's full channel layout.")
      .def("rotations", &rotations, py::arg("kind") = "quat", py::arg("space") = "local",
           "frames x bones x 4 (quat w x y z) | 3 x 3 (matrix) | 3 (expmap, radians) | 6 (6d: the matrix's first two "
           "columns) float64. space='local': each bone relative to its parent in the rest pose (ASF: C R C^-1, the "
           "root included); 'world': in the world frame.")
      .def(
          "resample", [](const PyClip& c, double fps) { return make_clip(resample(c.clip, fps), c.path); },
          py::arg("fps"), "the clip linearly resampled to `fps` (angles unwrapped first)")
      .def(
          "trim",
          [](const PyClip& c, std::optional<long long> start, std::optional<long long> stop) {
            const int n = c.clip.frames();
            const int a = slice_bound(start, n, 0), b = std::max(a, slice_bound(stop, n, n));
            return make_clip(frame_range(c.clip, a, b - a), c.path);
          },
          py::arg("start") = py::none(), py::arg("stop") = py::none(),
          "frames [start, stop) as a new clip, with Python slice rules (negatives count from the end)")
      .def(
          "mirror", [](const PyClip& c) { return make_clip(mirror_left_right(c.clip), c.path); },
          "left and right swapped (an ASF skeleton with mirror-image partners)")
      .def(
          "copy", [](const PyClip& c) { return make_clip(c.clip, c.path); }, "a clip with its own copy of the values")
      .def("__repr__", [](const PyClip& c) {
        std::string s = "<motiongen.Clip ";
        if (!c.path.empty()) s += "'" + c.path + "' ";
        return s + std::to_string(c.clip.frames()) + " frames x " + std::to_string(c.clip.channels()) +
               " channels at " + py::str(py::float_(c.clip.fps())).cast<std::string>() + " fps>";
      });

  m.def("load", &load_one, py::arg("path"), py::arg("asf") = py::none(), py::arg("fps") = py::none(),
        py::call_guard<py::gil_scoped_release>(),
        "Reads an .amc (with its ASF: `asf`, else found beside it or through a MANIFEST.tsv above it), .bvh or "
        ".asf (zero frames). `fps`: an AMC's rate (default its '# fps' comment, else 120). Raises motiongen.Error "
        "naming the file and line.");
  m.def("load_many", &load_many, py::arg("paths"), py::arg("threads") = 0, py::arg("asf") = py::none(),
        py::arg("fps") = py::none(), py::call_guard<py::gil_scoped_release>(),
        "load() of every path on `threads` threads (0: all cores), in order; the first file that fails raises.");
  m.def(
      "save",
      [](const PyClip& c, const std::string& path, bool asf) {
        const std::string ext = extension_of(path);
        if (ext != "amc" && ext != "bvh" && ext != "glb" && ext != "gltf")
          throw Error("output must end in .amc, .bvh, .glb or .gltf, not '." + ext + "'", path);
        if (ext == "glb" || ext == "gltf") {
          gltf::GltfSettings settings;
          settings.binary = ext == "glb";
          write_file_atomic(path, gltf::write_gltf(c.clip, settings));
          return std::vector<std::string>{path};
        }
        SaveOptions options;
        options.asf = asf;
        return save_motion(c.clip, path, options);
      },
      py::arg("clip"), py::arg("path"), py::arg("asf") = true, py::call_guard<py::gil_scoped_release>(),
      "Writes .amc (and, with asf=True or from a BVH, its .asf beside it), .bvh, or glTF 2.0 (.glb, .gltf: "
      "what `motiongen convert` writes), converting between the conventions; every file or none. Returns the "
      "paths written.");
  m.def(
      "render",
      [](const std::vector<ClipPtr>& clips, const std::string& path, const std::optional<std::vector<int>>& frames,
         const std::string& view, int cell, bool fixed, const std::optional<std::vector<std::string>>& labels) {
        const std::string ext = extension_of(path);
        if (ext != "png" && ext != "gif") throw Error("output must end in .png or .gif, not '." + ext + "'", path);
        render::RenderSettings s;
        if (frames) {  // (first, last[, step]), 0-based, last inclusive
          if (frames->size() < 2 || frames->size() > 3)
            throw Error("frames takes (first, last) or (first, last, step)");
          s.first = (*frames)[0];
          s.last = (*frames)[1];
          if (frames->size() == 3) s.step = (*frames)[2];
        }
        s.view = render::view_from_name(view);
        s.cell = cell;
        s.follow_root = !fixed;
        if (labels && labels->size() != clips.size()) throw Error("render: one label per clip");
        std::vector<render::LabeledClip> drawn;
        for (std::size_t i = 0; i < clips.size(); ++i) {
          const std::string& p = clips[i]->path;
          const std::string label = labels      ? (*labels)[i]
                                    : p.empty() ? "clip " + std::to_string(i + 1)
                                                : std::filesystem::path(p).filename().string();
          drawn.push_back({label, &clips[i]->clip, p});
        }
        py::gil_scoped_release release;
        write_file_atomic(path, ext == "png" ? render::render_png(drawn, s) : render::render_gif(drawn, s));
      },
      py::arg("clips"), py::arg("path"), py::arg("frames") = py::none(), py::arg("view") = "front",
      py::arg("cell") = 240, py::arg("fixed") = false, py::arg("labels") = py::none(),
      "Draws the clips' skeletons side by side, as `motiongen render` does: a filmstrip .png (8 frames evenly "
      "spread, or frames=(first, last, step), 0-based and inclusive) or an animated .gif; view 'front', 'side' "
      "or 'top'; cell pixels per drawing; fixed: one view box instead of following the root.");
  m.def(
      "concat",
      [](const std::vector<ClipPtr>& clips) {
        if (clips.empty()) throw Error("concat needs at least one clip");
        Clip out = clips.front()->clip;
        for (std::size_t i = 1; i < clips.size(); ++i) {
          if (std::abs(clips[i]->clip.fps() - out.fps()) > 1e-9)
            throw Error("concat: clip " + std::to_string(i) + " runs at " + std::to_string(clips[i]->clip.fps()) +
                        " fps, the first at " + std::to_string(out.fps()) + " (resample first)");
          out = concat_frames(out, clips[i]->clip);
        }
        return make_clip(std::move(out));
      },
      py::arg("clips"), "the clips' frames one after another (same channels; the first clip's rate and skeleton)");
}

}  // namespace motiongen::python

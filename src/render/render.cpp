#include "motiongen/render/render.h"

#include <gd.h>
#include <gdfonts.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen::render {

View view_from_name(const std::string& name) {
  if (name == "front") return View::front;
  if (name == "side") return View::side;
  if (name == "top") return View::top;
  throw Error("view must be front, side or top, not '" + name + "'");
}

void RenderSettings::validate() const {
  if (first < 0) throw Error("the first frame must be 0 or more");
  if (last >= 0 && last < first) throw Error("the last frame comes before the first");
  if (step < 0) throw Error("the frame step must be positive");
  if (cell < 32 || cell > 4096) throw Error("the cell size must be 32 to 4096 pixels");
}

std::vector<int> frames_drawn(const RenderSettings& s, int frames, double fps, bool gif) {
  s.validate();
  if (frames < 1) throw Error("the clip has no frames");
  const int last = s.last < 0 ? frames - 1 : s.last;
  if (s.first >= frames || last >= frames)
    throw Error("frames " + std::to_string(s.first + 1) + ".." + std::to_string(last + 1) +
                " are not all in the clip's " + std::to_string(frames) + " frames");
  std::vector<int> out;
  int step = s.step;
  if (step == 0 && gif) step = std::max(1, static_cast<int>(std::lround(fps / 30.0)));
  if (step == 0) {
    const int n = std::min(8, last - s.first + 1);
    for (int i = 0; i < n; ++i) out.push_back(s.first + (n == 1 ? 0 : (last - s.first) * i / (n - 1)));
    return out;
  }
  for (int f = s.first; f <= last; f += step) out.push_back(f);
  return out;
}

namespace {

constexpr int kLabel = 16;  // pixels above each row / drawing for its label

struct Projected {
  JointPositions p;
  std::vector<int> frames;
  double scale = 1;  // pixels per unit
  double ground = 0;
  double center = 0;  // the middle of the body's horizontal extent (where a fixed view box is centred)
};

// Screen coordinates of a point: u to the right, v up.
void project(View view, const Vec3& q, double& u, double& v) {
  switch (view) {
    case View::front:
      u = q.x, v = q.y;
      break;
    case View::side:
      u = -q.z, v = q.y;
      break;
    case View::top:
      u = q.x, v = -q.z;
      break;
  }
}

using Image = std::unique_ptr<gdImage, decltype(&gdImageDestroy)>;

Image blank(int w, int h) {
  Image im(gdImageCreate(w, h), &gdImageDestroy);
  if (!im) throw Error("render: cannot allocate a " + std::to_string(w) + " x " + std::to_string(h) + " image");
  gdImageColorAllocate(im.get(), 255, 255, 255);  // the first colour is the background
  return im;
}

// The body's extent over the frames drawn, for one scale per clip: the
// largest span about the root (follow_root) or over everything.
void fit(Projected& pr, const RenderSettings& s) {
  double umin = std::numeric_limits<double>::infinity(), umax = -umin, vmin = umin, vmax = -umin;
  for (int f : pr.frames) {
    double ru = 0, rv = 0;
    project(s.view, pr.p.at(f, 0), ru, rv);
    for (int k = 0; k < pr.p.points; ++k) {
      double u = 0, v = 0;
      project(s.view, pr.p.at(f, k), u, v);
      if (s.follow_root) u -= ru;
      umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
  }
  const double span = std::max({umax - umin, vmax - vmin, 1e-9});
  pr.scale = 0.85 * (s.cell - kLabel) / span;
  pr.ground = vmin;
  pr.center = (umin + umax) / 2;
}

void draw(gdImage* im, const Projected& pr, int frame, const RenderSettings& s, int x0, int y0, int color,
          int ground_color) {
  double ru = 0, rv = 0;
  project(s.view, pr.p.at(frame, 0), ru, rv);
  const int h = s.cell - kLabel;
  const double cx = x0 + s.cell / 2.0, base = y0 + kLabel + h * 0.925;
  const auto at = [&](int k, int& px, int& py) {
    double u = 0, v = 0;
    project(s.view, pr.p.at(frame, k), u, v);
    px = static_cast<int>(std::lround(cx + (u - (s.follow_root ? ru : pr.center)) * pr.scale));
    py = static_cast<int>(std::lround(base - (v - pr.ground) * pr.scale));
  };
  if (s.view != View::top)
    gdImageLine(im, x0 + 4, static_cast<int>(base), x0 + s.cell - 4, static_cast<int>(base), ground_color);
  gdImageSetThickness(im, std::max(1, s.cell / 120));
  for (int k = 0; k < pr.p.points; ++k) {
    const int parent = pr.p.parents[static_cast<std::size_t>(k)];
    if (parent < 0) continue;
    int ax = 0, ay = 0, bx = 0, by = 0;
    at(parent, ax, ay);
    at(k, bx, by);
    gdImageLine(im, ax, ay, bx, by, color);
  }
  gdImageSetThickness(im, 1);
}

void label(gdImage* im, int x, int y, const std::string& text, int color) {
  std::string t = text;
  gdImageString(im, gdFontGetSmall(), x, y, reinterpret_cast<unsigned char*>(t.data()), color);
}

std::vector<Projected> prepare(const std::vector<LabeledClip>& clips, const RenderSettings& s, bool gif) {
  if (clips.empty()) throw Error("nothing to render");
  std::vector<Projected> out;
  for (std::size_t k = 0; k < clips.size(); ++k) {
    const LabeledClip& c = clips[k];
    Projected pr;
    try {
      pr.p = forward_kinematics(*c.clip);
      RenderSettings own = s;
      if (gif && k > 0) {  // the first clip sets the frames; a shorter one holds its last
        const int last = c.clip->frames() - 1;
        own.first = std::min(own.first, last);
        own.last = std::min(own.last < 0 ? last : own.last, last);
      }
      pr.frames = frames_drawn(own, c.clip->frames(), c.clip->fps(), gif);
    } catch (const Error& e) {
      if (!e.file().empty()) throw;
      throw Error(e.reason(), c.source.empty() ? c.label : c.source);
    }
    fit(pr, s);
    out.push_back(std::move(pr));
  }
  return out;
}

// Call as take([&](int* size) { return gdImage...Ptr(..., size); }): the size is known only after the call.
template <class Encode>
std::string take(Encode encode) {
  int size = 0;
  void* data = encode(&size);
  if (!data) throw Error("render: the image encoder failed");
  std::string out(static_cast<const char*>(data), static_cast<std::size_t>(size));
  gdFree(data);
  return out;
}

// Colours of the clips, in turn.
constexpr int kPalette[][3] = {{31, 90, 170}, {200, 70, 40}, {40, 140, 70}, {140, 60, 160}, {90, 90, 90}};

}  // namespace

std::string render_png(const std::vector<LabeledClip>& clips, const RenderSettings& s) {
  const std::vector<Projected> prs = prepare(clips, s, false);
  std::size_t columns = 0;
  for (const Projected& p : prs) columns = std::max(columns, p.frames.size());
  const int row_h = s.cell + kLabel;
  Image im = blank(static_cast<int>(columns) * s.cell, static_cast<int>(prs.size()) * row_h);
  const int text = gdImageColorAllocate(im.get(), 30, 30, 30), ground = gdImageColorAllocate(im.get(), 190, 190, 190);
  for (std::size_t r = 0; r < prs.size(); ++r) {
    const auto& c = kPalette[r % 5];
    const int color = gdImageColorAllocate(im.get(), c[0], c[1], c[2]);
    const int y0 = static_cast<int>(r) * row_h;
    label(im.get(), 4, y0 + 2, clips[r].label, text);
    for (std::size_t k = 0; k < prs[r].frames.size(); ++k) {
      const int x0 = static_cast<int>(k) * s.cell;
      draw(im.get(), prs[r], prs[r].frames[k], s, x0, y0 + kLabel, color, ground);
      label(im.get(), x0 + 4, y0 + kLabel + 2, "frame " + std::to_string(prs[r].frames[k] + 1), text);
    }
  }
  return take([&](int* size) { return gdImagePngPtr(im.get(), size); });
}

std::string render_gif(const std::vector<LabeledClip>& clips, const RenderSettings& s) {
  const std::vector<Projected> prs = prepare(clips, s, true);
  const std::size_t steps = prs.front().frames.size();
  const int w = static_cast<int>(prs.size()) * s.cell, h = s.cell + kLabel;
  const double fps = clips.front().clip->fps();
  const int step_frames = steps > 1 ? prs.front().frames[1] - prs.front().frames[0] : 1;
  const int delay = std::max(2, static_cast<int>(std::lround(100.0 * step_frames / fps)));  // centiseconds
  std::string out;
  Image first = blank(w, h);
  // One global palette: the background, text, ground and the clip colours.
  const int text = gdImageColorAllocate(first.get(), 30, 30, 30);
  const int ground = gdImageColorAllocate(first.get(), 190, 190, 190);
  std::vector<int> colors;
  for (std::size_t r = 0; r < prs.size(); ++r) {
    const auto& c = kPalette[r % 5];
    colors.push_back(gdImageColorAllocate(first.get(), c[0], c[1], c[2]));
  }
  out += take([&](int* size) { return gdImageGifAnimBeginPtr(first.get(), size, 1, 0); });
  for (std::size_t k = 0; k < steps; ++k) {
    Image im = blank(w, h);
    gdImagePaletteCopy(im.get(), first.get());
    for (std::size_t r = 0; r < prs.size(); ++r) {
      const int x0 = static_cast<int>(r) * s.cell;
      const std::size_t i = std::min(k, prs[r].frames.size() - 1);
      label(im.get(), x0 + 4, 2, clips[r].label + "  " + std::to_string(prs[r].frames[i] + 1), text);
      draw(im.get(), prs[r], prs[r].frames[i], s, x0, 0, colors[r], ground);
    }
    out +=
        take([&](int* size) { return gdImageGifAnimAddPtr(im.get(), size, 0, 0, 0, delay, gdDisposalNone, nullptr); });
  }
  out += take([](int* size) { return gdImageGifAnimEndPtr(size); });
  return out;
}

}  // namespace motiongen::render

#include "motiongen/eval/generator_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/foot_skating.h"
#include "motiongen/mocap/math.h"

namespace motiongen::eval {

namespace {

constexpr const char* kMethods[] = {"model", "zero_velocity", "constant_velocity", "seed_mean", "nearest_neighbour"};
constexpr int kMethodCount = 5;

// Nearest-neighbour continuation: the database window whose last
// `match` frames (rotations) are closest to the seed's last `match` frames,
// continued for `h` frames; rotations copied (shifted by whole turns to join
// the seed), root motion copied as displacement from the seed's end.
Clip nearest_neighbour(const Clip& seed, const ManifestRow* self, const std::vector<DatasetClip>& db, int match,
                       int h) {
  const int C = seed.channels();
  std::vector<char> rot(static_cast<std::size_t>(C));
  for (int c = 0; c < C; ++c)
    rot[static_cast<std::size_t>(c)] = is_rotation_channel(seed.channel_names()[static_cast<std::size_t>(c)]);
  const int s0 = seed.frames() - match;
  double best = std::numeric_limits<double>::infinity();
  const Clip* best_clip = nullptr;
  int best_end = 0;
  for (const DatasetClip& d : db) {
    if (self && d.row == self) continue;  // never the clip being predicted
    const Clip& c = d.clip;
    if (c.channel_names() != seed.channel_names()) continue;
    for (int end = match; end + h <= c.frames(); end += 2) {
      double sum = 0;
      for (int t = 0; t < match && sum < best; ++t)
        for (int k = 0; k < C; ++k) {
          if (!rot[static_cast<std::size_t>(k)]) continue;
          const double e = wrap180(static_cast<double>(c.at(end - match + t, k)) - seed.at(s0 + t, k));
          sum += e * e;
        }
      if (sum < best) {
        best = sum;
        best_clip = &c;
        best_end = end;
      }
    }
  }
  Clip out = Clip::zeros(seed.skeleton(), seed.fps(), h);
  const int last = seed.frames() - 1;
  if (!best_clip) {  // nothing long enough: hold the last frame
    for (int f = 0; f < h; ++f) std::copy(seed.row(last), seed.row(last) + C, out.row(f));
    return out;
  }
  const Clip& src = *best_clip;
  for (int f = 0; f < h; ++f)
    for (int k = 0; k < C; ++k) {
      const std::string& n = seed.channel_names()[static_cast<std::size_t>(k)];
      const double v = src.at(best_end + f, k);
      if (n == "root.tx" || n == "root.tz")
        out.at(f, k) = static_cast<float>(seed.at(last, k) + v - src.at(best_end - 1, k));
      else if (rot[static_cast<std::size_t>(k)])
        out.at(f, k) = static_cast<float>(seed.at(last, k) + wrap180(v - seed.at(last, k)));
      else
        out.at(f, k) = static_cast<float>(v);
    }
  return out;
}

}  // namespace

std::vector<double> normalised_scales(const generator::Model& model, const Clip& clip) {
  const int C = clip.channels();
  std::vector<double> scale(static_cast<std::size_t>(C), 0.0);
  for (int c = 0; c < C; ++c) {
    std::string n = clip.channel_names()[static_cast<std::size_t>(c)];
    if (n == "root.ty") n = "root.height";
    float lo = 0, hi = 0;
    if (!model.training_range(n, &lo, &hi)) continue;
    // Non-constant channels only: a rotation must span at least 1 degree in
    // training (CMU fingers and clavicles are nearly constant, and a tiny
    // range would let a fraction of a degree dominate the normalised error).
    const double span = static_cast<double>(hi) - lo;
    const double floor = is_rotation_channel(clip.channel_names()[static_cast<std::size_t>(c)]) ? 1.0 : 0.01;
    if (span >= floor) scale[static_cast<std::size_t>(c)] = 1.0 / span;
  }
  return scale;
}

GeneratorEvalClips split_generator_eval_clips(const std::vector<DatasetClip>& clips,
                                              const std::vector<std::string>& trials,
                                              const std::vector<std::string>& database_trials) {
  auto listed = [](const std::vector<std::string>& list, const ManifestRow& row) {
    return std::find(list.begin(), list.end(), trial_id(row)) != list.end();
  };
  GeneratorEvalClips out;
  for (const auto& c : clips) {
    if (trials.empty() || listed(trials, *c.row)) out.test.push_back(c);
    // Never another held-out clip in the database.
    if (!database_trials.empty() ? listed(database_trials, *c.row) : (trials.empty() || !listed(trials, *c.row)))
      out.database.push_back(c);
  }
  return out;
}

GeneratorReport evaluate_generator(const generator::Model& model, const std::vector<DatasetClip>& test,
                                   const std::vector<DatasetClip>& database, const GeneratorEvalSettings& s) {
  GeneratorReport rep;
  rep.style = model.style();
  rep.horizons = s.horizons;
  rep.clips_used.assign(s.horizons.size(), 0);
  for (int m = 0; m < kMethodCount; ++m)
    rep.methods.push_back(
        {kMethods[m], std::vector<double>(s.horizons.size(), 0.0), std::vector<double>(s.horizons.size(), 0.0)});
  const int hmax = *std::max_element(s.horizons.begin(), s.horizons.end());
  for (const DatasetClip& dc : test) {
    const Clip& clip = dc.clip;
    if (clip.frames() < s.seed_frames + *std::min_element(s.horizons.begin(), s.horizons.end())) continue;
    const Clip seed = frame_range(clip, 0, s.seed_frames);
    const int h_avail = std::min(hmax, clip.frames() - s.seed_frames);
    const Clip truth = frame_range(clip, s.seed_frames, h_avail);
    const int C = clip.channels();
    const int last = s.seed_frames - 1;
    const std::vector<double> scale = normalised_scales(model, clip);
    // Predictions of every method, h_avail frames each.
    std::vector<Clip> pred;
    pred.push_back(model.generate(seed, h_avail));
    Clip zv = Clip::zeros(clip.skeleton(), clip.fps(), h_avail), cv = zv, sm = zv;
    std::vector<double> mean(static_cast<std::size_t>(C), 0.0);
    for (int f = 0; f < s.seed_frames; ++f)
      for (int c = 0; c < C; ++c)
        mean[static_cast<std::size_t>(c)] += seed.at(f, c) / static_cast<double>(s.seed_frames);
    for (int f = 0; f < h_avail; ++f)
      for (int c = 0; c < C; ++c) {
        const double a = seed.at(last, c), b = seed.at(std::max(0, last - 1), c);
        const std::string& n = clip.channel_names()[static_cast<std::size_t>(c)];
        zv.at(f, c) = static_cast<float>(a);
        cv.at(f, c) = static_cast<float>(a + (f + 1) * (a - b));
        sm.at(f, c) = static_cast<float>(n == "root.tx" || n == "root.tz" ? a : mean[static_cast<std::size_t>(c)]);
      }
    pred.push_back(zv);
    pred.push_back(cv);
    pred.push_back(sm);
    pred.push_back(nearest_neighbour(seed, dc.row, database, std::min(s.match_frames, s.seed_frames), h_avail));
    ClipErrors ce;
    ce.clip = dc.row ? dc.row->path : "";
    const FootSkating gen = foot_skating(pred[0]), real = foot_skating(truth);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    ce.skating_model = gen.found ? gen.speed : nan;
    ce.skating_real = real.found ? real.speed : nan;
    if (gen.found && real.found) {
      rep.skating_model += gen.speed;
      rep.skating_real += real.speed;
      ++rep.skating_clips;
    }
    ce.mse.assign(kMethodCount, {});
    ce.rmse_deg.assign(kMethodCount, {});
    for (std::size_t hi = 0; hi < s.horizons.size(); ++hi) {
      const int h = s.horizons[hi];
      if (h > h_avail) continue;
      ce.horizons.push_back(h);
      ++rep.clips_used[hi];
      for (int m = 0; m < kMethodCount; ++m) {
        double mse = 0, rmse = 0;
        for (int f = 0; f < h; ++f) {
          double se = 0, sd = 0;
          int ne = 0, nd = 0;
          for (int c = 0; c < C; ++c) {
            const bool r = is_rotation_channel(clip.channel_names()[static_cast<std::size_t>(c)]);
            double d = static_cast<double>(pred[static_cast<std::size_t>(m)].at(f, c)) - truth.at(f, c);
            if (r) d = wrap180(d);
            if (scale[static_cast<std::size_t>(c)] > 0) {
              se += d * d * scale[static_cast<std::size_t>(c)] * scale[static_cast<std::size_t>(c)];
              ++ne;
            }
            if (r) {
              sd += d * d;
              ++nd;
            }
          }
          mse += ne ? se / ne : 0;
          rmse += nd ? std::sqrt(sd / nd) : 0;
        }
        ce.mse[static_cast<std::size_t>(m)].push_back(mse / h);
        ce.rmse_deg[static_cast<std::size_t>(m)].push_back(rmse / h);
        rep.methods[static_cast<std::size_t>(m)].mse[hi] += mse / h;
        rep.methods[static_cast<std::size_t>(m)].rmse_deg[hi] += rmse / h;
      }
    }
    rep.clips.push_back(std::move(ce));
  }
  if (rep.skating_clips > 0) {
    rep.skating_model /= rep.skating_clips;
    rep.skating_real /= rep.skating_clips;
  } else {
    rep.skating_model = rep.skating_real = std::numeric_limits<double>::quiet_NaN();
  }
  for (auto& m : rep.methods)
    for (std::size_t hi = 0; hi < s.horizons.size(); ++hi)
      if (rep.clips_used[hi] > 0) {
        m.mse[hi] /= rep.clips_used[hi];
        m.rmse_deg[hi] /= rep.clips_used[hi];
      } else {
        m.mse[hi] = m.rmse_deg[hi] = std::numeric_limits<double>::quiet_NaN();
      }
  return rep;
}

std::string generator_report_json(const GeneratorReport& r) {
  nlohmann::json j;
  j["style"] = r.style;
  j["clips_used"] = r.clips_used;
  j["horizons"] = r.horizons;
  if (!r.database.empty()) j["nearest_neighbour_database"] = r.database;
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  for (const MethodErrors& m : r.methods) {
    nlohmann::json mse = nlohmann::json::array(), rmse = nlohmann::json::array();
    for (std::size_t i = 0; i < m.mse.size(); ++i) {
      mse.push_back(num(m.mse[i]));
      rmse.push_back(num(m.rmse_deg[i]));
    }
    j[m.name] = {{"mse", mse}, {"rmse_deg", rmse}};
  }
  nlohmann::json clips = nlohmann::json::array();
  for (const ClipErrors& c : r.clips) {
    nlohmann::json e = {{"clip", c.clip},
                        {"horizons", c.horizons},
                        {"foot_skating", {{"model", num(c.skating_model)}, {"real", num(c.skating_real)}}}};
    for (int m = 0; m < kMethodCount; ++m)
      e[kMethods[m]] = {{"mse", c.mse[static_cast<std::size_t>(m)]},
                        {"rmse_deg", c.rmse_deg[static_cast<std::size_t>(m)]}};
    clips.push_back(e);
  }
  j["per_clip"] = clips;
  j["foot_skating"] = {{"model", num(r.skating_model)},
                       {"real", num(r.skating_real)},
                       {"clips", r.skating_clips},
                       {"unit", "rest leg lengths per second"},
                       {"measure",
                        "horizontal speed of the feet's ball and toe points weighted by nearness to the ground "
                        "(2 - 2^(h/H), H = 0.03 rest leg lengths), over the generated frames and over the real frames "
                        "they continue"}};
  return j.dump();
}

}  // namespace motiongen::eval

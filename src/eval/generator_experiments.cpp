#include "motiongen/eval/generator_experiments.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "motiongen/eval/generator_eval.h"
#include "motiongen/eval/repair_baselines.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/math.h"

namespace motiongen::eval {

namespace {

std::pair<double, double> mean_sd(const std::vector<double>& v) {
  if (v.empty()) return {std::nan(""), std::nan("")};
  double m = 0;
  for (double x : v) m += x / static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return {m, v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0};
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string clip_name(const DatasetClip& c) { return c.row ? c.row->path : std::string(); }

}  // namespace

void ReconstructionSettings::validate() const {
  if (context < 1) throw Error("reconstruction context must be at least 1 frame");
  if (stride < 1) throw Error("reconstruction stride must be positive");
  if (ahead < 1) throw Error("reconstruction must predict at least 1 frame ahead");
}

ReconstructionReport reconstruct(const generator::Model& model, const std::vector<DatasetClip>& clips,
                                 const ReconstructionSettings& s) {
  s.validate();
  ReconstructionReport rep;
  rep.style = model.style();
  // The model looks at most this many frames back.
  const int lookback = model.settings().window + model.settings().rate_step;
  double res = 0, tot = 0;
  std::vector<double> mses, rmses;
  for (const DatasetClip& dc : clips) {
    const Clip& clip = dc.clip;
    const int first = s.context + s.ahead - 1;  // the first predicted frame
    if (clip.frames() <= first) continue;
    const std::vector<double> scale = normalised_scales(model, clip);
    const int C = clip.channels();
    const int curve = s.curve_channel.empty() ? -1 : clip.find_channel(s.curve_channel);
    if (!s.curve_channel.empty() && curve < 0) throw Error("no channel '" + s.curve_channel + "' in " + clip_name(dc));
    ClipReconstruction cr;
    cr.clip = clip_name(dc);
    std::vector<double> truth_ref(static_cast<std::size_t>(C));
    for (int c = 0; c < C; ++c) truth_ref[static_cast<std::size_t>(c)] = clip.at(first, c);
    // Normalised truth of every predicted frame, for the R^2 denominator.
    std::vector<double> tsum(static_cast<std::size_t>(C), 0.0), tsq(static_cast<std::size_t>(C), 0.0);
    double sum_mse = 0, sum_rmse = 0;
    for (int t = first; t < clip.frames(); t += s.stride) {
      const int end = t - s.ahead + 1;  // the true past ends before this frame
      const int from = std::max(0, end - lookback);
      const Clip gen = model.generate(frame_range(clip, from, end - from), s.ahead);
      const int k = s.ahead - 1;  // the predicted frame t
      double se = 0, sd = 0;
      int ne = 0, nd = 0;
      for (int c = 0; c < C; ++c) {
        const bool rot = is_rotation_channel(clip.channel_names()[static_cast<std::size_t>(c)]);
        double d = static_cast<double>(gen.at(k, c)) - clip.at(t, c);
        double tv = clip.at(t, c);
        if (rot) {
          d = wrap180(d);
          tv = truth_ref[static_cast<std::size_t>(c)] + wrap180(tv - truth_ref[static_cast<std::size_t>(c)]);
        }
        const double w = scale[static_cast<std::size_t>(c)];
        if (w > 0) {
          se += d * d * w * w;
          ++ne;
          tsum[static_cast<std::size_t>(c)] += tv * w;
          tsq[static_cast<std::size_t>(c)] += tv * w * tv * w;
        }
        if (rot) {
          sd += d * d;
          ++nd;
        }
      }
      cr.ss_res += se;
      sum_mse += ne ? se / ne : 0;
      sum_rmse += nd ? std::sqrt(sd / nd) : 0;
      if (curve >= 0) {
        const double ref = clip.at(t, curve);
        cr.actual.push_back(clip.at(t, curve));
        // The prediction on the truth's branch of whole turns.
        cr.predicted.push_back(static_cast<float>(ref + wrap180(gen.at(k, curve) - ref)));
      }
      ++cr.frames;
    }
    for (int c = 0; c < C; ++c)
      if (cr.frames > 0)
        cr.ss_tot += tsq[static_cast<std::size_t>(c)] -
                     tsum[static_cast<std::size_t>(c)] * tsum[static_cast<std::size_t>(c)] / cr.frames;
    cr.mse = sum_mse / std::max(1, cr.frames);
    cr.rmse_deg = sum_rmse / std::max(1, cr.frames);
    res += cr.ss_res;
    tot += cr.ss_tot;
    mses.push_back(cr.mse);
    rmses.push_back(cr.rmse_deg);
    rep.clips.push_back(std::move(cr));
  }
  std::tie(rep.mse_mean, rep.mse_sd) = mean_sd(mses);
  std::tie(rep.rmse_mean, rep.rmse_sd) = mean_sd(rmses);
  rep.r2 = tot > 0 ? 1.0 - res / tot : std::nan("");
  return rep;
}

std::string reconstruction_json(const ReconstructionReport& r) {
  nlohmann::json j;
  j["style"] = r.style;
  j["clips_used"] = r.clips.size();
  j["mse"] = {{"mean", num(r.mse_mean)}, {"sd", num(r.mse_sd)}};
  j["rmse_deg"] = {{"mean", num(r.rmse_mean)}, {"sd", num(r.rmse_sd)}};
  j["r2"] = num(r.r2);
  nlohmann::json clips = nlohmann::json::array();
  for (const auto& c : r.clips) {
    nlohmann::json e = {{"clip", c.clip},
                        {"frames", c.frames},
                        {"mse", c.mse},
                        {"rmse_deg", c.rmse_deg},
                        {"r2", c.ss_tot > 0 ? num(1.0 - c.ss_res / c.ss_tot) : nlohmann::json(nullptr)}};
    if (!c.actual.empty()) e["curve"] = {{"predicted", c.predicted}, {"actual", c.actual}};
    clips.push_back(e);
  }
  j["per_clip"] = clips;
  return j.dump();
}

void RepairExperimentSettings::validate() const {
  if (gaps.empty() || joints.empty()) throw Error("the repair experiment needs gap lengths and joint counts");
  for (int g : gaps)
    if (g < 1) throw Error("repair gaps must be positive");
  for (int j : joints)
    if (j < 1) throw Error("repair joint counts must be positive");
  if (cases < 1 || context < 1) throw Error("repair cases and context must be positive");
}

RepairReport repair_experiment(const generator::Model& model, const std::vector<DatasetClip>& clips,
                               const RepairExperimentSettings& s) {
  s.validate();
  RepairReport rep;
  rep.style = model.style();
  for (int g : s.gaps)
    for (int jn : s.joints) rep.cells.push_back({g, jn, 0, 0, 0, 0});
  for (std::size_t ci = 0; ci < clips.size(); ++ci) {
    const Clip& clip = clips[ci].clip;
    std::vector<std::string> pool;
    for (const std::string& b : s.bones) {
      const int bi = clip.skeleton()->find_bone(b);
      if (bi >= 0 && !clip.skeleton()->bone(bi).dofs.empty()) pool.push_back(b);
    }
    // One generator per clip: a clip's cases do not depend on the others.
    std::mt19937 rng(s.seed * 7919u + static_cast<unsigned>(ci));
    for (RepairCell& cell : rep.cells) {
      if (static_cast<int>(pool.size()) < cell.joints) continue;
      const int hi = clip.frames() - cell.gap - 1;  // one true frame after the gap
      if (hi < s.context) continue;
      for (int k = 0; k < s.cases; ++k) {
        std::vector<std::string> bones = pool;
        std::shuffle(bones.begin(), bones.end(), rng);
        bones.resize(static_cast<std::size_t>(cell.joints));
        const int first = std::uniform_int_distribution<int>(s.context, hi)(rng);
        const int last = first + cell.gap - 1;
        const std::vector<int> chans = bone_channels(clip, bones);
        const Clip fills[3] = {generator::repair(model, clip, bones, first, last),
                               repair_linear(clip, bones, first, last), repair_cubic(clip, bones, first, last)};
        double err[3] = {0, 0, 0};
        for (int m = 0; m < 3; ++m) {
          double sum = 0;
          for (int f = first; f <= last; ++f)
            for (int c : chans) {
              const double d = wrap180(static_cast<double>(fills[m].at(f, c)) - clip.at(f, c));
              sum += d * d;
            }
          err[m] = std::sqrt(sum / std::max<std::size_t>(1, chans.size() * static_cast<std::size_t>(cell.gap)));
        }
        cell.model += err[0];
        cell.linear += err[1];
        cell.cubic += err[2];
        ++cell.cases;
      }
    }
  }
  for (RepairCell& c : rep.cells)
    if (c.cases > 0) {
      c.model /= c.cases;
      c.linear /= c.cases;
      c.cubic /= c.cases;
    } else {
      c.model = c.linear = c.cubic = std::nan("");
    }
  return rep;
}

std::string repair_json(const RepairReport& r) {
  nlohmann::json j;
  j["style"] = r.style;
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& c : r.cells)
    cells.push_back({{"gap", c.gap},
                     {"joints", c.joints},
                     {"cases", c.cases},
                     {"model", num(c.model)},
                     {"linear", num(c.linear)},
                     {"cubic", num(c.cubic)}});
  j["cells"] = cells;
  return j.dump();
}

std::vector<double> pose_speed(const Clip& clip) {
  std::vector<int> rot;
  for (int c = 0; c < clip.channels(); ++c)
    if (is_rotation_channel(clip.channel_names()[static_cast<std::size_t>(c)])) rot.push_back(c);
  std::vector<double> v;
  for (int f = 0; f + 1 < clip.frames(); ++f) {
    double s = 0;
    for (int c : rot) {
      const double d = wrap180(static_cast<double>(clip.at(f + 1, c)) - clip.at(f, c));
      s += d * d;
    }
    v.push_back(std::sqrt(s));
  }
  return v;
}

void TransitionSettings::validate() const {
  if (styles.empty()) throw Error("the transition experiment needs at least one style");
  if (frames < 1 || seed_frames < 2 || around < 0) throw Error("transition frames and seed frames must be positive");
}

namespace {

// Max pose speed of the steps within +-around of the step into frame `boundary`.
double peak_at(const std::vector<double>& speed, int boundary, int around) {
  double p = 0;
  for (int i = boundary - 1 - around; i <= boundary - 1 + around; ++i)
    if (i >= 0 && i < static_cast<int>(speed.size())) p = std::max(p, speed[static_cast<std::size_t>(i)]);
  return p;
}

}  // namespace

TransitionReport transition_experiment(const generator::Bank& bank, const std::vector<DatasetClip>& seeds,
                                       const std::vector<DatasetClip>& real, const TransitionSettings& s) {
  s.validate();
  TransitionReport rep;
  rep.styles = s.styles;
  std::vector<std::pair<const generator::Model*, int>> parts;
  for (const std::string& st : s.styles) {
    const generator::Model* m = bank.find(st);
    if (!m) throw Error("no model of style '" + st + "' in the bank");
    parts.emplace_back(m, s.frames);
  }
  std::vector<double> speeds;
  std::vector<const DatasetClip*> last_style;
  for (const DatasetClip& dc : real) {
    if (!dc.row || std::find(s.styles.begin(), s.styles.end(), dc.row->style) == s.styles.end()) continue;
    const auto v = pose_speed(dc.clip);
    speeds.insert(speeds.end(), v.begin(), v.end());
    if (dc.row->style == s.styles.back()) last_style.push_back(&dc);
  }
  if (speeds.empty()) throw Error("no real clip of the transition's styles");
  std::sort(speeds.begin(), speeds.end());
  rep.real_p99 =
      speeds[std::min(speeds.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(speeds.size())))];
  int seams = 0, within = 0, naive_within = 0;
  for (const DatasetClip& dc : seeds) {
    if (dc.clip.frames() < s.seed_frames) continue;
    const Clip seed = frame_range(dc.clip, 0, s.seed_frames);
    TransitionCase tc;
    tc.seed_clip = clip_name(dc);
    const Clip out = generator::generate_sequence(seed, parts);
    const std::vector<double> v = pose_speed(out);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const double p = peak_at(v, s.seed_frames + static_cast<int>(k) * s.frames, s.around);
      tc.seam_peaks.push_back(p);
      ++seams;
      within += p <= rep.real_p99;
    }
    // Naive cut: the seed followed by a real clip of the last style.
    const DatasetClip* other = nullptr;
    for (std::size_t k = 0; k < last_style.size() && !other; ++k) {
      const DatasetClip* c = last_style[(rep.cases.size() + k) % last_style.size()];
      if (c->row != dc.row && c->clip.channel_names() == seed.channel_names()) other = c;
    }
    if (other) {
      tc.naive_peak = peak_at(pose_speed(concat_frames(seed, other->clip)), s.seed_frames, s.around);
      naive_within += tc.naive_peak <= rep.real_p99;
    } else {
      tc.naive_peak = std::nan("");
    }
    rep.cases.push_back(std::move(tc));
  }
  if (rep.cases.empty()) throw Error("no seed clip has " + std::to_string(s.seed_frames) + " frames");
  rep.seams_within = seams ? static_cast<double>(within) / seams : std::nan("");
  int naive_cases = 0;
  for (const auto& c : rep.cases) naive_cases += std::isfinite(c.naive_peak);
  rep.naive_within = naive_cases ? static_cast<double>(naive_within) / naive_cases : std::nan("");
  return rep;
}

std::string transition_json(const TransitionReport& r) {
  nlohmann::json j;
  j["styles"] = r.styles;
  j["real_p99_deg_per_frame"] = r.real_p99;
  j["seams_within_real_range"] = num(r.seams_within);
  j["naive_cut_within_real_range"] = num(r.naive_within);
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : r.cases) {
    nlohmann::json peaks = nlohmann::json::array();
    for (double p : c.seam_peaks) peaks.push_back(num(p));
    cases.push_back({{"seed_clip", c.seed_clip}, {"seam_peaks", peaks}, {"naive_peak", num(c.naive_peak)}});
  }
  j["cases"] = cases;
  return j.dump();
}

}  // namespace motiongen::eval

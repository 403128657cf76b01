// Model selection for the CMU-Mocap benchmark on validation files carved from
// its train split (see benchmark_selection.h).
#include "motiongen/eval/benchmark_selection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "motiongen/mocap/error.h"

namespace motiongen::eval {

void BenchmarkSelectionSettings::validate() const {
  if (min_files < 2) throw Error("an action needs at least 2 train files to give one to validation");
  if (window_stride < 1) throw Error("the validation window stride must be >= 1");
  if (clamp_margins.empty()) throw Error("at least one clamp margin is needed");
  for (double m : clamp_margins)
    if (!(m >= 0)) throw Error("clamp margins must be >= 0 (infinity: no clamping)");
}

std::vector<BenchmarkCandidate> default_benchmark_candidates() {
  std::vector<BenchmarkCandidate> out;
  out.push_back({"gru-1x256", benchmark_model_settings(generator::Settings{})});
  // A DCT candidate: 12 blocks, lr 1e-3, no dropout (24 blocks, lr 3e-4 and
  // dropout 0.1 were worse on the same validation files, docs/results.md);
  // what varies is the window, the inputs and the loss's terms.
  struct Dct {
    int window;
    bool absolute = false;
    double velocity_loss = 0;
    double short_context = 0;
    generator::Loss loss = generator::Loss::mse;
  };
  const auto text = [](double v) {
    std::ostringstream o;
    o << v;  // 1, 0.5
    return o.str();
  };
  const auto add = [&out, &text](const Dct& d) {
    BenchmarkModelSettings s = benchmark_model_settings(generator::Settings::dct());
    s.generator.window = d.window;
    s.generator.dct_absolute = d.absolute;
    s.generator.velocity_loss = d.velocity_loss;
    s.generator.short_context = d.short_context;
    s.generator.loss = d.loss;
    std::string name = "dct-w" + std::to_string(d.window) + "-b" + std::to_string(s.generator.layers);
    if (d.absolute) name += "-abs";
    if (d.velocity_loss > 0) name += "-vel" + text(d.velocity_loss);
    if (d.short_context > 0) name += "-short" + text(d.short_context);
    if (d.loss != generator::Loss::mse) name += "-l2";
    out.push_back({name, s});
  };
  add({50});  // the recipe chosen before (relative inputs; windows 10 and 25 were worse)
  for (int window : {10, 25, 50}) add({window, true});
  add({50, true, 1.0});
  add({50, true, 0, 0.5});
  add({50, true, 0, 0, generator::Loss::frame_l2});
  return out;
}

BenchmarkModelSettings BenchmarkSelection::chosen_settings() const {
  const CandidateScore& c = candidates.at(static_cast<std::size_t>(chosen));
  BenchmarkModelSettings s = c.settings;
  s.clamp_margin = clamp_margins.at(static_cast<std::size_t>(c.best_margin));
  return s;
}

void carve_validation(const std::vector<SplitFile>& files, const BenchmarkSelectionSettings& settings,
                      std::vector<SplitFile>* train, std::vector<SplitFile>* val) {
  std::map<std::string, std::vector<std::size_t>> by_action;  // sorted by action
  for (std::size_t i = 0; i < files.size(); ++i) by_action[files[i].action].push_back(i);
  std::mt19937 rng(settings.seed);
  std::vector<char> is_val(files.size(), 0);
  for (const auto& [action, idx] : by_action) {
    if (static_cast<int>(idx.size()) < settings.min_files) continue;
    is_val[idx[std::uniform_int_distribution<std::size_t>(0, idx.size() - 1)(rng)]] = 1;
  }
  for (std::size_t i = 0; i < files.size(); ++i) (is_val[i] ? val : train)->push_back(files[i]);
}

namespace {

// <data>/train carved; an error naming the folder when nothing could be.
void carve_train_split(const std::string& data, const BenchmarkSelectionSettings& settings,
                       std::vector<SplitFile>* train, std::vector<SplitFile>* val) {
  carve_validation(load_split(data, "train"), settings, train, val);
  if (val->empty())
    throw Error("no train action has " + std::to_string(settings.min_files) + " files to carve validation from",
                data + "/train");
}

}  // namespace

std::vector<double> validation_error(const std::vector<SplitFile>& val, const Predictor& predict, int stride) {
  std::map<std::string, std::pair<std::vector<double>, int>> per_action;  // summed errors, windows
  for (const SplitFile& f : val) {
    std::vector<int> starts;
    for (int s = 0; s + kObserved + kPredicted <= f.seq.frames; s += stride) starts.push_back(s);
    if (starts.empty()) continue;
    const std::vector<double> e = mean_error(f.seq, starts, predict);
    auto& [sum, count] = per_action[f.action];
    sum.resize(e.size(), 0.0);
    for (std::size_t k = 0; k < e.size(); ++k) sum[k] += e[k] * static_cast<double>(starts.size());
    count += static_cast<int>(starts.size());
  }
  if (per_action.empty()) throw Error("no validation file is long enough for a benchmark window");
  std::vector<double> out(kReportFrames.size(), 0.0);
  for (const auto& [action, acc] : per_action)
    for (std::size_t k = 0; k < kReportFrames.size(); ++k)
      out[k] +=
          acc.first[static_cast<std::size_t>(kReportFrames[k])] / acc.second / static_cast<double>(per_action.size());
  return out;
}

BenchmarkSelection select_benchmark_model(const std::string& data, const std::vector<BenchmarkCandidate>& candidates,
                                          const BenchmarkSelectionSettings& settings,
                                          const SelectionProgress& progress) {
  settings.validate();
  if (candidates.empty()) throw Error("no candidate models to select from");
  std::vector<SplitFile> train, val;
  carve_train_split(data, settings, &train, &val);
  BenchmarkSelection out;
  for (const SplitFile& f : val) {
    out.val_files.push_back(f.path);
    if (std::find(out.val_actions.begin(), out.val_actions.end(), f.action) == out.val_actions.end())
      out.val_actions.push_back(f.action);
  }
  out.clamp_margins = settings.clamp_margins;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    CandidateScore score;
    score.name = candidates[i].name;
    score.settings = candidates[i].settings;
    if (settings.candidate_minutes > 0) score.settings.generator.max_minutes = settings.candidate_minutes;
    score.settings.generator.checkpoint.clear();
    const BenchmarkSeries series = benchmark_series(train, score.settings);
    generator::TrainReport rep;
    const generator::Model model = train_benchmark_model(series, score.settings, &rep);
    score.train_seconds = rep.epochs.back().seconds;
    score.epochs = static_cast<int>(rep.epochs.size());
    score.best_epoch = rep.best_epoch;
    const std::vector<BenchmarkChannel> channels = channels_of(model, score.name);
    for (double margin : settings.clamp_margins) {
      score.errors.push_back(validation_error(val, benchmark_predictor(model, channels, static_cast<float>(margin)),
                                              settings.window_stride));
      double sum = 0;
      for (double e : score.errors.back()) sum += e;
      score.mean.push_back(sum / static_cast<double>(score.errors.back().size()));
    }
    score.best_margin = static_cast<int>(std::min_element(score.mean.begin(), score.mean.end()) - score.mean.begin());
    out.candidates.push_back(score);
    if (progress) progress(out.candidates.back(), static_cast<int>(i), static_cast<int>(candidates.size()));
  }
  const auto best = [](const CandidateScore& c) { return c.mean[static_cast<std::size_t>(c.best_margin)]; };
  for (std::size_t i = 1; i < out.candidates.size(); ++i)
    if (best(out.candidates[i]) < best(out.candidates[static_cast<std::size_t>(out.chosen)]))
      out.chosen = static_cast<int>(i);
  return out;
}

LearningCurve benchmark_learning_curve(const std::string& data, const BenchmarkCandidate& candidate,
                                       const std::vector<double>& minutes, const BenchmarkSelectionSettings& settings,
                                       const std::function<void(const CurvePoint&)>& progress) {
  settings.validate();
  if (minutes.empty()) throw Error("a learning curve needs at least one time");
  for (std::size_t k = 0; k < minutes.size(); ++k)
    if (!(minutes[k] > 0) || (k > 0 && minutes[k] <= minutes[k - 1]))
      throw Error("learning-curve times must be positive and ascending");
  std::vector<SplitFile> train, val;
  carve_train_split(data, settings, &train, &val);
  LearningCurve curve;
  curve.name = candidate.name;
  for (const SplitFile& f : val) curve.val_files.push_back(f.path);
  BenchmarkModelSettings s = candidate.settings;
  s.generator.max_minutes = minutes.back();
  s.generator.epochs = std::max(s.generator.epochs, 1000000);  // the time ends the run, not an epoch count
  s.generator.checkpoint.clear();
  const BenchmarkSeries series = benchmark_series(train, s);
  generator::Snapshots snaps;
  snaps.minutes = minutes;
  snaps.take = [&](const generator::Model& model, double at, const generator::EpochReport& last) {
    CurvePoint p;
    p.minutes = at;
    p.epochs = last.epoch;
    const std::vector<BenchmarkChannel> channels = channels_of(model, candidate.name);
    p.val_euler = validation_error(val, benchmark_predictor(model, channels, static_cast<float>(s.clamp_margin)),
                                   settings.window_stride);
    for (double e : p.val_euler) p.mean += e / static_cast<double>(p.val_euler.size());
    curve.points.push_back(p);
    if (progress) progress(p);
  };
  generator::TrainReport rep;
  generator::train_series(series.series, "cmu-mocap", s.generator, &rep, {}, {}, snaps);
  return curve;
}

std::string learning_curve_json(const LearningCurve& curve) {
  using nlohmann::json;
  json points = json::array();
  for (const CurvePoint& p : curve.points)
    points.push_back({{"minutes", p.minutes}, {"epochs", p.epochs}, {"val_euler", p.val_euler}, {"mean", p.mean}});
  return json{
      {"name", curve.name}, {"validation_files", curve.val_files}, {"frames", kReportFrames}, {"points", points}}
      .dump();
}

std::string selection_json(const BenchmarkSelection& sel) {
  using nlohmann::json;
  const auto margin = [](double m) { return std::isfinite(m) ? json(m) : json(nullptr); };
  json margins = json::array();
  for (double m : sel.clamp_margins) margins.push_back(margin(m));
  json cands = json::array();
  for (const CandidateScore& c : sel.candidates) {
    const generator::Settings& g = c.settings.generator;
    json errs = json::array();
    for (std::size_t k = 0; k < c.errors.size(); ++k)
      errs.push_back({{"clamp_margin", margin(sel.clamp_margins[k])}, {"val_euler", c.errors[k]}, {"mean", c.mean[k]}});
    cands.push_back(
        {{"name", c.name},
         {"arch", generator::arch_name(g.arch)},
         {"layers", g.layers},
         {"hidden", g.arch == generator::Arch::dct ? json(nullptr) : json(g.hidden)},
         {"window", g.window},
         {"lr", g.lr},
         {"dropout", g.dropout},
         {"loss", generator::loss_name(g.loss)},
         {"velocity_loss", g.velocity_loss},
         {"dct_input", g.arch == generator::Arch::dct ? json(g.dct_absolute ? "absolute" : "relative") : json(nullptr)},
         {"short_context", g.short_context},
         {"budget_minutes", g.max_minutes},
         {"train_seconds", c.train_seconds},
         {"epochs", c.epochs},
         {"best_epoch", c.best_epoch},
         {"by_clamp_margin", errs},
         {"best_clamp_margin", margin(sel.clamp_margins[static_cast<std::size_t>(c.best_margin)])},
         {"val_mean", c.mean[static_cast<std::size_t>(c.best_margin)]}});
  }
  const CandidateScore& ch = sel.candidates.at(static_cast<std::size_t>(sel.chosen));
  return json{{"validation",
               {{"files", sel.val_files},
                {"actions", sel.val_actions},
                {"metric",
                 "Euler-angle L2 of the 8-sample protocol, every window (stride apart) of each file, "
                 "mean over the validation actions and the six report horizons"}}},
              {"clamp_margins", margins},
              {"candidates", cands},
              {"chosen", ch.name},
              {"chosen_clamp_margin", margin(sel.clamp_margins[static_cast<std::size_t>(ch.best_margin)])},
              {"why", "lowest validation mean (" + std::to_string(ch.mean[static_cast<std::size_t>(ch.best_margin)]) +
                          ") of " + std::to_string(sel.candidates.size()) + " candidates; the test split was not read"}}
      .dump();
}

}  // namespace motiongen::eval

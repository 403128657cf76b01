// Inner cross-validation over a grid of candidates; the named grids.
#include "motiongen/recognition/selection.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "motiongen/mocap/error.h"

namespace motiongen::recognition {

InnerFolds inner_folds(const std::vector<discriminator::TrainingClip>& clips, const std::vector<std::string>& styles,
                       unsigned seed, int trial_folds, int max_subject_folds) {
  std::map<std::string, std::vector<int>> of_style;
  std::map<std::string, std::set<std::string>> subjects_of;
  for (std::size_t i = 0; i < clips.size(); ++i) {
    of_style[clips[i].style].push_back(static_cast<int>(i));
    subjects_of[clips[i].style].insert(clips[i].subject);
  }
  bool by_subject = true;
  std::vector<std::string> single;  // styles of one clip: trained on in every fold, never validated
  for (const std::string& s : styles) {
    const std::size_t n = of_style[s].size();
    if (n == 0) throw Error("style '" + s + "' has no training clip");
    if (n == 1) single.push_back(s);
    if (subjects_of[s].size() < 2) by_subject = false;
  }
  if (single.size() == styles.size())
    throw Error("every style has a single training clip: choosing settings by cross-validation needs a style with 2");
  InnerFolds out;
  constexpr int kAlwaysTrain = -2;
  std::vector<int> fold_of(clips.size(), -1);
  int folds = 0;
  if (by_subject) {
    std::set<std::string> subjects;
    for (const auto& c : clips)
      if (of_style.count(c.style) && std::find(styles.begin(), styles.end(), c.style) != styles.end())
        subjects.insert(c.subject);
    folds = std::min(static_cast<int>(subjects.size()), std::max(max_subject_folds, 2));
    std::map<std::string, int> fold_of_subject;
    int next = 0;
    for (const std::string& s : subjects) fold_of_subject[s] = next++ % folds;
    for (std::size_t i = 0; i < clips.size(); ++i) fold_of[i] = fold_of_subject[clips[i].subject];
    out.rule = "by subject (" + std::to_string(subjects.size()) + " subjects, " + std::to_string(folds) + " folds)";
  } else {
    folds = std::max(trial_folds, 2);
    std::mt19937 rng(seed);
    for (const std::string& s : styles) {
      std::vector<int> idx = of_style[s];
      std::shuffle(idx.begin(), idx.end(), rng);
      for (std::size_t k = 0; k < idx.size(); ++k)
        fold_of[static_cast<std::size_t>(idx[k])] = idx.size() == 1 ? kAlwaysTrain : static_cast<int>(k) % folds;
    }
    out.rule = "by trial (" + std::to_string(folds) + " folds; a style is performed by fewer than 2 subjects)";
    for (const std::string& s : single)
      out.rule += "; style '" + s + "' has a single clip: trained on in every fold, never validated";
  }
  for (int f = 0; f < folds; ++f) {
    InnerFold fold;
    for (std::size_t i = 0; i < clips.size(); ++i) {
      if (fold_of[i] == kAlwaysTrain)
        fold.train.push_back(static_cast<int>(i));
      else if (fold_of[i] >= 0)  // (-1: a style outside `styles`)
        (fold_of[i] == f ? fold.validation : fold.train).push_back(static_cast<int>(i));
    }
    if (!fold.validation.empty() && !fold.train.empty()) out.folds.push_back(std::move(fold));
  }
  return out;
}

namespace {

bool better(const CandidateScore& a, const CandidateScore& b) {
  if (a.accuracy != b.accuracy) return a.accuracy > b.accuracy;
  return a.accepted_right > b.accepted_right;
}

void summarise(CandidateScore& c, const std::vector<int>& truth, int styles, double target) {
  int right = 0, accepted_right = 0, n = 0;
  const RejectionLimits limits = fit_limits(c.oof, truth, styles, target);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Scores& s = c.oof[i];
    if (s.style < 0) continue;
    ++n;
    if (s.style != truth[i]) continue;
    ++right;
    if (limits.accepts(s)) ++accepted_right;
  }
  c.accuracy = n ? static_cast<double>(right) / n : 0.0;
  c.accepted_right = n ? static_cast<double>(accepted_right) / n : 0.0;
}

}  // namespace

std::unique_ptr<Method> train_with(const Trainer& trainer, const MethodSpec& spec,
                                   const std::vector<discriminator::TrainingClip>& clips,
                                   const std::vector<std::string>& styles, int threads) {
  return trainer ? trainer(spec, clips, styles, threads) : train_method(spec, clips, styles, threads);
}

int Selection::best_of(MethodKind kind) const {
  int best = -1;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].spec.kind != kind || candidates[i].oof.empty()) continue;
    if (best < 0 || better(candidates[i], candidates[static_cast<std::size_t>(best)])) best = static_cast<int>(i);
  }
  return best;
}

Selection select_method(const std::vector<MethodSpec>& grid, const std::vector<discriminator::TrainingClip>& clips,
                        const std::vector<std::string>& styles, const InnerFolds& folds, double target_false_reject,
                        int threads, const Progress& progress, const Trainer& trainer) {
  if (grid.empty()) throw Error("no candidates to choose from");
  if (folds.folds.empty()) throw Error("no inner folds to choose settings on");
  Selection sel;
  sel.folds_rule = folds.rule;
  const int S = static_cast<int>(styles.size());
  std::map<std::string, int> sidx;
  for (int i = 0; i < S; ++i) sidx[styles[static_cast<std::size_t>(i)]] = i;
  for (const auto& c : clips) {
    const auto it = sidx.find(c.style);
    sel.truth.push_back(it == sidx.end() ? -1 : it->second);
  }
  const Scores none{std::vector<double>(static_cast<std::size_t>(S), -std::numeric_limits<double>::infinity()), -1};
  for (std::size_t g = 0; g < grid.size(); ++g) {
    CandidateScore c;
    c.spec = grid[g];
    if (c.spec.kind == MethodKind::ensemble && c.spec.members.empty()) {
      sel.candidates.push_back(std::move(c));
      continue;  // combined below
    }
    const auto t0 = std::chrono::steady_clock::now();
    c.oof.assign(clips.size(), none);
    try {
      for (const InnerFold& fold : folds.folds) {
        std::vector<discriminator::TrainingClip> train;
        for (int i : fold.train)
          if (sel.truth[static_cast<std::size_t>(i)] >= 0) train.push_back(clips[static_cast<std::size_t>(i)]);
        std::vector<std::string> present;
        for (const std::string& s : styles)
          if (std::any_of(train.begin(), train.end(), [&](const auto& t) { return t.style == s; }))
            present.push_back(s);
        if (present.size() < 2) continue;
        const auto method = train_with(trainer, c.spec, train, present, threads);
        for (int v : fold.validation) {
          if (sel.truth[static_cast<std::size_t>(v)] < 0) continue;
          const Scores s = method->score(clips[static_cast<std::size_t>(v)].clip);
          std::vector<double> full = none.score;
          for (std::size_t k = 0; k < present.size(); ++k)
            full[static_cast<std::size_t>(sidx[present[k]])] = s.score[k];
          c.oof[static_cast<std::size_t>(v)] = scores_from(std::move(full));
        }
      }
    } catch (const Error& e) {
      c.oof.clear();
      c.error = e.what();
    }
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!c.error.empty()) {
      if (progress)
        progress("candidate " + std::to_string(g + 1) + "/" + std::to_string(grid.size()) + " " + c.spec.label() +
                 ": left out (" + c.error + ")");
      sel.candidates.push_back(std::move(c));
      continue;
    }
    summarise(c, sel.truth, S, target_false_reject);
    if (progress) {
      std::ostringstream o;
      o.precision(3);
      o << "candidate " << g + 1 << "/" << grid.size() << " " << c.spec.label() << ": " << c.accuracy * 100
        << " % named right, " << c.accepted_right * 100 << " % accepted and right (" << folds.folds.size() << " folds, "
        << static_cast<int>(c.seconds) << " s)";
      progress(o.str());
    }
    sel.candidates.push_back(std::move(c));
  }
  // Ensembles without members: the best voter with the best other candidate.
  for (std::size_t g = 0; g < grid.size(); ++g) {
    CandidateScore& c = sel.candidates[g];
    if (c.spec.kind != MethodKind::ensemble || !c.spec.members.empty()) continue;
    const int voter = sel.best_of(MethodKind::voter);
    int other = -1;
    for (MethodKind k : {MethodKind::minirocket, MethodKind::knn_dtw}) {
      const int b = sel.best_of(k);
      if (b >= 0 && (other < 0 || better(sel.candidates[static_cast<std::size_t>(b)],
                                         sel.candidates[static_cast<std::size_t>(other)])))
        other = b;
    }
    if (voter < 0 || other < 0) continue;
    const CandidateScore& a = sel.candidates[static_cast<std::size_t>(voter)];
    const CandidateScore& b = sel.candidates[static_cast<std::size_t>(other)];
    c.spec.members = {a.spec, b.spec};
    c.seconds = a.seconds + b.seconds;
    for (std::size_t i = 0; i < clips.size(); ++i)
      c.oof.push_back(a.oof[i].style < 0 || b.oof[i].style < 0 ? none : combine_scores({a.oof[i], b.oof[i]}));
    summarise(c, sel.truth, S, target_false_reject);
    if (progress) {
      std::ostringstream o;
      o.precision(3);
      o << "candidate " << g + 1 << "/" << grid.size() << " " << c.spec.label() << ": " << c.accuracy * 100
        << " % named right, " << c.accepted_right * 100 << " % accepted and right";
      progress(o.str());
    }
  }
  for (std::size_t i = 0; i < sel.candidates.size(); ++i) {
    if (sel.candidates[i].oof.empty()) continue;
    if (sel.chosen < 0 || better(sel.candidates[i], sel.winner())) sel.chosen = static_cast<int>(i);
  }
  if (sel.chosen < 0) throw Error("no candidate could be scored on the inner folds");
  sel.limits = fit_limits(sel.winner().oof, sel.truth, S, target_false_reject);
  return sel;
}

namespace {

MethodSpec spec(MethodKind kind, const discriminator::Settings& base) {
  MethodSpec m;
  m.kind = kind;
  m.settings = base;
  return m;
}

}  // namespace

const std::vector<std::string>& grid_names() {
  static const std::vector<std::string> names{"full", "quick"};
  return names;
}

std::vector<MethodSpec> named_grid(const std::string& name, const discriminator::Settings& base) {
  using discriminator::TemplateMethod;
  using features::Kind;
  std::vector<MethodSpec> g;
  if (name == "quick") {
    g.push_back(spec(MethodKind::voter, base));
    MethodSpec rocket = spec(MethodKind::minirocket, base);
    rocket.settings.features = Kind::expmap;
    rocket.resample_frames = 120;
    g.push_back(rocket);
    g.push_back(spec(MethodKind::knn_dtw, base));
    g.push_back(spec(MethodKind::ensemble, base));
    return g;
  }
  if (name != "full") throw Error("unknown grid '" + name + "' (full, quick)");
  {  // The paper's configuration: Alg. 1 means, one template per style, 1-s windows.
    MethodSpec p = spec(MethodKind::paper, base);
    p.settings.features = Kind::euler;
    p.settings.method = TemplateMethod::paper;
    p.settings.templates_per_style = 1;
    p.settings.window = 120;
    p.settings.stride = 60;
    p.settings.band_radius = 3;
    g.push_back(p);
  }
  // The voter with Alg. 1 template sets (DBA with one template scored below
  // them in the inner folds and costs four times as much to train).
  for (Kind f : {Kind::euler, Kind::expmap})
    for (auto [w, band] : {std::pair{240, 3}, std::pair{300, 5}}) {
      MethodSpec v = spec(MethodKind::voter, base);
      v.settings.features = f;
      v.settings.method = TemplateMethod::paper;
      v.settings.templates_per_style = 4;
      v.settings.window = w;
      v.settings.stride = w / 2;
      v.settings.band_radius = band;
      g.push_back(v);
    }
  for (Kind f : {Kind::euler, Kind::expmap})
    for (int k : {1, 3}) {
      MethodSpec v = spec(MethodKind::knn_dtw, base);
      v.settings.features = f;
      v.settings.window = 240;
      v.settings.stride = 120;
      v.settings.band_radius = 3;
      v.k = k;
      g.push_back(v);
    }
  // MiniRocket: windows as they are, with root motion, resampled to a fixed
  // length (a clip shorter than a window is stretched to it: the tempo of a
  // single action no longer counts), and resampled with mirrored copies.
  struct Variant {
    bool root;
    int frames;
    bool mirror;
  };
  for (Kind f : {Kind::euler, Kind::expmap})
    for (const Variant& var : {Variant{false, 0, false}, Variant{true, 0, false}, Variant{false, 120, false},
                               Variant{false, 120, true}, Variant{false, 60, true}}) {
      MethodSpec v = spec(MethodKind::minirocket, base);
      v.settings.features = f;
      v.settings.window = 240;
      v.settings.stride = 120;
      v.settings.root_motion = var.root;
      v.resample_frames = var.frames;
      v.mirror = var.mirror;
      g.push_back(v);
    }
  g.push_back(spec(MethodKind::ensemble, base));
  return g;
}

}  // namespace motiongen::recognition

// `motiongen eval discriminator`: the evaluation protocol in one run.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/commands.h"
#include "cli/experiment_args.h"
#include "eval/cmu_mocap.h"
#include "eval/discriminator_eval.h"
#include "cli/torch_args.h"
#include "eval/plots.h"
#include "mocap/error.h"
#include "mocap/expmap_txt.h"
#include "mocap/io.h"
#include "mocap/manifest.h"

namespace motiongen::cli {
namespace {

struct EvalArgs {
  std::string manifest, dataset, out, method = "paper", features = "euler";
  unsigned seed = 1;
  int repeats = 10, threads = 0, window = discriminator::Settings{}.window, stride = discriminator::Settings{}.stride, band = 3, min_crucial = 17,
      templates = discriminator::Settings{}.templates_per_style;
  std::string short_crop = "auto";
  bool center = discriminator::Settings{}.center;
  bool root_motion = discriminator::Settings{}.root_motion;
  std::string crucial_by = "training";
  double crucial_threshold = 0.995;
};

std::string csv_cell(const std::string& s) { return s.find(',') == std::string::npos ? s : "\"" + s + "\""; }

// Confusion matrices (CSV + PNG), per-style accuracy, the crucial-joint table
// (like the paper's Table 2) and, on CMU, the rhumerus templates of run/jog
// and walk (like Fig. 5).
void write_tables_and_figures(const eval::DiscriminatorReport& rep, const std::string& dir) {
  std::vector<std::string> cols = rep.styles;
  cols.push_back("rejected");
  std::string per_style = "style";
  for (const auto& m : rep.methods) per_style += "," + m.name;
  per_style += "\n";
  for (std::size_t s = 0; s < rep.styles.size(); ++s) {
    per_style += csv_cell(rep.styles[s]);
    for (const auto& m : rep.methods) {
      int total = 0;
      for (int v : m.confusion[s]) total += v;
      per_style += "," + std::to_string(total ? static_cast<double>(m.confusion[s][s]) / total : 0.0);
    }
    per_style += "\n";
  }
  write_file_atomic(dir + "/per_style.csv", per_style);
  bool figures = true;
  for (const auto& m : rep.methods) {
    std::string csv = "true\\recognised";
    for (const std::string& c : cols) csv += "," + csv_cell(c);
    csv += "\n";
    for (std::size_t s = 0; s < rep.styles.size(); ++s) {
      csv += csv_cell(rep.styles[s]);
      for (int v : m.confusion[s]) csv += "," + std::to_string(v);
      csv += "\n";
    }
    write_file_atomic(dir + "/confusion_" + m.name + ".csv", csv);
    figures = eval::plot_confusion(dir + "/confusion_" + m.name + ".png", rep.styles, cols, m.confusion,
                                   rep.dataset + ": " + m.name + " (rows sum to 1)") && figures;
  }
  const discriminator::Model& model = rep.first_model;
  // alg2_accuracy on the training windows (the paper's); held_out_accuracy
  // when --crucial-by out-of-fold ranked the DOF with it.
  const bool oof = !model.channel_accuracy_oof.empty();
  std::string table = std::string("joint,dof,alg2_accuracy,") + (oof ? "held_out_accuracy," : "") + "crucial\n";
  for (std::size_t c = 0; c < model.channels.size(); ++c) {
    const std::string& ch = model.channels[c];
    const std::string joint = ch.substr(0, ch.find('.'));
    const bool crucial = std::find(model.crucial_joints.begin(), model.crucial_joints.end(), joint) != model.crucial_joints.end();
    table += joint + "," + ch.substr(ch.find('.') + 1) + "," + std::to_string(model.channel_accuracy[c]) + "," +
             (oof ? std::to_string(model.channel_accuracy_oof[c]) + "," : "") + (crucial ? "yes" : "no") + "\n";
  }
  write_file_atomic(dir + "/crucial_joints.csv", table);
  if (rep.dataset == "cmu") {
    std::vector<std::string> labels;
    std::vector<std::vector<float>> curves;
    for (const char* style : {"run/jog", "walk"}) {
      const auto st = std::find(model.styles.begin(), model.styles.end(), style);
      if (st == model.styles.end()) continue;
      for (std::size_t c = 0; c < model.channels.size(); ++c)
        if (model.channels[c].rfind("rhumerus.", 0) == 0) {
          labels.push_back(std::string(style) + " " + model.channels[c]);
          curves.push_back(model.template_of(model.first_set(static_cast<int>(st - model.styles.begin())), static_cast<int>(c)));
        }
    }
    figures = eval::plot_curves(dir + "/templates_rhumerus.png", labels, curves,
                                "mean templates of rhumerus, run/jog vs walk (normalised)", "normalised angle") && figures;
  }
  if (!figures) std::fprintf(stderr, "motiongen: warning: gnuplot missing or failed; figure data and scripts are in %s\n", dir.c_str());
}

int run_eval(const EvalArgs& a) {
  const int short_crop = discriminator::parse_short_crop(a.short_crop);  // before any data is read
  const Manifest m = load_manifest(a.manifest);
  std::vector<std::string> styles;
  DatasetFilter known_filter, all_filter;
  if (a.dataset == "cmu") {
    styles = {"walk", "slow walk", "run", "run/jog", "jump", "forward jump"};
    known_filter.dataset = all_filter.dataset = "CMU";
  } else {
    styles = {"deposit", "elbow", "grab", "hop", "jog", "lie", "rotate", "sneak", "squat", "throw"};
    known_filter.dataset = all_filter.dataset = "HDM05";
  }
  known_filter.styles = styles;
  // CMU: every clip is read once, then split into the known styles and the rest.
  std::vector<DatasetClip> known, unknown;
  for (auto& c : load_dataset(m, m.root, a.dataset == "cmu" ? all_filter : known_filter))
    (std::find(styles.begin(), styles.end(), c.row->style) != styles.end() ? known : unknown).push_back(std::move(c));
  discriminator::Settings s;
  s.method = a.method == "dba" ? discriminator::TemplateMethod::dba : discriminator::TemplateMethod::paper;
  s.features = features::kind_from_name(a.features);
  s.threads = a.threads;
  s.window = a.window;
  s.stride = a.stride;
  s.band_radius = a.band;
  s.crucial_threshold = a.crucial_threshold;
  s.min_crucial_joints = a.min_crucial;
  s.templates_per_style = a.templates;
  s.short_crop = short_crop;
  s.center = a.center;
  s.root_motion = a.root_motion;
  s.crucial_by = a.crucial_by == "out-of-fold" ? discriminator::CrucialBy::out_of_fold : discriminator::CrucialBy::training;
  std::vector<eval::Split> splits;
  if (a.dataset == "cmu") {
    splits = eval::random_splits(known, styles, a.repeats, a.seed);
  } else {
    splits = eval::leave_one_subject_out(known, {"bd", "bk", "dg", "mm"});
  }
  auto log = [](const std::string& msg) { std::fprintf(stderr, "%s\n", msg.c_str()); };
  eval::DiscriminatorReport rep = eval::evaluate_discriminator(known, unknown, styles, splits, s, log);
  rep.dataset = a.dataset;
  if (a.dataset == "hdm05")
    rep.open_set = eval::leave_one_style_out(known, styles, {"bd", "bk", "dg", "mm"}, s, log, &rep.decisions);
  std::filesystem::create_directories(a.out);
  nlohmann::json summary_json = nlohmann::json::parse(eval::report_json(rep));
  summary_json["what_the_splits_measure"] =
      a.dataset == "cmu"
          ? "random 70/30 splits by trial within each style; CMU styles are tied to subjects (11 of 13 walks are "
            "subject 35, run only 09, forward jump only 91), so these mostly measure new trials of known performers; "
            "leave_one_subject_out measures new performers on the styles that have two or more subjects"
          : "leave-one-actor-out over bd, bk, dg, mm: new performers; open_set leaves each class out of training in turn";
  if (a.dataset == "cmu") {
    // Leave-one-subject-out on the styles performed by two or more subjects.
    std::map<std::string, std::set<std::string>> subjects_of;
    for (const auto& c : known) subjects_of[c.row->style].insert(c.row->subject);
    std::vector<std::string> multi;
    for (const std::string& st : styles)
      if (subjects_of[st].size() >= 2) multi.push_back(st);
    std::vector<DatasetClip> subset;
    std::set<std::string> subjects;
    for (const auto& c : known)
      if (std::find(multi.begin(), multi.end(), c.row->style) != multi.end()) {
        subset.push_back(c);
        subjects.insert(c.row->subject);
      }
    if (multi.size() >= 2) {
      const auto loso_splits = eval::leave_one_subject_out(subset, {subjects.begin(), subjects.end()});
      eval::DiscriminatorReport loso = eval::evaluate_discriminator(subset, {}, multi, loso_splits, s, log);
      loso.dataset = "cmu";
      summary_json["leave_one_subject_out"] = nlohmann::json::parse(eval::report_json(loso));
      rep.decisions.insert(rep.decisions.end(), loso.decisions.begin(), loso.decisions.end());
    }
  }
  const std::string summary = a.out + "/summary.json";
  write_file_atomic(summary, summary_json.dump(2) + "\n");
  std::printf("wrote %s\n", summary.c_str());
  write_file_atomic(a.out + "/decisions.csv", eval::decisions_csv(rep.decisions));
  if (!rep.open_set.empty()) write_file_atomic(a.out + "/open_set.csv", eval::open_set_csv(rep.open_set));
  write_tables_and_figures(rep, a.out);
  return 0;
}

// The CMU-Mocap protocol with zero-velocity only (no torch needed); the
// default path trains a model in the torch module.
int run_benchmark_zero_velocity(const CmuBenchmarkArgs& a) {
  const eval::BenchmarkTable t = eval::run_benchmark(a.data);
  if (a.json) std::printf("%s\n", eval::benchmark_json(t).c_str());
  else std::printf("%s", eval::benchmark_text(t).c_str());
  return 0;
}

// The generator experiments: each runs in the torch module.
void add_experiment_commands(CLI::App& group, Registry& registry) {
  auto r = std::make_shared<ReconArgs>();
  CLI::App* er = group.add_subcommand("reconstruction", "One-step reconstruction error and R^2 of a generator (Table 5)");
  er->add_option("MODEL", r->model, "generator model")->required();
  er->add_option("--manifest", r->manifest, "MANIFEST.tsv")->required();
  er->add_option("--style", r->style, "style of the clips")->required();
  er->add_option("--trials", r->trials, "only these trials (e.g. 35_01,02_01)");
  er->add_option("--context", r->context, "true frames before the first predicted one (default 60)")->check(CLI::PositiveNumber);
  er->add_option("--stride", r->stride, "predict every N-th frame (default 1)")->check(CLI::PositiveNumber);
  er->add_option("--ahead", r->ahead, "predict N frames ahead of the true past (default 4 = 1/30 s at 120 fps)")->check(CLI::PositiveNumber);
  er->add_option("--curve", r->curve, "channel whose predicted and actual values go into the JSON (e.g. rradius.rx)");
  er->add_flag("--json", r->json, "one JSON object");
  registry.commands.emplace_back(er, [r] { return run_torch_command("eval_reconstruction", *r); });
  auto p = std::make_shared<RepairEvalArgs>();
  CLI::App* ep = group.add_subcommand("repair", "Joint repair error next to linear and cubic interpolation");
  ep->add_option("MODEL", p->model, "generator model")->required();
  ep->add_option("--manifest", p->manifest, "MANIFEST.tsv")->required();
  ep->add_option("--style", p->style, "style of the clips")->required();
  ep->add_option("--trials", p->trials, "only these trials");
  ep->add_option("--gaps", p->gaps, "masked frames per case, comma-separated (default 10,30,60,120)");
  ep->add_option("--joints", p->joints, "masked bones per case, comma-separated (default 1,2,3)");
  ep->add_option("--cases", p->cases, "random cases per gap, joint count and clip (default 4)")->check(CLI::PositiveNumber);
  ep->add_option("--seed", p->seed, "seed of the random cases (default 1)");
  ep->add_flag("--json", p->json, "one JSON object");
  registry.commands.emplace_back(ep, [p] { return run_torch_command("eval_repair", *p); });
  auto t = std::make_shared<TransitionArgs>();
  CLI::App* et = group.add_subcommand("transitions", "Seam velocity of style transitions against real clips and a naive cut");
  et->add_option("--bank", t->bank, "folder of generator models")->required();
  et->add_option("--manifest", t->manifest, "MANIFEST.tsv")->required();
  et->add_option("--styles", t->styles, "styles in order, comma-separated (e.g. walk,run)")->required();
  et->add_option("--trials", t->trials, "seed clips: these trials of the first style (default: all)");
  et->add_option("--frames", t->frames, "new frames per style (default 240)")->check(CLI::PositiveNumber);
  et->add_option("--seed-frames", t->seed_frames, "frames of each seed clip (default 120)")->check(CLI::PositiveNumber);
  et->add_flag("--json", t->json, "one JSON object");
  registry.commands.emplace_back(et, [t] { return run_torch_command("eval_transitions", *t); });
}

}  // namespace

void add_eval(CLI::App& app, Registry& registry) {
  CLI::App* group = app.add_subcommand("eval", "Evaluation protocols");
  group->require_subcommand(1);
  auto a = std::make_shared<EvalArgs>();
  CLI::App* ed = group->add_subcommand("discriminator", "Discriminator accuracy, rejection and baselines on CMU or HDM05");
  ed->add_option("--manifest", a->manifest, "MANIFEST.tsv")->required();
  ed->add_option("--dataset", a->dataset, "cmu or hdm05")->required()->check(CLI::IsMember({"cmu", "hdm05"}));
  ed->add_option("--out", a->out, "output folder")->required();
  ed->add_option("--seed", a->seed, "seed of the random splits (default 1)");
  ed->add_option("--repeats", a->repeats, "random splits for CMU (default 10)");
  ed->add_option("--template", a->method, "paper or dba")->check(CLI::IsMember({"paper", "dba"}));
  ed->add_option("--features", a->features, "euler or expmap")->check(CLI::IsMember({"euler", "expmap"}));
  ed->add_option("--templates", a->templates, "template sets per style (1 = the paper's one)")->check(CLI::PositiveNumber);
  ed->add_option("--crucial-by", a->crucial_by, "rank DOF for Alg. 2 on the training windows or held-out ones")
      ->check(CLI::IsMember({"training", "out-of-fold"}));
  ed->add_flag("--center", a->center, "subtract each clip's mean pose per DOF before normalising");
  ed->add_flag("--root-motion", a->root_motion,
               "add the root's horizontal speed and vertical velocity (leg lengths per second) as two more DOF (not centred)");
  ed->add_option("--window", a->window, "window frames");
  ed->add_option("--stride", a->stride, "stride frames");
  ed->add_option("--band", a->band, "DTW band radius (default 3)");
  ed->add_option("--short-crop", a->short_crop,
                 "clips shorter than a window: templates from crops of N frames, compared at every shift; 0: whole clips "
                 "along the diagonal; auto (default): both, the one better out of fold");
  ed->add_option("--crucial-threshold", a->crucial_threshold, "Alg. 2 threshold (default 0.995)");
  ed->add_option("--min-crucial", a->min_crucial, "joints taken when too few reach the threshold (default 17)");
  ed->add_option("--threads", a->threads, "threads (default: all cores)");
  registry.commands.emplace_back(ed, [a] { return run_eval(*a); });
  auto g = std::make_shared<GenEvalArgs>();
  CLI::App* eg = group->add_subcommand("generator", "Rollout error of a generator model next to four baselines");
  eg->add_option("MODEL", g->model, "generator model")->required();
  eg->add_option("--manifest", g->manifest, "MANIFEST.tsv")->required();
  eg->add_option("--style", g->style, "style of the clips to evaluate")->required();
  eg->add_option("--trials", g->trials, "only these trials (e.g. 91_10,91_27); default: every clip of the style");
  eg->add_option("--database-trials", g->database,
                 "trials the nearest-neighbour baseline searches (default: the style's clips not in --trials, i.e. the "
                 "training side; without --trials every other clip)");
  eg->add_option("--seed-frames", g->seed_frames, "seed frames (default 240)")->check(CLI::PositiveNumber);
  eg->add_option("--horizons", g->horizons, "frame counts, comma-separated (default 100,200,400)");
  eg->add_flag("--json", g->json, "one JSON object");
  registry.commands.emplace_back(eg, [g] { return run_torch_command("eval_generator", *g); });
  add_experiment_commands(*group, registry);
  CLI::App* eb = group->add_subcommand("benchmark", "Standard benchmarks");
  eb->require_subcommand(1);
  auto b = std::make_shared<CmuBenchmarkArgs>();
  CLI::App* cm = eb->add_subcommand("cmu-mocap", "The CMU-Mocap prediction benchmark (Li et al. 2018 / Mao et al. 2019 protocol): "
                                                  "trains the generator on the train split, scores the test split");
  cm->add_option("--data", b->data, "folder with train/ and test/<action>/<action>_N.txt (e.g. ../shared/mocap/prediction/cmu_mocap)")->required();
  cm->add_option("--arch", b->arch, "residual (default) or paper")->check(CLI::IsMember({"paper", "residual"}));
  cm->add_option("--seed", b->seed, "training seed (default 1)");
  cm->add_option("--out", b->out, "folder: the trained model is saved there as cmu_mocap.gen and reused on a re-run");
  cm->add_option("--model", b->model, "evaluate this model file (no training)");
  cm->add_option("--max-minutes", b->max_minutes, "training time budget in minutes (default 12)");
  cm->add_option("--threads", b->threads, "torch threads (default 1)")->check(CLI::PositiveNumber);
  cm->add_option("--layers", b->layers, "GRU layers (default 1)")->check(CLI::PositiveNumber);
  cm->add_option("--hidden", b->hidden, "GRU units (default 256)")->check(CLI::PositiveNumber);
  cm->add_option("--epochs", b->epochs, "maximum epochs (default 200; the time budget usually ends training)")->check(CLI::PositiveNumber);
  cm->add_option("--batch", b->batch, "batch size (default 32)")->check(CLI::PositiveNumber);
  cm->add_option("--lr", b->lr, "Adam learning rate (default 1e-3)");
  cm->add_option("--dropout", b->dropout, "dropout on the GRU output (default 0.1)");
  cm->add_option("--norm", b->norm, "uniform (default: one scale for all values) or minmax (per value, to [0, 1])")
      ->check(CLI::IsMember({"minmax", "uniform"}));
  cm->add_option("--window-stride", b->window_stride, "frames between training windows (default 2)")->check(CLI::PositiveNumber);
  cm->add_option("--max-train-files", b->max_train_files, "use only the first N train files of each action (0: all)");
  cm->add_flag("--zero-init,!--no-zero-init", b->zero_init,
               "start from a zero output layer, the untrained model being zero-velocity (default on)");
  cm->add_flag("--velocity-inputs,!--no-velocity-inputs", b->velocity_inputs,
               "per-frame changes of the values as extra model features (default on)");
  cm->add_option("--clamp-margin", b->clamp_margin,
                 "predictions are clamped to the training range widened by this much (normalised units; default 0.25)");
  cm->add_flag("--no-clamp", b->no_clamp, "do not clamp predictions at all");
  cm->add_flag("--no-model", b->no_model, "zero-velocity and the LTD row only (no torch, no training)");
  cm->add_flag("--log", b->log, "one line per training epoch on stderr");
  cm->add_flag("--json", b->json, "one JSON object");
  registry.commands.emplace_back(cm, [b] { return b->no_model ? run_benchmark_zero_velocity(*b) : run_torch_command("benchmark_cmu_mocap", *b); });
}

}  // namespace motiongen::cli

// `motiongen discriminator train` and `motiongen recognize`.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/commands.h"
#include "cli/discriminator_options.h"
#include "cli/recognizer_cmd.h"
#include "cli/rig_args.h"
#include "motiongen/discriminator/discriminator.h"
#include "motiongen/discriminator/recognize_clip.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/manifest.h"
#include "motiongen/mocap/motion_file.h"

namespace motiongen::cli {
namespace {

// `discriminator train`: the options bound to the library's settings, and the ones parsed into them.
struct DiscriminatorTrainArgs {
  std::string manifest, styles, out, root, subjects, exclude, method = "paper", features = "euler", short_crop = "auto",
                                                              crucial_by = "training", auto_grid = "full";
  discriminator::Settings settings;
  bool auto_given = false, grid_flag_given = false;
};

int run_train(const DiscriminatorTrainArgs& a) {
  const int short_crop = discriminator::parse_short_crop(a.short_crop, "--short-crop");  // before any data is read
  const Manifest m = load_manifest(a.manifest);
  DatasetFilter f;
  f.styles = split_list(a.styles);
  if (f.styles.size() < 2) throw Error("--styles needs at least two styles, comma-separated");
  f.subjects = split_list(a.subjects);
  f.exclude_subjects = split_list(a.exclude);
  const std::string root = a.root.empty() ? m.root : a.root;
  if (stderr_is_terminal()) std::fprintf(stderr, "loading clips ...\n");
  f.with_bvh = true;  // rows of other rigs, carried onto the AMC rows' skeleton
  auto clips = load_dataset(m, root, f);
  retarget::onto_model(clips);
  std::vector<discriminator::TrainingClip> train;
  for (const auto& c : clips) train.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
  discriminator::Settings s = a.settings;
  s.method = enum_from_name(template_methods(), a.method);
  s.features = features::kind_from_name(a.features);
  s.short_crop = short_crop;
  s.crucial_by = enum_from_name(crucial_rankings(), a.crucial_by);
  const std::string grid = a.grid_flag_given && !a.auto_given ? "off" : a.auto_grid;  // explicit settings fix them
  if (grid == "full" && a.grid_flag_given)
    std::fprintf(stderr,
                 "motiongen: note: the full grid sets features, windows, bands, template sets and root motion per "
                 "candidate; the options given keep only what it does not vary (--auto quick keeps them for the "
                 "voter and k-NN DTW, --auto off for the paper's discriminator)\n");
  if (grid != "off") {
    recognition::RecognizerSettings rs;
    rs.grid = grid;
    rs.base = s;
    rs.threads = s.threads > 0 ? s.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    return train_recognizer_file(train, f.styles, rs, a.out);
  }
  const discriminator::Model model = discriminator::train(train, f.styles, s, [](const std::string& msg) {
    if (stderr_is_terminal()) std::fprintf(stderr, "%s\n", msg.c_str());
  });
  discriminator::save(model, a.out);
  std::printf("styles:");
  for (std::size_t i = 0; i < model.styles.size(); ++i) {
    int n = 0;
    for (const auto& t : train) n += t.style == model.styles[i] ? 1 : 0;
    std::printf(" %s (%d clips)%s", model.styles[i].c_str(), n, i + 1 < model.styles.size() ? "," : "\n");
  }
  std::printf("training: %d clips, %d windows of %d frames (stride %d), %zu %s features%s, templates: %s\n",
              model.diagnostics.training_clips, model.diagnostics.training_windows, s.window, s.stride,
              model.channels.size(), features::kind_name(s.features).c_str(),
              s.root_motion ? " (with root motion)" : "", discriminator::method_name(s.method).c_str());
  std::printf("crucial joints (%zu, %zu DOF): ", model.crucial_joints.size(), model.crucial_channels.size());
  for (std::size_t i = 0; i < model.crucial_joints.size(); ++i)
    std::printf("%s%s", model.crucial_joints[i].c_str(), i + 1 < model.crucial_joints.size() ? " " : "\n");
  std::printf("  rule: %s\n", model.diagnostics.crucial_rule.c_str());
  if (!model.paper_rule_can_accept())
    std::printf(
        "  note: the paper's threshold (9/5) h = %.1f votes exceeds the %zu crucial DOF: "
        "the paper rule can never accept with this model; use --rule calibrated\n",
        model.paper_threshold_per_window(), model.crucial_channels.size());
  std::printf("calibrated rule: novelty (distance / vote share) <= %.4f, %s\n", model.novelty_limit,
              model.diagnostics.calibration.c_str());
  std::printf("clips shorter than a window: %s\n", model.diagnostics.short_clips.c_str());
  std::printf("wrote %s\n", a.out.c_str());
  return 0;
}

struct RecognizeArgs {
  ClipArgs clip;
  std::string model, manifest, asf, rule = "calibrated";
  std::vector<std::string> files;
  bool json = false, rule_given = false;
  int threads = 1;
};

// A clip as a model on `skeleton` reads it: an AMC with its ASF (--asf, the
// manifest's), or a rig retargeted onto the model's skeleton.
retarget::RigClip read_input(const RecognizeArgs& a, const Manifest* manifest, const std::string& file,
                             std::shared_ptr<const Skeleton> skeleton) {
  LoadOptions opt;
  if (!a.asf.empty()) opt.asf = a.asf;
  if (manifest && !opt.asf) {
    if (const ManifestRow* row = manifest->find_file(file); row && !row->skeleton.empty())
      opt.asf = manifest->root + "/" + row->skeleton;
  }
  apply_input_fps(a.clip, &opt);
  // A BVH (or an ASF with other bone names) is retargeted onto the model's
  // skeleton (--asf overrides the one the model holds).
  const Clip loaded = load_motion(file, opt);
  if (!a.asf.empty() && !retarget::has_model_channels(loaded, *load_asf(a.asf))) skeleton = load_asf(a.asf);
  retarget::RigClip input = retarget::for_model(loaded, file, skeleton, rig_options(a.clip));
  for (const std::string& note : input.notes)
    std::fprintf(stderr, "motiongen: note: %s: %s\n", file.c_str(), note.c_str());
  return input;
}

int run_recognize(const RecognizeArgs& a) {
  std::unique_ptr<Manifest> manifest;
  if (!a.manifest.empty()) manifest = std::make_unique<Manifest>(load_manifest(a.manifest));
  if (recognition::is_recognizer_file(a.model)) {
    if (a.rule_given)
      throw Error("--rule applies to discriminator models; a recognizer decides by its own limits", a.model);
    const recognition::Recognizer r = recognition::load_recognizer(a.model, a.threads);
    for (const std::string& file : a.files)
      print_recognition(r, file, read_input(a, manifest.get(), file, r.skeleton), a.json);
    return 0;
  }
  const discriminator::Model model = discriminator::load(a.model);
  // Default: the calibrated rule (docs/discriminator.md says why).
  const discriminator::Rule rule = enum_from_name(decision_rules(), a.rule);
  for (const std::string& file : a.files) {
    const retarget::RigClip input = read_input(a, manifest.get(), file, model.skeleton);
    const discriminator::ClipRecognition c = discriminator::recognize_clip(model, input, rule, a.threads);
    const discriminator::Recognition& r = c.recognition;
    if (a.json) {
      std::cout << discriminator::recognition_json(model, c, input).dump() << "\n";
    } else {
      std::printf("%s: %s (%s rule; nearest %s with %d of %d votes, %d window%s)\n", file.c_str(),
                  c.accepted ? c.style.c_str() : "not in the database", discriminator::rule_name(rule).c_str(),
                  c.style.c_str(), r.votes[static_cast<std::size_t>(r.style(rule))], c.crucial_dof * r.windows,
                  r.windows, r.windows == 1 ? "" : "s");
      if (!c.hidden_crucial_joints.empty()) {
        std::string list;
        for (const std::string& b : c.hidden_crucial_joints) list += (list.empty() ? "" : " ") + b;
        std::printf("  rig %s: crucial joints it does not show (left out of the vote): %s\n", input.map_name().c_str(),
                    list.c_str());
      }
    }
  }
  return 0;
}

struct ShowArgs {
  std::string model;
  bool json = false;
};

int run_show(const ShowArgs& a) {
  if (recognition::is_recognizer_file(a.model)) return show_recognizer(a.model, a.json);
  const discriminator::Model m = discriminator::load(a.model);
  nlohmann::json j;
  j["styles"] = m.styles;
  j["features"] = features::kind_name(m.settings.features);
  j["template"] = discriminator::method_name(m.settings.method);
  j["window"] = m.settings.window;
  j["stride"] = m.settings.stride;
  j["band_radius"] = m.settings.band_radius;
  j["training_clips"] = m.diagnostics.training_clips;
  j["training_windows"] = m.diagnostics.training_windows;
  j["crucial_joints"] = m.crucial_joints;
  j["crucial_rule"] = m.diagnostics.crucial_rule;
  j["paper_rule_can_accept"] = m.paper_rule_can_accept();
  j["novelty_limit"] = m.novelty_limit;
  j["templates_per_style"] = m.settings.templates_per_style;
  j["template_sets"] = m.sets();
  j["short_crop"] = m.settings.short_crop;
  j["root_motion"] = m.settings.root_motion;
  j["short_clips"] = m.diagnostics.short_clips;
  nlohmann::json acc = nlohmann::json::object();
  for (std::size_t c = 0; c < m.channels.size(); ++c) acc[m.channels[c]] = m.diagnostics.channel_accuracy[c];
  j["dof_accuracy"] = acc;
  const bool oof = !m.diagnostics.channel_accuracy_oof.empty();
  if (oof) {  // what ranked the crucial joints (--crucial-by out-of-fold)
    nlohmann::json held = nlohmann::json::object();
    for (std::size_t c = 0; c < m.channels.size(); ++c) held[m.channels[c]] = m.diagnostics.channel_accuracy_oof[c];
    j["dof_accuracy_out_of_fold"] = held;
  }
  if (a.json) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::printf("styles: %zu, training: %d clips / %d windows, features %s%s, templates %s\n", m.styles.size(),
              m.diagnostics.training_clips, m.diagnostics.training_windows,
              features::kind_name(m.settings.features).c_str(), m.settings.root_motion ? " + root motion" : "",
              discriminator::method_name(m.settings.method).c_str());
  std::printf("%-18s %8s%s %s\n", "DOF", "Alg.2 R", oof ? " held-out R (ranks)" : "", "");
  for (std::size_t c = 0; c < m.channels.size(); ++c) {
    const bool crucial = std::find(m.crucial_channels.begin(), m.crucial_channels.end(), static_cast<int>(c)) !=
                         m.crucial_channels.end();
    if (oof)
      std::printf("%-18s %8.3f %18.3f %s\n", m.channels[c].c_str(), m.diagnostics.channel_accuracy[c],
                  m.diagnostics.channel_accuracy_oof[c], crucial ? "crucial" : "");
    else
      std::printf("%-18s %8.3f %s\n", m.channels[c].c_str(), m.diagnostics.channel_accuracy[c],
                  crucial ? "crucial" : "");
  }
  std::printf("crucial joints: %s\n", m.diagnostics.crucial_rule.c_str());
  std::printf("clips shorter than a window: %s\n", m.diagnostics.short_clips.c_str());
  return 0;
}

}  // namespace

void add_discriminator(CLI::App& app, Registry& registry) {
  CLI::App* group = app.add_subcommand("discriminator", "Train the style discriminator");
  group->require_subcommand(1);
  auto t = std::make_shared<DiscriminatorTrainArgs>();
  CLI::App* train = group->add_subcommand(
      "train", "Choose and train a recognizer from a manifest (or, --auto off, the paper's discriminator)");
  train->add_option("--manifest", t->manifest, "MANIFEST.tsv")->required();
  train->add_option("--styles", t->styles, "styles to learn, comma-separated (exact `style` column values)")
      ->required();
  train->add_option("-o,--output", t->out, "model file to write")->required();
  train
      ->add_option("--auto", t->auto_grid,
                   "full (default) or quick: choose the method and its settings by inner cross-validation on these "
                   "clips and write a recognizer; off: train the paper's discriminator with the settings given "
                   "(implied by --template/--features/--templates/--window/--stride/--band/--root-motion/"
                   "--short-crop/--center/--full-band/--crucial-threshold/--crucial-by)")
      ->check(CLI::IsMember({"full", "quick", "off"}))
      ->each([t](const std::string&) { t->auto_given = true; });
  train->add_option("--root", t->root, "folder the manifest paths are relative to (default: the manifest's)");
  train->add_option("--subjects", t->subjects, "only these subjects (comma-separated)");
  train->add_option("--exclude-subjects", t->exclude, "leave these subjects out");
  train->add_option("--template", t->method, "paper (Alg. 1) or dba")->check(CLI::IsMember({"paper", "dba"}));
  train->add_option("--features", t->features, "euler (the paper's 59 DOF) or expmap")
      ->check(CLI::IsMember({"euler", "expmap"}));
  train
      ->add_option("--templates", t->settings.templates_per_style,
                   "template sets per style (clusters of its windows; 1 = the paper's one)")
      ->check(CLI::PositiveNumber);
  train->add_flag("--center", t->settings.center, "subtract each clip's mean pose per DOF before normalising");
  train->add_flag(
      "--root-motion", t->settings.root_motion,
      "add the root's horizontal speed and vertical velocity (leg lengths per second) as two more DOF (not centred)");
  train
      ->add_option("--window", t->settings.window,
                   "window length in frames (default " + number_text(t->settings.window) + ")")
      ->check(CLI::PositiveNumber);
  train
      ->add_option("--stride", t->settings.stride,
                   "frames between windows (default " + number_text(t->settings.stride) + ")")
      ->check(CLI::PositiveNumber);
  train
      ->add_option("--band", t->settings.band_radius,
                   "DTW band radius in frames (default " + number_text(t->settings.band_radius) + ")")
      ->check(CLI::NonNegativeNumber);
  train->add_option("--short-crop", t->short_crop,
                    "clips shorter than a window: templates from crops of N frames, compared at every shift; 0: whole "
                    "clips along the diagonal; auto (default): both, the one better out of fold");
  train->add_flag("--full-band", t->settings.full_band, "classic DTW without a band");
  train->add_option("--crucial-threshold", t->settings.crucial_threshold,
                    "Alg. 2 accuracy threshold (default " + number_text(t->settings.crucial_threshold) + ")");
  train
      ->add_option("--crucial-by", t->crucial_by,
                   "rank DOF for Alg. 2 on the training windows (the paper) or held-out ones")
      ->check(CLI::IsMember({"training", "out-of-fold"}));
  train->add_option("--threads", t->settings.threads, "threads (default: all cores)");
  registry.commands.emplace_back(train, [t, train] {
    for (const char* fixed :
         {"--template", "--features", "--templates", "--window", "--stride", "--band", "--root-motion", "--short-crop",
          "--center", "--full-band", "--crucial-threshold", "--crucial-by"})
      if (train->count(fixed) > 0) t->grid_flag_given = true;
    return run_train(*t);
  });
  auto sh = std::make_shared<ShowArgs>();
  CLI::App* show =
      group->add_subcommand("show", "Print a model's styles, per-DOF accuracy (Alg. 2) and crucial joints");
  show->add_option("MODEL", sh->model, "discriminator model")->required();
  show->add_flag("--json", sh->json, "one JSON object");
  registry.commands.emplace_back(show, [sh] { return run_show(*sh); });

  auto r = std::make_shared<RecognizeArgs>();
  CLI::App* rec = app.add_subcommand(
      "recognize", "Recognise the style of clips, AMC or any mapped rig (or say: not in the database)");
  rec->add_option("MODEL", r->model, "discriminator model")->required();
  rec->add_option("FILE", r->files, "clips")->required();
  rec->add_option("--manifest", r->manifest, "resolve skeletons of files listed in this manifest");
  rec->add_option("--asf", r->asf,
                  "skeleton for the AMC files; for a BVH rig, the ASF to retarget onto (default: the model's)");
  add_clip_options(rec, &r->clip);
  rec->add_option("--rule", r->rule,
                  "a discriminator model's rule: paper or calibrated (default: " + r->rule +
                      "); a recognizer decides by its own limits")
      ->check(CLI::IsMember({"paper", "calibrated"}))
      ->each([r](const std::string&) { r->rule_given = true; });
  rec->add_flag("--json", r->json, "one JSON object per line per file");
  rec->add_option("--threads", r->threads, "threads (default " + number_text(r->threads) + ")");
  registry.commands.emplace_back(rec, [r] { return run_recognize(*r); });
}

}  // namespace motiongen::cli

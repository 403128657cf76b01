// `eval discriminator`: the protocol of a database and the files written from it.
#include "motiongen/eval/discriminator_protocol.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "motiongen/eval/plots.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/io.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::eval {
namespace {

std::string csv_cell(const std::string& s) { return s.find(',') == std::string::npos ? s : "\"" + s + "\""; }

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

// The styles performed by enough subjects for leave-one-subject-out, their
// clips and subjects; no styles when fewer than kCmuMinStylesForLoso qualify.
struct LosoData {
  std::vector<std::string> styles;
  std::vector<DatasetClip> clips;
  std::vector<Split> splits;
};
LosoData loso_data(const std::vector<DatasetClip>& known, const std::vector<std::string>& styles) {
  std::map<std::string, std::set<std::string>> subjects_of;
  for (const auto& c : known) subjects_of[c.row->style].insert(c.row->subject);
  LosoData d;
  for (const std::string& style : styles)
    if (subjects_of[style].size() >= kCmuMinSubjectsForLoso) d.styles.push_back(style);
  if (d.styles.size() < kCmuMinStylesForLoso) {
    d.styles.clear();
    return d;
  }
  std::set<std::string> subjects;
  for (const auto& c : known)
    if (contains(d.styles, c.row->style)) {
      d.clips.push_back(c);
      subjects.insert(c.row->subject);
    }
  d.splits = leave_one_subject_out(d.clips, {subjects.begin(), subjects.end()});
  return d;
}

// Leave-one-subject-out on the known styles performed by enough subjects; none
// when fewer than kCmuMinStylesForLoso styles qualify.
std::optional<DiscriminatorReport> leave_one_subject_out_report(const std::vector<DatasetClip>& known,
                                                                const std::vector<std::string>& styles,
                                                                const discriminator::Settings& settings,
                                                                const Log& log) {
  const LosoData d = loso_data(known, styles);
  if (d.styles.empty()) return std::nullopt;
  DiscriminatorReport loso = evaluate_discriminator(d.clips, {}, d.styles, d.splits, settings, log);
  loso.dataset = dataset_name(Dataset::cmu);
  return loso;
}

}  // namespace

DiscriminatorProtocolResult run_discriminator_protocol(const Manifest& manifest,
                                                       const DiscriminatorProtocolSettings& settings, const Log& log) {
  const Dataset dataset = settings.dataset;
  const std::vector<std::string>& styles = known_styles(dataset);
  DatasetFilter filter;
  filter.dataset = manifest_dataset(dataset);
  // CMU: every clip is read once, then split into the known styles and the rest.
  if (dataset == Dataset::hdm05) filter.styles = styles;
  std::vector<DatasetClip> known, unknown;
  filter.with_bvh = true;  // rows of other rigs, carried onto the AMC rows' skeleton
  std::vector<DatasetClip> all = load_dataset(manifest, manifest.root, filter);
  retarget::onto_model(all);
  for (auto& c : all) (contains(styles, c.row->style) ? known : unknown).push_back(std::move(c));
  const std::vector<Split> splits = dataset == Dataset::cmu
                                        ? random_splits(known, styles, settings.repeats, settings.seed)
                                        : leave_one_subject_out(known, hdm05_actors());
  DiscriminatorProtocolResult result;
  DiscriminatorReport& report = result.report;
  report.dataset = dataset_name(dataset);
  report.styles = styles;
  if (settings.auto_grid != "off") {
    NestedSettings ns;
    ns.grid = settings.auto_grid;
    ns.base = settings.discriminator;
    ns.threads = settings.discriminator.threads;
    ns.target_false_reject = settings.discriminator.target_false_reject;
    ns.seed = settings.seed;
    result.nested = evaluate_nested(known, unknown, styles, splits, ns, log);
    result.nested->dataset = dataset_name(dataset);
    if (dataset == Dataset::hdm05) nested_open_set(known, styles, hdm05_actors(), ns, *result.nested, log);
    if (dataset == Dataset::cmu) {
      const LosoData d = loso_data(known, styles);
      if (!d.styles.empty()) {
        if (log) log("leave one subject out (" + std::to_string(d.splits.size()) + " subjects)");
        result.nested_leave_one_subject_out = evaluate_nested(d.clips, {}, d.styles, d.splits, ns, log);
        result.nested_leave_one_subject_out->dataset = dataset_name(dataset);
      }
    }
    return result;
  }
  report = evaluate_discriminator(known, unknown, styles, splits, settings.discriminator, log);
  report.dataset = dataset_name(dataset);
  if (dataset == Dataset::hdm05)
    report.open_set =
        leave_one_style_out(known, styles, hdm05_actors(), settings.discriminator, log, &report.decisions);
  if (dataset == Dataset::cmu) {
    result.leave_one_subject_out = leave_one_subject_out_report(known, styles, settings.discriminator, log);
    if (result.leave_one_subject_out) {
      const auto& more = result.leave_one_subject_out->decisions;
      report.decisions.insert(report.decisions.end(), more.begin(), more.end());
    }
  }
  return result;
}

std::string DiscriminatorProtocolResult::summary_json() const {
  if (nested) {
    nlohmann::json summary;
    summary["dataset"] = report.dataset;
    summary["styles"] = report.styles;
    summary["what_the_splits_measure"] = what_the_splits_measure(dataset_from_name(report.dataset));
    summary["nested"] = nlohmann::json::parse(nested_json(*nested));
    if (nested_leave_one_subject_out)
      summary["nested_leave_one_subject_out"] = nlohmann::json::parse(nested_json(*nested_leave_one_subject_out));
    return summary.dump(2) + "\n";
  }
  nlohmann::json summary = nlohmann::json::parse(report_json(report));
  summary["what_the_splits_measure"] = what_the_splits_measure(dataset_from_name(report.dataset));
  if (leave_one_subject_out)
    summary["leave_one_subject_out"] = nlohmann::json::parse(report_json(*leave_one_subject_out));
  return summary.dump(2) + "\n";
}

std::string per_style_csv(const DiscriminatorReport& report) {
  std::string csv = "style";
  for (const auto& m : report.methods) csv += "," + m.name;
  csv += "\n";
  for (std::size_t s = 0; s < report.styles.size(); ++s) {
    csv += csv_cell(report.styles[s]);
    for (const auto& m : report.methods) {
      int total = 0;
      for (int v : m.confusion[s]) total += v;
      csv += "," + std::to_string(total ? static_cast<double>(m.confusion[s][s]) / total : 0.0);
    }
    csv += "\n";
  }
  return csv;
}

std::string confusion_csv(const std::vector<std::string>& styles, const std::vector<std::vector<int>>& confusion) {
  std::string csv = "true\\recognised";
  for (const std::string& c : styles) csv += "," + csv_cell(c);
  csv += ",rejected\n";
  for (std::size_t s = 0; s < styles.size(); ++s) {
    csv += csv_cell(styles[s]);
    for (int v : confusion[s]) csv += "," + std::to_string(v);
    csv += "\n";
  }
  return csv;
}

std::string confusion_csv(const DiscriminatorReport& report, const MethodScore& method) {
  return confusion_csv(report.styles, method.confusion);
}

std::string crucial_joints_csv(const discriminator::Model& model) {
  // alg2_accuracy on the training windows (the paper's); held_out_accuracy
  // when the DOF were ranked out of fold.
  const bool out_of_fold = !model.diagnostics.channel_accuracy_oof.empty();
  std::string table = std::string("joint,dof,alg2_accuracy,") + (out_of_fold ? "held_out_accuracy," : "") + "crucial\n";
  for (std::size_t c = 0; c < model.channels.size(); ++c) {
    const std::string& channel = model.channels[c];
    const std::string joint = channel.substr(0, channel.find('.'));
    const bool crucial = contains(model.crucial_joints, joint);
    table += joint + "," + channel.substr(channel.find('.') + 1) + "," +
             std::to_string(model.diagnostics.channel_accuracy[c]) + "," +
             (out_of_fold ? std::to_string(model.diagnostics.channel_accuracy_oof[c]) + "," : "") +
             (crucial ? "yes" : "no") + "\n";
  }
  return table;
}

namespace {

// The nested protocol's files: summary.json, the candidate tables and each
// method's confusion matrix.
bool write_nested(const DiscriminatorProtocolResult& result, const std::string& dir) {
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/summary.json", result.summary_json());
  bool figures = true;
  auto write = [&](const NestedReport& r, const std::string& suffix) {
    write_file_atomic(dir + "/candidates" + suffix + ".csv", nested_candidates_csv(r));
    std::vector<std::string> columns = r.styles;
    columns.push_back("rejected");
    for (const NestedMethod& m : r.methods) {
      const std::string base = dir + "/confusion_" + m.name + suffix;
      write_file_atomic(base + ".csv", confusion_csv(r.styles, m.confusion));
      figures = plot_confusion(base + ".png", r.styles, columns, m.confusion,
                               r.dataset + suffix + ": " + m.name + " (rows sum to 1)") &&
                figures;
    }
  };
  write(*result.nested, "");
  if (result.nested_leave_one_subject_out) write(*result.nested_leave_one_subject_out, "_loso");
  return figures;
}

}  // namespace

bool write_discriminator_protocol(const DiscriminatorProtocolResult& result, const std::string& dir) {
  if (result.nested) return write_nested(result, dir);
  const DiscriminatorReport& report = result.report;
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/summary.json", result.summary_json());
  write_file_atomic(dir + "/decisions.csv", decisions_csv(report.decisions));
  if (!report.open_set.empty()) write_file_atomic(dir + "/open_set.csv", open_set_csv(report.open_set));
  write_file_atomic(dir + "/per_style.csv", per_style_csv(report));
  std::vector<std::string> columns = report.styles;
  columns.push_back("rejected");
  bool figures = true;
  for (const auto& m : report.methods) {
    write_file_atomic(dir + "/confusion_" + m.name + ".csv", confusion_csv(report, m));
    figures = plot_confusion(dir + "/confusion_" + m.name + ".png", report.styles, columns, m.confusion,
                             report.dataset + ": " + m.name + " (rows sum to 1)") &&
              figures;
  }
  const discriminator::Model& model = report.first_model;
  write_file_atomic(dir + "/crucial_joints.csv", crucial_joints_csv(model));
  if (dataset_from_name(report.dataset) == Dataset::cmu) {
    // Fig. 5: the mean templates of one bone's DOF, two styles side by side.
    const std::string bone_prefix = std::string(kTemplateFigureBone) + ".";
    std::vector<std::string> labels;
    std::vector<std::vector<float>> curves;
    for (const std::string& style : template_figure_styles()) {
      const auto found = std::find(model.styles.begin(), model.styles.end(), style);
      if (found == model.styles.end()) continue;
      for (std::size_t c = 0; c < model.channels.size(); ++c)
        if (model.channels[c].rfind(bone_prefix, 0) == 0) {
          labels.push_back(style + " " + model.channels[c]);
          curves.push_back(
              model.template_of(model.first_set(static_cast<int>(found - model.styles.begin())), static_cast<int>(c)));
        }
    }
    figures = plot_curves(dir + "/templates_" + kTemplateFigureBone + ".png", labels, curves,
                          "mean templates of rhumerus, run/jog vs walk (normalised)", "normalised angle") &&
              figures;
  }
  return figures;
}

}  // namespace motiongen::eval

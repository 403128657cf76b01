// Recognizer models in the CLI: training with the candidate table, show,
// and one clip's result.
#include "cli/recognizer_cmd.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/error.h"

namespace motiongen::cli {

namespace {

void print_table(const recognition::Recognizer& r) {
  std::printf("%-3s %-64s %9s %9s %7s\n", "", "candidate", "right %", "accepted%", "seconds");
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const auto& c = r.candidates[i];
    const char* mark = static_cast<int>(i) == r.chosen ? " * " : "   ";
    if (!c.error.empty())
      std::printf("%s %-64s left out: %s\n", mark, c.label.c_str(), c.error.c_str());
    else
      std::printf("%s %-64s %9.1f %9.1f %7.0f\n", mark, c.label.c_str(), 100 * c.accuracy, 100 * c.accepted_right,
                  c.seconds);
  }
}

void print_summary(const recognition::Recognizer& r) {
  std::printf("styles:");
  for (std::size_t i = 0; i < r.styles().size(); ++i)
    std::printf(" %s (%d clips)%s", r.styles()[i].c_str(), r.clips_per_style[i],
                i + 1 < r.styles().size() ? "," : "\n");
  std::printf("inner folds: %s; grid: %s (%zu candidates)\n", r.folds_rule.c_str(), r.grid.c_str(),
              r.candidates.size());
  print_table(r);
  std::printf("chosen: %s\n", r.method->spec().label().c_str());
  std::printf("not in the database: a clip whose named style scores below that style's limit (%.0f %% of its\n",
              100 * r.limits.target_false_reject);
  std::printf("  right-named out-of-fold training clips fall below it):\n");
  for (std::size_t i = 0; i < r.styles().size(); ++i)
    std::printf("  %-24s limit %10.4f  (%s)\n", r.styles()[i].c_str(), r.limits.limit[i], r.limits.basis[i].c_str());
}

}  // namespace

int train_recognizer_file(const std::vector<discriminator::TrainingClip>& clips, const std::vector<std::string>& styles,
                          const recognition::RecognizerSettings& settings, const std::string& out) {
  const recognition::Recognizer r = recognition::train_recognizer(
      clips, styles, settings, [](const std::string& msg) { std::fprintf(stderr, "%s\n", msg.c_str()); });
  recognition::save_recognizer(r, out);
  print_summary(r);
  std::printf("trained in %.0f s; wrote %s\n", r.seconds, out.c_str());
  return 0;
}

int show_recognizer(const std::string& path, bool json) {
  const recognition::Recognizer r = recognition::load_recognizer(path);
  if (!json) {
    print_summary(r);
    return 0;
  }
  std::cout << recognition::recognizer_summary_json(r) << "\n";
  return 0;
}

void print_recognition(const recognition::Recognizer& r, const std::string& file, const retarget::RigClip& input,
                       bool json) {
  const recognition::RecognizerResult res = recognition::recognize_rig_clip(r, input);
  const std::vector<std::string> hidden = input.hidden_bones();
  if (json) {
    std::cout << recognition::recognition_json(r, res, input) << "\n";
    return;
  }
  std::printf("%s: %s (%s; %s scores %.4f, limit %.4f)\n", file.c_str(),
              res.accepted ? res.style.c_str() : "not in the database", r.method->spec().label().c_str(),
              res.style.c_str(), res.scores.named(), res.limit);
  if (!hidden.empty()) {
    std::string list;
    for (const std::string& b : hidden) list += (list.empty() ? "" : " ") + b;
    std::printf("  rig %s: bones it does not show (seen at rest): %s\n", input.map_name().c_str(), list.c_str());
  }
}

}  // namespace motiongen::cli

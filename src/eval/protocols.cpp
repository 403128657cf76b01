// The evaluation protocols' styles, performers and trials.
#include "motiongen/eval/protocols.h"

#include <stdexcept>

namespace motiongen::eval {

const char* dataset_name(Dataset d) { return d == Dataset::cmu ? "cmu" : "hdm05"; }

Dataset dataset_from_name(const std::string& name) {
  if (name == "cmu") return Dataset::cmu;
  if (name == "hdm05") return Dataset::hdm05;
  throw std::invalid_argument("unknown dataset '" + name + "' (cmu or hdm05)");
}

const std::vector<std::string>& dataset_names() {
  static const std::vector<std::string> names = {"cmu", "hdm05"};
  return names;
}

std::string manifest_dataset(Dataset d) { return d == Dataset::cmu ? "CMU" : "HDM05"; }

const std::vector<std::string>& cmu_styles() {
  static const std::vector<std::string> styles = {"walk", "slow walk", "run", "run/jog", "jump", "forward jump"};
  return styles;
}

const std::vector<std::string>& hdm05_styles() {
  static const std::vector<std::string> styles = {"deposit", "elbow",  "grab",  "hop",   "jog",
                                                  "lie",     "rotate", "sneak", "squat", "throw"};
  return styles;
}

const std::vector<std::string>& known_styles(Dataset d) { return d == Dataset::cmu ? cmu_styles() : hdm05_styles(); }

const std::vector<std::string>& hdm05_actors() {
  static const std::vector<std::string> actors = {"bd", "bk", "dg", "mm"};
  return actors;
}

const char* what_the_splits_measure(Dataset d) {
  return d == Dataset::cmu
             ? "random 70/30 splits by trial within each style; CMU styles are tied to subjects (11 of 13 walks are "
               "subject 35, run only 09, forward jump only 91), so these mostly measure new trials of known "
               "performers; "
               "leave_one_subject_out measures new performers on the styles that have two or more subjects"
             : "leave-one-actor-out over bd, bk, dg, mm: new performers; open_set leaves each class out of training in "
               "turn";
}

const std::vector<std::string>& template_figure_styles() {
  static const std::vector<std::string> styles = {"run/jog", "walk"};
  return styles;
}

const TrialSplit& walk_trials() {
  static const TrialSplit split = {{"35_04", "35_05", "35_06", "35_07", "35_08", "35_09", "35_10", "35_11"},
                                   {"35_01", "35_02", "35_03", "02_01", "02_02"}};
  return split;
}

const TrialSplit& run_trials() {
  static const TrialSplit split = {{"09_01", "09_02", "09_03", "09_04", "09_05", "09_06", "09_07"}, {"09_08", "09_09"}};
  return split;
}

const std::vector<std::string>& slow_walk_test_trials() {
  static const std::vector<std::string> trials = {"07_04", "07_05", "08_04"};
  return trials;
}

const std::vector<std::string>& leap_trials() {
  static const std::vector<std::string> trials = {"49_04"};
  return trials;
}

const std::vector<TimeSplitTake>& table4_takes() {
  static const std::vector<TimeSplitTake> takes = {{"slow walk", "91_10"},
                                                   {"slow walk", "91_27"},
                                                   {"slow walk", "104_35"},
                                                   {"walk (uneven terrain)", "03_03"},
                                                   {"walk (uneven terrain)", "03_04"}};
  return takes;
}

const std::vector<std::string>& pipeline_styles() {
  static const std::vector<std::string> styles = {"walk", "slow walk", "run"};
  return styles;
}

}  // namespace motiongen::eval

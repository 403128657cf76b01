// The CMU-Mocap prediction benchmark protocol (Li et al. 2018 / Mao et al.
// 2019 reference loaders): test file <action>_1.txt, every 2nd row, 8 samples
// per action of 50 observed + 25 predicted frames with starts drawn by
// numpy's RandomState(1234567890) re-seeded per action, randint(0, n - 75);
// error = L2 over Euler angles (expmap -> rotation matrix -> Euler as the
// reference code), first 6 dims zeroed, dims whose ground-truth std over the
// sample's 75 frames exceeds 1e-4, per predicted frame, mean over samples.
//
// The 3D joint error of the later papers (LTD's 3D script, MSR-GCN, PGBIG):
// the 38 joint positions of LTD's CMU skeleton by forward kinematics of each
// row (its parents and bone offsets, the offsets times 70; the root's
// translation and rotation not applied), per predicted frame the mean over
// the 38 joints of the Euclidean distance, in the skeleton's units (the
// papers' "mm"); 10 observed frames, 25 predicted. Two window sets: LTD's 8
// samples per action (the Euler protocol's windows, its last 10 observed
// frames), and the whole test set (MSR-GCN's and PGBIG's: every 35-frame
// window, stride 1).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "motiongen/mocap/expmap_txt.h"

namespace motiongen::eval {

// numpy's legacy RandomState: MT19937 seeded with init_genrand(seed), and
// randint(low, high) by masked rejection sampling on 32-bit draws.
class LegacyRandomState {
 public:
  explicit LegacyRandomState(std::uint32_t seed);
  std::uint32_t next_uint32();
  long long randint(long long low, long long high);  // [low, high), high - low <= 2^32

 private:
  std::array<std::uint32_t, 624> mt_{};
  int index_ = 624;
};

// The reference rotmat2euler(expmap2rotmat(r)), radians.
std::array<double, 3> expmap_to_euler(const double r[3]);

constexpr int kObserved = 50, kPredicted = 25;
constexpr std::array<int, 6> kReportFrames = {1, 3, 7, 9, 13, 24};  // 80 ... 1000 ms

// The 8 sample starts of a test sequence of n frames (after subsampling).
std::vector<int> benchmark_starts(int n, int count = 8, std::uint32_t seed = 1234567890u);

// Per predicted frame (25) error of one sample: `truth` holds the 75 frames
// (observed + future), `prediction` the 25 predicted frames, both as
// expmap rows of `values` numbers.
std::vector<double> sample_error(const double* truth, const double* prediction, int values);

// Mean per-frame error over the given starts for a predictor that maps the
// observed frames (50 for the Euler metric, 10 for the 3D one) to the 25
// next (zero-velocity: repeat the last observed frame).
using Predictor = std::function<std::vector<double>(const double* observed, int frames, int values)>;
std::vector<double> zero_velocity_prediction(const double* observed, int frames, int values);
std::vector<double> mean_error(const ExpmapSequence& seq, const std::vector<int>& starts, const Predictor& predict);

// --- 3D joint error ---
constexpr int kFkJoints = 38;
constexpr int kObserved3d = 10;
// The 38 joint positions (x, y, z each) of one row of `values` (>= 117) numbers.
void benchmark_positions(const double* row, int values, double* xyz);
// Per predicted frame (frames), the mean over the joints of the distance
// between the positions of `truth` and `prediction` (rows of `values`).
std::vector<double> sample_error_3d(const double* truth, const double* prediction, int frames, int values);
// Mean per-frame 3D error over windows starting at `starts`: frames
// [s, s + 10) observed, [s + 10, s + 35) predicted.
std::vector<double> mean_error_3d(const ExpmapSequence& seq, const std::vector<int>& starts, const Predictor& predict);
// The 3D starts of a test sequence: LTD's 8 (the Euler protocol's starts + 40)
// and the whole test set (0 .. n - 35).
std::vector<int> benchmark_starts_3d(int n);
std::vector<int> every_start_3d(int n);

// The test actions present in the data (6 of the protocol's 8).
std::vector<std::string> benchmark_actions();

// Every <data>/<split>/<action>/*.txt (actions and files sorted by name),
// read with the reference subsampling.
struct SplitFile {
  std::string action, path;
  ExpmapSequence seq;
};
std::vector<SplitFile> load_split(const std::string& data, const std::string& split);

// The test split scored at the report frames: per action and the mean over
// the actions, the 8-sample protocol and all windows (every valid start), for
// zero-velocity and (when given) a model.
struct BenchmarkTable {
  std::vector<std::string> actions;
  std::vector<std::vector<double>> model, zero, model_all, zero_all;  // [action][report frame]
  std::vector<int> windows;                                           // all-windows samples per action
  std::vector<double> mean_model, mean_zero, mean_model_all, mean_zero_all;
  // 3D joint error: LTD's 8 windows, and the whole test set (windows_3d per action).
  std::vector<std::vector<double>> model_3d, zero_3d, model_3d_all, zero_3d_all;  // [action][report frame]
  std::vector<int> windows_3d;
  std::vector<double> mean_model_3d, mean_zero_3d, mean_model_3d_all, mean_zero_3d_all;
  bool has_model = false;
};
BenchmarkTable run_benchmark(const std::string& data, const Predictor& model = {});
// Loads the test files only (errors name a missing file before any training).
void check_test_split(const std::string& data);

// One JSON object: frames, milliseconds, protocol, actions, mean, all_windows,
// ltd_published_mean, joint_error_3d (eight_sample, whole_test_set, the
// published rows) and `model_info` (a JSON text; "" for null).
std::string benchmark_json(const BenchmarkTable& t, const std::string& model_info = "");
// Tables per action (model, zero-velocity) and the mean with LTD's row.
std::string benchmark_text(const BenchmarkTable& t, const std::string& model_label = "model");

}  // namespace motiongen::eval

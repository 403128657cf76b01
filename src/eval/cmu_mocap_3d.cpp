// The CMU-Mocap benchmark's 3D joint error: forward kinematics of LTD's CMU
// skeleton (the facts of its reference code: parents, bone offsets x 70,
// joint j's exponential map in columns 3 + 3j .. 5 + 3j, row vectors, the
// root's translation and rotation not applied) and the mean joint distance.
#include <array>
#include <cmath>
#include <string>

#include "motiongen/eval/cmu_mocap.h"
#include "motiongen/mocap/error.h"

namespace motiongen::eval {
namespace {

constexpr std::array<int, kFkJoints> kParent = {-1, 0,  1,  2,  3,  4,  5,  0,  7,  8,  9,  10, 11,
                                                0,  13, 14, 15, 16, 17, 18, 15, 20, 21, 22, 23, 24,
                                                25, 23, 27, 15, 29, 30, 31, 32, 33, 34, 32, 36};
// Bone offsets before the reference code's factor 70.
constexpr double kOffset[kFkJoints][3] = {{0, 0, 0},
                                          {0, 0, 0},
                                          {1.65674, -1.80282, 0.62477},
                                          {2.5972, -7.13576, 0},
                                          {2.49236, -6.8477, 0},
                                          {0.19704, -0.54136, 2.14581},
                                          {0, 0, 1.11249},
                                          {0, 0, 0},
                                          {-1.6107, -1.80282, 0.62476},
                                          {-2.59502, -7.12977, 0},
                                          {-2.4678, -6.78024, 0},
                                          {-0.23024, -0.63258, 2.13368},
                                          {0, 0, 1.11569},
                                          {0, 0, 0},
                                          {0.01961, 2.0545, -0.14112},
                                          {0.01021, 2.06436, -0.05921},
                                          {0, 0, 0},
                                          {0.00713, 1.56711, 0.14968},
                                          {0.03429, 1.56041, -0.10006},
                                          {0.01305, 1.6256, -0.05265},
                                          {0, 0, 0},
                                          {3.54205, 0.90436, -0.17364},
                                          {4.86513, 0, 0},
                                          {3.35554, 0, 0},
                                          {0, 0, 0},
                                          {0.66117, 0, 0},
                                          {0.53306, 0, 0},
                                          {0, 0, 0},
                                          {0.5412, 0, 0.5412},
                                          {0, 0, 0},
                                          {-3.49802, 0.75994, -0.32616},
                                          {-5.02649, 0, 0},
                                          {-3.36431, 0, 0},
                                          {0, 0, 0},
                                          {-0.73041, 0, 0},
                                          {-0.58887, 0, 0},
                                          {0, 0, 0},
                                          {-0.59786, 0, 0.59786}};
constexpr double kOffsetScale = 70;

using Mat = std::array<double, 9>;  // row-major 3 x 3

// Rodrigues, with the reference's epsilon on the axis.
Mat rotation(const double* r) {
  const double theta = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double x = r[0] / (theta + 1e-7), y = r[1] / (theta + 1e-7), z = r[2] / (theta + 1e-7);
  const Mat k = {0, -z, y, z, 0, -x, -y, x, 0};
  const double s = std::sin(theta), c = 1 - std::cos(theta);
  Mat out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double kk = 0;
      for (int m = 0; m < 3; ++m) kk += k[static_cast<std::size_t>(i * 3 + m)] * k[static_cast<std::size_t>(m * 3 + j)];
      out[static_cast<std::size_t>(i * 3 + j)] =
          (i == j ? 1.0 : 0.0) + s * k[static_cast<std::size_t>(i * 3 + j)] + c * kk;
    }
  return out;
}

Mat multiply(const Mat& a, const Mat& b) {
  Mat out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int m = 0; m < 3; ++m)
        out[static_cast<std::size_t>(i * 3 + j)] +=
            a[static_cast<std::size_t>(i * 3 + m)] * b[static_cast<std::size_t>(m * 3 + j)];
  return out;
}

}  // namespace

void benchmark_positions(const double* row, int values, double* xyz) {
  if (values < 3 + 3 * kFkJoints)
    throw Error("a 3D benchmark row needs " + std::to_string(3 + 3 * kFkJoints) + " values, got " +
                std::to_string(values));
  std::array<Mat, kFkJoints> global;
  for (int j = 0; j < kFkJoints; ++j) {
    global[static_cast<std::size_t>(j)] = rotation(row + 3 + 3 * j);
    for (int k = 0; k < 3; ++k) xyz[3 * j + k] = kOffsetScale * kOffset[j][k];
  }
  // Parents come before their children; the root (and so its rotation) is
  // not applied: its children keep their offsets and local rotations.
  for (int j = 1; j < kFkJoints; ++j) {
    const int p = kParent[static_cast<std::size_t>(j)];
    if (p <= 0) continue;
    const Mat& rp = global[static_cast<std::size_t>(p)];
    for (int k = 0; k < 3; ++k) {
      double v = 0;
      for (int m = 0; m < 3; ++m) v += kOffsetScale * kOffset[j][m] * rp[static_cast<std::size_t>(m * 3 + k)];
      xyz[3 * j + k] = v + xyz[3 * p + k];
    }
    global[static_cast<std::size_t>(j)] = multiply(global[static_cast<std::size_t>(j)], rp);
  }
}

std::vector<double> sample_error_3d(const double* truth, const double* prediction, int frames, int values) {
  std::vector<double> err(static_cast<std::size_t>(frames), 0.0);
  std::array<double, 3 * kFkJoints> a{}, b{};
  for (int f = 0; f < frames; ++f) {
    benchmark_positions(truth + static_cast<std::ptrdiff_t>(f) * values, values, a.data());
    benchmark_positions(prediction + static_cast<std::ptrdiff_t>(f) * values, values, b.data());
    double sum = 0;
    for (int j = 0; j < kFkJoints; ++j) {
      const double dx = a[static_cast<std::size_t>(3 * j)] - b[static_cast<std::size_t>(3 * j)];
      const double dy = a[static_cast<std::size_t>(3 * j + 1)] - b[static_cast<std::size_t>(3 * j + 1)];
      const double dz = a[static_cast<std::size_t>(3 * j + 2)] - b[static_cast<std::size_t>(3 * j + 2)];
      sum += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    err[static_cast<std::size_t>(f)] = sum / kFkJoints;
  }
  return err;
}

std::vector<double> mean_error_3d(const ExpmapSequence& seq, const std::vector<int>& starts, const Predictor& predict) {
  std::vector<double> mean(kPredicted, 0.0);
  for (int s : starts) {
    if (s < 0 || s + kObserved3d + kPredicted > seq.frames) throw Error("a 3D window runs past the sequence");
    const std::vector<double> pred = predict(seq.row(s), kObserved3d, seq.values);
    if (pred.size() != static_cast<std::size_t>(kPredicted) * static_cast<std::size_t>(seq.values))
      throw Error("a benchmark predictor returned " + std::to_string(pred.size()) + " values, expected " +
                  std::to_string(kPredicted * seq.values));
    const std::vector<double> e = sample_error_3d(seq.row(s + kObserved3d), pred.data(), kPredicted, seq.values);
    for (int f = 0; f < kPredicted; ++f)
      mean[static_cast<std::size_t>(f)] += e[static_cast<std::size_t>(f)] / static_cast<double>(starts.size());
  }
  return mean;
}

std::vector<int> benchmark_starts_3d(int n) {
  std::vector<int> out;
  for (int s : benchmark_starts(n)) out.push_back(s + kObserved - kObserved3d);
  return out;
}

std::vector<int> every_start_3d(int n) {
  std::vector<int> out;
  for (int s = 0; s + kObserved3d + kPredicted <= n; ++s) out.push_back(s);
  return out;
}

}  // namespace motiongen::eval

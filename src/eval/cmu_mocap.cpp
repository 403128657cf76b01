#include "motiongen/eval/cmu_mocap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/error.h"

namespace motiongen::eval {

LegacyRandomState::LegacyRandomState(std::uint32_t seed) {
  mt_[0] = seed;
  for (std::uint32_t i = 1; i < 624; ++i) mt_[i] = 1812433253u * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + i;
  index_ = 624;
}

std::uint32_t LegacyRandomState::next_uint32() {
  if (index_ >= 624) {
    for (int i = 0; i < 624; ++i) {
      const std::uint32_t y = (mt_[static_cast<std::size_t>(i)] & 0x80000000u) |
                              (mt_[static_cast<std::size_t>((i + 1) % 624)] & 0x7fffffffu);
      mt_[static_cast<std::size_t>(i)] =
          mt_[static_cast<std::size_t>((i + 397) % 624)] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
    }
    index_ = 0;
  }
  std::uint32_t y = mt_[static_cast<std::size_t>(index_++)];
  y ^= y >> 11;
  y ^= (y << 7) & 0x9d2c5680u;
  y ^= (y << 15) & 0xefc60000u;
  y ^= y >> 18;
  return y;
}

long long LegacyRandomState::randint(long long low, long long high) {
  if (high <= low) throw Error("randint: high must exceed low");
  const unsigned long long rng = static_cast<unsigned long long>(high - low - 1);
  if (rng == 0) return low;
  if (rng > 0xffffffffull) throw Error("randint: range above 2^32 is not implemented");
  std::uint32_t mask = static_cast<std::uint32_t>(rng);
  mask |= mask >> 1;
  mask |= mask >> 2;
  mask |= mask >> 4;
  mask |= mask >> 8;
  mask |= mask >> 16;
  std::uint32_t v;
  while ((v = next_uint32() & mask) > rng) {
  }
  return low + static_cast<long long>(v);
}

std::array<double, 3> expmap_to_euler(const double r[3]) {
  // expmap2rotmat (Rodrigues), with the reference's float32 epsilon.
  const double theta = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double eps = 1.1920928955078125e-07;
  const double x = r[0] / (theta + eps), y = r[1] / (theta + eps), z = r[2] / (theta + eps);
  // r0x = [[0,-z,y],[z,0,-x],[-y,x,0]]
  const double k[3][3] = {{0, -z, y}, {z, 0, -x}, {-y, x, 0}};
  double kk[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) kk[i][j] = k[i][0] * k[0][j] + k[i][1] * k[1][j] + k[i][2] * k[2][j];
  double R[3][3];
  const double s = std::sin(theta), c = 1 - std::cos(theta);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R[i][j] = (i == j ? 1.0 : 0.0) + s * k[i][j] + c * kk[i][j];
  // rotmat2euler
  double e1, e2, e3;
  if (R[0][2] == 1 || R[0][2] == -1) {
    e3 = 0;
    const double dlta = std::atan2(R[0][1], R[0][2]);
    if (R[0][2] == -1) {
      e2 = M_PI / 2;
      e1 = e3 + dlta;
    } else {
      e2 = -M_PI / 2;
      e1 = -e3 + dlta;
    }
  } else {
    e2 = -std::asin(R[0][2]);
    e1 = std::atan2(R[1][2] / std::cos(e2), R[2][2] / std::cos(e2));
    e3 = std::atan2(R[0][1] / std::cos(e2), R[0][0] / std::cos(e2));
  }
  return {e1, e2, e3};
}

std::vector<int> benchmark_starts(int n, int count, std::uint32_t seed) {
  if (n <= kObserved + kPredicted) throw Error("sequence too short for a 75-frame sample");
  LegacyRandomState rs(seed);
  std::vector<int> out;
  for (int k = 0; k < count; ++k) out.push_back(static_cast<int>(rs.randint(0, n - kObserved - kPredicted)));
  return out;
}

namespace {

std::vector<double> to_euler(const double* rows, int frames, int values) {
  std::vector<double> out(static_cast<std::size_t>(frames) * static_cast<std::size_t>(values));
  for (int f = 0; f < frames; ++f)
    for (int t = 0; t + 2 < values; t += 3) {
      const auto e = expmap_to_euler(rows + static_cast<std::ptrdiff_t>(f) * values + t);
      for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(f * values + t + k)] = e[static_cast<std::size_t>(k)];
    }
  for (int f = 0; f < frames; ++f)
    for (int k = 0; k < 6 && k < values; ++k) out[static_cast<std::size_t>(f * values + k)] = 0;
  return out;
}

}  // namespace

std::vector<double> sample_error(const double* truth, const double* prediction, int values) {
  const int T = kObserved + kPredicted;
  const std::vector<double> gt = to_euler(truth, T, values);
  const std::vector<double> pr = to_euler(prediction, kPredicted, values);
  std::vector<char> used(static_cast<std::size_t>(values), 0);
  for (int d = 0; d < values; ++d) {
    double mean = 0, sq = 0;
    for (int f = 0; f < T; ++f) mean += gt[static_cast<std::size_t>(f * values + d)] / T;
    for (int f = 0; f < T; ++f) {
      const double e = gt[static_cast<std::size_t>(f * values + d)] - mean;
      sq += e * e;
    }
    used[static_cast<std::size_t>(d)] = std::sqrt(sq / T) > 1e-4;  // population std, as numpy's default
  }
  std::vector<double> err(kPredicted, 0.0);
  for (int f = 0; f < kPredicted; ++f) {
    double s = 0;
    for (int d = 0; d < values; ++d) {
      if (!used[static_cast<std::size_t>(d)]) continue;
      const double e =
          pr[static_cast<std::size_t>(f * values + d)] - gt[static_cast<std::size_t>((kObserved + f) * values + d)];
      s += e * e;
    }
    err[static_cast<std::size_t>(f)] = std::sqrt(s);
  }
  return err;
}

std::vector<double> zero_velocity_prediction(const double* observed, int frames, int values) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(kPredicted) * static_cast<std::size_t>(values));
  const double* last = observed + static_cast<std::ptrdiff_t>(frames - 1) * values;
  for (int f = 0; f < kPredicted; ++f) out.insert(out.end(), last, last + values);
  return out;
}

std::vector<double> mean_error(const ExpmapSequence& seq, const std::vector<int>& starts, const Predictor& predict) {
  std::vector<double> mean(kPredicted, 0.0);
  for (int s : starts) {
    const double* truth = seq.row(s);
    const std::vector<double> pred = predict(truth, kObserved, seq.values);
    if (pred.size() != static_cast<std::size_t>(kPredicted) * static_cast<std::size_t>(seq.values))
      throw Error("a benchmark predictor returned " + std::to_string(pred.size()) + " values, expected " +
                  std::to_string(kPredicted * seq.values));
    const std::vector<double> e = sample_error(truth, pred.data(), seq.values);
    for (int f = 0; f < kPredicted; ++f)
      mean[static_cast<std::size_t>(f)] += e[static_cast<std::size_t>(f)] / static_cast<double>(starts.size());
  }
  return mean;
}

std::vector<std::string> benchmark_actions() {
  return {"basketball", "jumping", "running", "soccer", "walking", "washwindow"};
}

std::vector<SplitFile> load_split(const std::string& data, const std::string& split) {
  namespace fs = std::filesystem;
  const std::string dir = data + "/" + split;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error("no " + split + " split here (expected <action>/<action>_N.txt files)", dir);
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& a : fs::directory_iterator(dir, ec)) {
    if (!a.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(a.path(), ec))
      if (f.is_regular_file() && f.path().extension() == ".txt")
        files.emplace_back(a.path().filename().string(), f.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error("no <action>/*.txt files in the " + split + " split", dir);
  std::vector<SplitFile> out;
  for (auto& [action, path] : files) out.push_back({action, path, load_expmap_txt(path)});
  return out;
}

void check_test_split(const std::string& data) {
  for (const std::string& action : benchmark_actions())
    load_expmap_txt(data + "/test/" + action + "/" + action + "_1.txt");
}

BenchmarkTable run_benchmark(const std::string& data, const Predictor& model) {
  BenchmarkTable t;
  t.actions = benchmark_actions();
  t.has_model = static_cast<bool>(model);
  const std::size_t R = kReportFrames.size();
  const double na = static_cast<double>(t.actions.size());
  t.mean_model.assign(R, 0.0);
  t.mean_zero.assign(R, 0.0);
  t.mean_model_all.assign(R, 0.0);
  t.mean_zero_all.assign(R, 0.0);
  t.mean_model_3d.assign(R, 0.0);
  t.mean_zero_3d.assign(R, 0.0);
  t.mean_model_3d_all.assign(R, 0.0);
  t.mean_zero_3d_all.assign(R, 0.0);
  auto at_report = [&](const std::vector<double>& err, std::vector<double>& mean) {
    std::vector<double> row;
    for (std::size_t k = 0; k < R; ++k) {
      row.push_back(err[static_cast<std::size_t>(kReportFrames[k])]);
      mean[k] += row.back() / na;
    }
    return row;
  };
  for (const std::string& action : t.actions) {
    const ExpmapSequence seq = load_expmap_txt(data + "/test/" + action + "/" + action + "_1.txt");
    if (seq.frames < kObserved + kPredicted)
      throw Error("the test sequence has " + std::to_string(seq.frames) +
                      " frames after subsampling; the protocol needs " + std::to_string(kObserved + kPredicted),
                  data + "/test/" + action + "/" + action + "_1.txt");
    const std::vector<int> starts = benchmark_starts(seq.frames);
    std::vector<int> every;
    for (int st = 0; st + kObserved + kPredicted <= seq.frames; ++st) every.push_back(st);
    t.windows.push_back(static_cast<int>(every.size()));
    t.zero.push_back(at_report(mean_error(seq, starts, zero_velocity_prediction), t.mean_zero));
    t.zero_all.push_back(at_report(mean_error(seq, every, zero_velocity_prediction), t.mean_zero_all));
    const std::vector<int> starts_3d = benchmark_starts_3d(seq.frames), every_3d = every_start_3d(seq.frames);
    t.windows_3d.push_back(static_cast<int>(every_3d.size()));
    t.zero_3d.push_back(at_report(mean_error_3d(seq, starts_3d, zero_velocity_prediction), t.mean_zero_3d));
    t.zero_3d_all.push_back(at_report(mean_error_3d(seq, every_3d, zero_velocity_prediction), t.mean_zero_3d_all));
    if (model) {
      t.model.push_back(at_report(mean_error(seq, starts, model), t.mean_model));
      t.model_all.push_back(at_report(mean_error(seq, every, model), t.mean_model_all));
      t.model_3d.push_back(at_report(mean_error_3d(seq, starts_3d, model), t.mean_model_3d));
      t.model_3d_all.push_back(at_report(mean_error_3d(seq, every_3d, model), t.mean_model_3d_all));
    }
  }
  return t;
}

std::string benchmark_json(const BenchmarkTable& t, const std::string& model_info) {
  using nlohmann::json;
  auto row = [&](const std::vector<std::vector<double>>& v, std::size_t a) {
    return t.has_model ? json(v[a]) : json(nullptr);
  };
  json j;
  j["frames"] = std::vector<int>(kReportFrames.begin(), kReportFrames.end());
  j["milliseconds"] = {80, 160, 320, 400, 560, 1000};
  j["protocol"] = "8-sample";
  json acts = json::object(), all = json::object();
  for (std::size_t a = 0; a < t.actions.size(); ++a) {
    acts[t.actions[a]] = {{"model", row(t.model, a)}, {"zero_velocity", t.zero[a]}};
    all[t.actions[a]] = {{"model", row(t.model_all, a)}, {"zero_velocity", t.zero_all[a]}, {"samples", t.windows[a]}};
  }
  j["actions"] = acts;
  j["mean"] = {{"model", t.has_model ? json(t.mean_model) : json(nullptr)}, {"zero_velocity", t.mean_zero}};
  j["all_windows"] = {
      {"actions", all},
      {"mean", {{"model", t.has_model ? json(t.mean_model_all) : json(nullptr)}, {"zero_velocity", t.mean_zero_all}}}};
  j["ltd_published_mean"] = {{"values", {0.25, 0.39, 0.68, 0.79, nullptr, 1.33}},
                             {"source", "LTD repository README, 8-action mean (not strictly comparable)"}};
  json d8 = json::object(), dall = json::object();
  for (std::size_t a = 0; a < t.actions.size(); ++a) {
    d8[t.actions[a]] = {{"model", row(t.model_3d, a)}, {"zero_velocity", t.zero_3d[a]}};
    dall[t.actions[a]] = {
        {"model", row(t.model_3d_all, a)}, {"zero_velocity", t.zero_3d_all[a]}, {"samples", t.windows_3d[a]}};
  }
  const auto mean_of = [&](const std::vector<double>& m, const std::vector<double>& z) {
    return json{{"model", t.has_model ? json(m) : json(nullptr)}, {"zero_velocity", z}};
  };
  j["joint_error_3d"] = {
      {"metric",
       "mean over the 38 joints of LTD's CMU skeleton (forward kinematics, bone offsets x 70, root not applied) of "
       "the joint distance; the papers call the unit mm"},
      {"observed_frames", kObserved3d},
      {"eight_sample",
       {{"windows", "the Euler protocol's 8 per action, its last 10 observed frames"},
        {"actions", d8},
        {"mean", mean_of(t.mean_model_3d, t.mean_zero_3d)}}},
      {"whole_test_set",
       {{"windows", "every 35-frame window (10 observed, 25 predicted), stride 1"},
        {"actions", dall},
        {"mean", mean_of(t.mean_model_3d_all, t.mean_zero_3d_all)}}},
      {"published_8_action_means",
       {{"ltd_8_sample", {11.3, 19.8, 36.9, 45.5, nullptr, 92.7}},
        {"ltd_whole_test_set_rerun_by_pgbig", {9.3, 17.1, 33.0, 40.9, 55.8, 86.2}},
        {"msr_gcn_whole_test_set", {8.72, 15.83, 30.57, 38.10, 51.83, 78.63}},
        {"pgbig_whole_test_set", {7.6, 14.3, 29.0, 36.6, 50.9, 80.1}},
        {"source",
         "LTD README (test_run_1, 8 samples); MSR-GCN and PGBIG papers (whole test set); 8-action means, ours 6"}}}};
  j["model_info"] = model_info.empty() ? json(nullptr) : json::parse(model_info);
  return j.dump();
}

std::string benchmark_text(const BenchmarkTable& t, const std::string& model_label) {
  std::string out =
      "CMU-Mocap test split, Euler-angle L2 at 80 160 320 400 560 1000 ms (8 samples per action; "
      "the all-windows variant at the end)\n";
  char buf[256];
  auto line = [&](const std::string& name, const std::vector<double>& v, bool mm = false) {
    std::snprintf(buf, sizeof buf, "  %-22s", name.c_str());
    out += buf;
    for (double x : v) {
      std::snprintf(buf, sizeof buf, mm ? " %7.2f" : " %6.3f", x);
      out += buf;
    }
    out += "\n";
  };
  for (std::size_t a = 0; a < t.actions.size(); ++a) {
    out += t.actions[a] + "\n";
    if (t.has_model) line(model_label, t.model[a]);
    line("zero-velocity", t.zero[a]);
  }
  out += "6-action mean\n";
  if (t.has_model) line(model_label, t.mean_model);
  line("zero-velocity", t.mean_zero);
  out += "  LTD published mean       0.250  0.390  0.680  0.790      -  1.330  (LTD README, 8-action mean)\n";
  out += "6-action mean, all windows\n";
  if (t.has_model) line(model_label, t.mean_model_all);
  line("zero-velocity", t.mean_zero_all);
  out += "3D joint error (LTD's CMU skeleton, 38 joints, 10 observed frames), 6-action mean, 8 samples per action\n";
  if (t.has_model) line(model_label, t.mean_model_3d, true);
  line("zero-velocity", t.mean_zero_3d, true);
  out += "  LTD published (8 act.)   11.30   19.80   36.90   45.50       -   92.70\n";
  out += "3D joint error, 6-action mean, whole test set (every 35-frame window)\n";
  if (t.has_model) line(model_label, t.mean_model_3d_all, true);
  line("zero-velocity", t.mean_zero_3d_all, true);
  out +=
      "  published (8 actions): LTD re-run by PGBIG 9.3 17.1 33.0 40.9 55.8 86.2; MSR-GCN 8.72 15.83 30.57 38.10 "
      "51.83 78.63; PGBIG 7.6 14.3 29.0 36.6 50.9 80.1\n";
  if (!t.has_model) out += "model: none (--no-model)\n";
  return out;
}

}  // namespace motiongen::eval

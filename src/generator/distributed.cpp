#include "generator/distributed.h"

#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"

namespace motiongen::generator {

namespace {

using Clock = std::chrono::steady_clock;

// The first line of an exception's text (c10 errors carry a backtrace after it).
std::string first_line(const std::exception& e) {
  std::string s = e.what();
  const std::size_t nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

struct Endpoint {
  bool tcp = false;
  std::string host, path;
  std::uint16_t port = 0;
};

Endpoint parse_rendezvous(const std::string& url) {
  Endpoint e;
  if (url.rfind("file://", 0) == 0) {
    e.path = url.substr(7);
    return e;
  }
  e.tcp = true;
  const std::string rest = url.substr(6);
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size())
    throw Error("rendezvous '" + url + "' needs tcp://HOST:PORT");
  e.host = rest.substr(0, colon);
  if (e.host.size() > 2 && e.host.front() == '[' && e.host.back() == ']') e.host = e.host.substr(1, e.host.size() - 2);
  char* end = nullptr;
  const long port = std::strtol(rest.c_str() + colon + 1, &end, 10);
  if (*end != '\0' || port < 1 || port > 65535) throw Error("rendezvous '" + url + "': the port must be 1..65535");
  e.port = static_cast<std::uint16_t>(port);
  return e;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

bool is_loopback(const std::string& host) { return host == "127.0.0.1" || host == "localhost" || host == "::1"; }

std::shared_ptr<::gloo::transport::Device> gloo_device(const Distributed& d, const Endpoint& e) {
  std::string interface = d.interface;
  if (interface.empty())
    if (const char* env = std::getenv("GLOO_SOCKET_IFNAME")) interface = env;
  if (!interface.empty()) return c10d::ProcessGroupGloo::createDeviceForInterface(interface);
  if (!e.tcp || is_loopback(e.host)) return c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1");
  return c10d::ProcessGroupGloo::createDefaultDevice();
}

}  // namespace

struct ProcessGroup::Impl {
  Distributed settings;
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
  std::vector<std::pair<std::size_t, std::size_t>> buckets;  // parameter index ranges
  std::vector<at::Tensor> flat;                              // one buffer per bucket (reused every step)
  double allreduce_seconds = 0;

  std::chrono::milliseconds timeout() const {
    return std::chrono::milliseconds(static_cast<long>(settings.timeout_seconds * 1000));
  }
  // A file store the ranks that left could not clean up: removed, so that a
  // new run can meet at the same path.
  void remove_file_store() const {
    if (settings.rendezvous.rfind("file://", 0) == 0) std::remove(settings.rendezvous.substr(7).c_str());
  }
  std::string who() const {
    return "rank " + std::to_string(settings.rank) + " of " + std::to_string(settings.world_size);
  }

  // A collective failed: says which ranks stopped answering. Every rank that
  // fails marks itself alive in the store; those that do not within a few
  // seconds are named (when the store itself is gone: rank 0, which serves a
  // tcp:// rendezvous).
  [[noreturn]] void fail(const std::string& during, const std::exception& e) {
    const std::string why = first_line(e);
    std::string missing;
    int gone = 0;
    try {
      store->set("alive/" + std::to_string(settings.rank), std::vector<std::uint8_t>{1});
      const auto wait = std::chrono::milliseconds(
          std::min<long>(3000, std::max<long>(500, static_cast<long>(settings.timeout_seconds * 250))));
      std::this_thread::sleep_for(wait);
      for (int r = 0; r < settings.world_size; ++r)
        if (r != settings.rank && !store->check({"alive/" + std::to_string(r)})) {
          missing += (missing.empty() ? "" : ", ") + std::to_string(r);
          ++gone;
        }
      if (!missing.empty()) missing = (missing.find(',') == std::string::npos ? "rank " : "ranks ") + missing;
      // The last rank left to fail removes a file store (the others still read
      // it); rank 0, which serves a TCP store, stays until the others have
      // looked (at most the wait again).
      const std::int64_t failed = store->add("failed", 1);
      if (gone > 0 && failed + gone >= settings.world_size) remove_file_store();
      const auto until = std::chrono::steady_clock::now() + wait;
      const bool tcp = settings.rendezvous.rfind("tcp://", 0) == 0;
      while (tcp && settings.rank == 0 && gone > 0 && store->add("failed", 0) + gone < settings.world_size &&
             std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    } catch (const std::exception&) {
      missing = "rank 0 (which serves the rendezvous)";
    }
    if (missing.empty()) missing = "a rank";
    throw Error(who() + ": " + missing + " stopped answering during " + during + " (" + why + ")", settings.rendezvous);
  }

  void run(at::Tensor& t, const std::string& during) {
    std::vector<at::Tensor> ts{t};
    try {
      group->allreduce(ts)->wait();
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      fail(during, e);
    }
  }
};

ProcessGroup::ProcessGroup(const Distributed& d) : impl_(std::make_unique<Impl>()) {
  d.validate();
  Impl& m = *impl_;
  m.settings = d;
  const Endpoint e = parse_rendezvous(d.rendezvous);
  try {
    if (e.tcp) {
      c10d::TCPStoreOptions o;
      o.port = e.port;
      o.isServer = d.rank == 0;
      o.numWorkers = static_cast<std::size_t>(d.world_size);
      o.waitWorkers = true;
      o.timeout = m.timeout();
      m.store = c10::make_intrusive<c10d::TCPStore>(e.host, o);
    } else {
      m.store = c10::make_intrusive<c10d::FileStore>(e.path, d.world_size);
      m.store->setTimeout(m.timeout());
    }
    m.store = c10::make_intrusive<c10d::PrefixStore>("motiongen", m.store);
    m.store->add("joined", 1);
    auto options = c10d::ProcessGroupGloo::Options::create(m.timeout());
    options->devices.push_back(gloo_device(d, e));
    options->threads = 1;
    m.group = c10::make_intrusive<c10d::ProcessGroupGloo>(m.store, d.rank, d.world_size, options);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& ex) {
    std::string joined;
    try {
      if (m.store)
        joined =
            ", " + std::to_string(m.store->add("joined", 0)) + " of " + std::to_string(d.world_size) + " ranks joined";
    } catch (const std::exception&) {
    }
    m.remove_file_store();
    throw Error(m.who() + ": rendezvous failed within " + seconds_text(d.timeout_seconds) + joined + " (" +
                    first_line(ex) + ")",
                d.rendezvous);
  }
}

ProcessGroup::~ProcessGroup() = default;

int ProcessGroup::rank() const { return impl_->settings.rank; }
int ProcessGroup::size() const { return impl_->settings.world_size; }

void ProcessGroup::broadcast(const std::vector<torch::Tensor>& tensors) {
  torch::NoGradGuard ng;
  for (const torch::Tensor& t : tensors) {
    std::vector<at::Tensor> ts{t.detach()};
    try {
      impl_->group->broadcast(ts)->wait();
    } catch (const std::exception& e) {
      impl_->fail("the start's broadcast of the parameters", e);
    }
  }
}

ProcessGroup::StepTotals ProcessGroup::average_gradients(const std::vector<torch::Tensor>& params, long windows,
                                                         double loss, bool stop) {
  Impl& m = *impl_;
  constexpr long kHead = 3;  // windows, loss x windows, stop
  if (m.buckets.empty()) {
    const std::size_t cap = static_cast<std::size_t>(m.settings.bucket_mib) << 20;
    std::size_t first = 0, bytes = 0;
    for (std::size_t i = 0; i < params.size(); ++i) {
      const std::size_t b = static_cast<std::size_t>(params[i].numel()) * sizeof(float);
      if (i > first && bytes + b > cap) {
        m.buckets.emplace_back(first, i);
        first = i;
        bytes = 0;
      }
      bytes += b;
    }
    m.buckets.emplace_back(first, params.size());
    for (std::size_t k = 0; k < m.buckets.size(); ++k) {
      long n = k == 0 ? kHead : 0;
      for (std::size_t i = m.buckets[k].first; i < m.buckets[k].second; ++i) n += params[i].numel();
      m.flat.push_back(torch::empty({n}, torch::kFloat));
    }
  }
  StepTotals totals;
  const auto w = static_cast<float>(windows);
  for (std::size_t k = 0; k < m.buckets.size(); ++k) {
    float* buf = m.flat[k].data_ptr<float>();
    float* p = buf;
    if (k == 0) {
      *p++ = w;
      *p++ = static_cast<float>(loss * static_cast<double>(windows));
      *p++ = stop ? 1.0f : 0.0f;
    }
    for (std::size_t i = m.buckets[k].first; i < m.buckets[k].second; ++i) {
      const long n = params[i].numel();
      const torch::Tensor& g = params[i].grad();
      if (g.defined() && windows > 0) {
        if (!g.is_contiguous() || g.scalar_type() != torch::kFloat) throw Error("gradients must be contiguous floats");
        const float* src = g.data_ptr<float>();
        for (long j = 0; j < n; ++j) p[j] = src[j] * w;
      } else {
        std::fill(p, p + n, 0.0f);
      }
      p += n;
    }
    const auto t0 = Clock::now();
    m.run(m.flat[k], "the gradient all-reduce");
    m.allreduce_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    p = buf;
    if (k == 0) {
      totals.windows = static_cast<long>(p[0] + 0.5f);
      totals.loss_sum = p[1];
      totals.stop = p[2] > 0.5f;
      p += kHead;
    }
    const float inv = totals.windows > 0 ? 1.0f / static_cast<float>(totals.windows) : 0.0f;
    for (std::size_t i = m.buckets[k].first; i < m.buckets[k].second; ++i) {
      torch::Tensor param = params[i];
      if (!param.grad().defined()) param.mutable_grad() = torch::zeros_like(param);
      float* dst = param.grad().data_ptr<float>();
      const long n = param.numel();
      for (long j = 0; j < n; ++j) dst[j] = p[j] * inv;
      p += n;
    }
  }
  return totals;
}

std::vector<double> ProcessGroup::sum(const std::vector<double>& values) {
  at::Tensor t = torch::tensor(values, torch::kDouble);
  impl_->run(t, "the validation");
  return std::vector<double>(t.data_ptr<double>(), t.data_ptr<double>() + t.numel());
}

bool ProcessGroup::any(bool flag) {
  at::Tensor t = torch::full({1}, flag ? 1.0f : 0.0f);
  impl_->run(t, "an epoch's end");
  return t.item<float>() > 0.5f;
}

std::string ProcessGroup::share(const std::string& key, const std::string& bytes) {
  Impl& m = *impl_;
  try {
    if (m.settings.rank == 0) {
      m.store->set("share/" + key, std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
      return bytes;
    }
    const std::vector<std::uint8_t> v = m.store->get("share/" + key);
    return std::string(v.begin(), v.end());
  } catch (const std::exception& e) {
    m.fail("the transfer of the " + key + " from rank 0", e);
  }
}

double ProcessGroup::allreduce_seconds() const { return impl_->allreduce_seconds; }

void read_checkpoint(const std::string& path, ProcessGroup* group, Checkpoint& state, Net& net,
                     torch::optim::Adam& opt) {
  if (!group) return read_checkpoint(path, state, net, opt);
  // Rank 0's file, or why it could not be read ('1' or '0' first), so that
  // no rank waits for bytes that will not come.
  std::string bytes;
  if (group->rank() == 0) {
    try {
      bytes = "1" + read_file(path);
    } catch (const Error& e) {
      bytes = "0" + e.reason();
    }
  }
  bytes = group->share("checkpoint", bytes);
  if (bytes.empty() || bytes[0] != '1') {
    if (group->rank() == 0) throw Error(bytes.substr(1), path);
    throw Error("rank " + std::to_string(group->rank()) + ": rank 0 could not read the checkpoint (" +
                    bytes.substr(bytes.empty() ? 0 : 1) + ")",
                path);
  }
  read_checkpoint_bytes(bytes.substr(1), path, state, net, opt);
}

}  // namespace motiongen::generator

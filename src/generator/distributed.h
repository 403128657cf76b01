// The process group of a data-parallel training run (torch.distributed's
// c10d: a TCPStore or FileStore rendezvous, ProcessGroupGloo collectives).
// Internal (torch).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "generator/checkpoint.h"
#include "generator/net.h"
#include "motiongen/generator/generator.h"

namespace motiongen::generator {

class ProcessGroup {
 public:
  // Joins the group: waits (up to the timeout) for every rank at the
  // rendezvous. Throws Error naming the rendezvous and the ranks missing.
  explicit ProcessGroup(const Distributed& settings);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const;
  int size() const;

  // Rank 0's values of `tensors` (the same shapes on every rank) to every rank.
  void broadcast(const std::vector<torch::Tensor>& tensors);

  struct StepTotals {
    long windows = 0;     // over all ranks
    double loss_sum = 0;  // sum over ranks of the local mean loss x local windows
    bool stop = false;    // some rank asked to stop after this step
  };
  // Replaces every parameter's gradient by the mean gradient over the global
  // batch (the sum over ranks of the local mean gradient x local windows,
  // divided by all windows), in buckets of at most Distributed::bucket_mib;
  // the step's loss and stop flag travel in the first bucket. A parameter
  // without a gradient counts as zero (a rank with no window in the step).
  StepTotals average_gradients(const std::vector<torch::Tensor>& params, long windows, double loss, bool stop);

  // The sums over ranks of `values`.
  std::vector<double> sum(const std::vector<double>& values);

  // Whether `flag` is true on any rank.
  bool any(bool flag);

  // Rank 0's `bytes` (ignored elsewhere) on every rank, through the store.
  std::string share(const std::string& key, const std::string& bytes);

  // Seconds spent in all-reduce calls of average_gradients so far.
  double allreduce_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// read_checkpoint() of `path` in a process group (nullptr: this process
// alone): rank 0 reads the file and every other rank the same bytes from it.
void read_checkpoint(const std::string& path, ProcessGroup* group, Checkpoint& state, Net& net,
                     torch::optim::Adam& optimizer);

}  // namespace motiongen::generator

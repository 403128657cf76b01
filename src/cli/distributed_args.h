// The options of a data-parallel training run, shared by the commands that train.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/defaults.h"
#include "cli/torch_args.h"

namespace motiongen::cli {

inline void add_distributed_options(CLI::App* sub, DistributedArgs* a) {
  sub->add_option("--world-size", a->world_size,
                  "processes (ranks) training one model together, data-parallel (default 1: this one alone)")
      ->check(CLI::Range(1, 4096));
  sub->add_option("--rank", a->rank, "this process's rank, 0 .. world size - 1 (rank 0 writes the model)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--rendezvous", a->rendezvous,
                  "where the ranks meet: tcp://HOST:PORT (rank 0 listens on PORT) or file://PATH (a new file in a "
                  "folder every rank sees)");
  sub->add_option("--timeout", a->timeout,
                  "seconds a rank waits at the rendezvous or for a peer before it fails, naming the rank (default " +
                      number_text(a->timeout) + ")")
      ->check(CLI::PositiveNumber);
  sub->add_option("--interface", a->interface,
                  "network interface for the all-reduce (default: $GLOO_SOCKET_IFNAME, else loopback for file:// and "
                  "a loopback host, else this host's address)");
}

}  // namespace motiongen::cli

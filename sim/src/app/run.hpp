// `chute run`: build the world and the grains, run warm-up then the measured duration, write the
// HDF5 output (atomically: OUT.h5.tmp renamed when complete), checkpoints with [checkpoint], and
// resume from OUT.h5.ckpt when asked. Exit status per the contract.
#pragma once
#include <string>

#include "io/scene.hpp"

namespace chute {

struct RunOptions {
  std::string output;  // OUT.h5
  bool quiet = false;
  bool resume = false;  // continue from OUT.h5.ckpt when it exists
};

void run_scene(const Scene& s, const RunOptions& o);

}  // namespace chute

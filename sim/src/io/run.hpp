// `chute run`: build the world and the grains, run warm-up then the measured duration, write the
// HDF5 output (atomically: OUT.h5.tmp renamed when complete). Exit status per the contract.
#pragma once
#include <string>

#include "io/scene.hpp"

namespace chute {

struct RunOptions {
  std::string output;   // OUT.h5
  bool quiet = false;
};

void run_scene(const Scene& s, const RunOptions& o);

}  // namespace chute

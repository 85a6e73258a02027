// What an engine holds right after a clock rebase, in its storage order (sorted by cell): with
// the world it determines the rest of the run bit for bit, since cubes, neighbour lists and
// events are rebuilt from it exactly as the rebase built them. Checkpoints store it.
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/columns.hpp"
#include "core/vec.hpp"
#include "core/walls.hpp"
#include "core/world.hpp"

namespace chute {

template <int D>
struct EngineImage {
  std::vector<Vec<D>> r, v;  // at the rebase time (local times are all 0)
  std::vector<double> R, mass;
  // The per-grain columns of the kernel (rest_since) and of the effects (core/columns.hpp), by
  // name; times on the rebased clock.
  std::vector<ImageColumn> columns;
  std::vector<std::int32_t> id;      // grain identity of each storage slot
  std::vector<std::uint32_t> count;  // events per grain: prediction tags, RNG counters
  std::vector<std::uint8_t> resting;
  double origin = 0.0;             // absolute time of the rebase
  double stuck_check_time = -1.0;  // collapse check: time at its last look
  Counters counters;
  std::array<FaceTally, 6> tally{};
  int size() const { return static_cast<int>(r.size()); }
  const ImageColumn* column(std::string_view name) const {
    for (const ImageColumn& c : columns)
      if (c.name == name) return &c;
    return nullptr;
  }
};

}  // namespace chute

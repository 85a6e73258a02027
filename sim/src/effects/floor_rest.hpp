// The floor's rest rule (docs/model.md, "Rest rules"), in every engine under gravity: a grain
// that leaves the bottom face at an outgoing speed v_y <= Face::rest_speed comes to rest on it,
// on the plane exactly with v_y = 0; it slides, feeling no gravity, until a pair collision lifts
// it (Kernel::lift). Counted per face (FaceTally::rests) and in Counters::rests.
#pragma once
#include "core/walls.hpp"

namespace chute {

struct FloorRest {
  template <class L>
  void settle(L& e, int i, const Face& F, double rho) const {
    auto& p = e.grains[i];
    if (!(F.axis == 1 && F.side == 0 && p.v[1] <= F.rest_speed)) return;
    e.status[i] = L::kOnFloor;
    e.rest_since[i] = e.now;
    p.v[1] = 0.0;
    p.r[1] = rho;
    ++e.tally[2].rests;
    ++e.counters.rests;
  }
};

}  // namespace chute

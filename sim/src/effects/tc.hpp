// The TC model (Luding & McNamara; docs/model.md): a pair collision is elastic when either grain's
// previous pair collision is less than t_c = World::tc old; each such collision is counted
// (Counters::tc_elastic). It keeps each grain's last pair collision in Kernel::last.
#pragma once
#include "core/world.hpp"

namespace chute {

struct Tc {
  double tc;
  template <int D>
  explicit Tc(const World<D>& w) : tc(w.tc) {}
  template <class L>
  void restitution(L& e, int i, int j, double, double& mu) const {
    if (e.now - e.last[i] < tc || e.now - e.last[j] < tc) {
      mu = 1.0;
      ++e.counters.tc_elastic;
    }
  }
  template <class L>
  void contact(L& e, int i, int j) const {
    e.last[i] = e.last[j] = e.now;
  }
};

}  // namespace chute

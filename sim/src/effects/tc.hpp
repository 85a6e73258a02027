// The TC model (Luding & McNamara; docs/model.md): a pair collision is elastic when either grain's
// previous pair collision is less than t_c = World::tc old; each such collision is counted
// (Counters::tc_elastic). Each grain's last pair collision is its per-grain column `last`
// (core/columns.hpp): a time on the rebased clock, -1e300 before the first.
#pragma once
#include "core/columns.hpp"
#include "core/world.hpp"

namespace chute {

struct Tc {
  static constexpr GrainColumn columns[] = {{"last", -1e300, true, "sqrt(a/g)"}};
  double tc;
  template <int D>
  explicit Tc(const World<D>& w) : tc(w.tc) {}
  template <class L>
  void restitution(L& e, int i, int j, double, double& mu) const {
    const double* last = e.template column<Tc>(0);
    if (e.now - last[i] < tc || e.now - last[j] < tc) {
      mu = 1.0;
      ++e.counters.tc_elastic;
    }
  }
  template <class L>
  void contact(L& e, int i, int j) const {
    double* last = e.template column<Tc>(0);
    last[i] = last[j] = e.now;
  }
};

}  // namespace chute

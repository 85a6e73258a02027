// The restitution law of pair collisions (core/restitution.hpp): mu = Law(v_n). An elastic
// world has none, and mu stays 1.
#pragma once
#include "core/world.hpp"

namespace chute {

template <class Law>
struct PairLaw {
  Law law;
  template <int D>
  explicit PairLaw(const World<D>& w) : law(w.law) {}
  template <class L>
  void restitution(L&, int, int, double vn, double& mu) const {
    mu = law(vn);
  }
};

}  // namespace chute

// The face responses every engine has (they keep no state: a face of an absent kind costs one
// comparison per face hit). reflecting: v_n -> mu(v_n) v_n outwards, mu the face's law (1 while
// the grains grow, and then v_out = mu max(v_n + rho_dot, 0) + rho_dot); lossy: also
// v_y -> (1 - loss) v_y, on side faces only. The sieve, which keeps a waiting line, is an
// effect of its own (effects/sieve.hpp).
#pragma once
#include <algorithm>
#include <stdexcept>

#include "core/effect.hpp"
#include "core/walls.hpp"
#include "core/world.hpp"

namespace chute {

struct Reflect {
  static constexpr WallKind kind = WallKind::reflecting;
  template <class L>
  static bool respond(L& e, int i, const Face& F, double rho_dot) {
    auto& v = e.grains[i].v;
    const int a = F.axis;
    const double vn = F.side == 0 ? -v[a] : v[a];
    const double mu = L::kGrowth ? 1.0 : F.law(vn);
    const double v_out = mu * std::max(vn + rho_dot, 0.0) + rho_dot;
    v[a] = F.side == 0 ? v_out : -v_out;
    return true;
  }
};

struct Lossy {
  static constexpr WallKind kind = WallKind::lossy;
  template <int D>
  explicit Lossy(const World<D>& w) {
    for (const Face& f : w.faces)
      if (f.kind == kind && f.axis == 1)
        throw std::runtime_error("a lossy face must be a side face (x or z)");
  }
  template <class L>
  static bool respond(L& e, int i, const Face& F, double rho_dot) {
    Reflect::respond(e, i, F, rho_dot);
    e.grains[i].v[1] *= 1.0 - F.loss;
    return true;
  }
};

using Responses = List<Reflect, Lossy>;

}  // namespace chute

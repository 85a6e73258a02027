// Restitution mu(v_n) for the normal approach speed v_n > 0: elastic (1), constant mu, or the
// paper's Eq. 2: mu = 1 - (1 - mu0) (v_n/v0)^0.7 for v_n < v0, mu0 above. Optional elastic
// threshold.
#pragma once
#include <cmath>
#include <string_view>
#include <vector>

namespace chute {

enum class LawKind { elastic, constant, velocity_dependent };
// The scene's name of each law (`law = "..."`), indexed by LawKind.
inline const std::vector<std::string_view> law_names{"elastic", "constant", "velocity-dependent"};

struct Restitution {
  LawKind law = LawKind::elastic;
  double mu_const = 1.0, mu0 = 0.9, v0 = 1.0, exponent = 0.7, elastic_below = 0.0;

  double operator()(double vn) const {
    if (vn < elastic_below) return 1.0;
    switch (law) {
      case LawKind::elastic:
        return 1.0;
      case LawKind::constant:
        return mu_const;
      case LawKind::velocity_dependent:
        return vn < v0 ? 1.0 - (1.0 - mu0) * std::pow(vn / v0, exponent) : mu0;
    }
    return 1.0;
  }
};

}  // namespace chute

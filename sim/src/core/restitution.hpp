// Restitution mu(v_n) for the normal approach speed v_n > 0: elastic (1), constant mu, or the
// paper's Eq. 2: mu = 1 - (1 - mu0) (v_n/v0)^0.7 for v_n < v0, mu0 above; each law elastic below
// its threshold v_n < elastic_below. Restitution is a law as a world describes it (the pair law,
// each face's law); Constant and VelocityDependent are the laws themselves.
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
  double operator()(double vn) const;
};

struct Constant {
  double mu, below;
  explicit Constant(const Restitution& r) : mu(r.mu_const), below(r.elastic_below) {}
  double operator()(double vn) const { return vn < below ? 1.0 : mu; }
};

// Eq. 2.
struct VelocityDependent {
  double mu0, v0, exponent, below;
  explicit VelocityDependent(const Restitution& r)
      : mu0(r.mu0), v0(r.v0), exponent(r.exponent), below(r.elastic_below) {}
  double operator()(double vn) const {
    if (vn < below) return 1.0;
    return vn < v0 ? 1.0 - (1.0 - mu0) * std::pow(vn / v0, exponent) : mu0;
  }
};

inline double Restitution::operator()(double vn) const {
  switch (law) {
    case LawKind::elastic:
      return 1.0;
    case LawKind::constant:
      return Constant(*this)(vn);
    case LawKind::velocity_dependent:
      return VelocityDependent(*this)(vn);
  }
  return 1.0;
}

}  // namespace chute

// Kinetic theory of the elastic hard-grain gas shared by the gas tests: Carnahan-Starling and
// Henderson pressures, the contact value, Enskog rates, the Maxwell speed averages and the
// free-time distributions.
#pragma once
#include <cmath>
#include <vector>

namespace chute::test {

// Units: grain radius a = 1 (diameter sigma = 2), mass m = 1, kT = 1 at preparation, g = 1.
constexpr double kPi = 3.14159265358979323846;
constexpr double kSigma = 2.0;

//
// Virial pressure. For hard grains the only forces are the impulses J_i = -J_j at contact, along
// r_ij = r_i - r_j (minimum image). The virial theorem over a run of length T gives
//   P V = (2/D) <K> + (1/(D T)) sum_coll r_ij . J_i,
// and at contact r_ij . J_i = sigma |J| (J_i points along r_ij, |r_ij| = sigma). With N kT =
// 2<K>/D,
//   Z = P V/(N kT) = 1 + (1/(D N kT T)) sum_coll sigma |J|.
// The same virial written with the pair distribution, g(r) jumping to g(sigma) at contact, gives
//   3D: Z = 1 + (2 pi/3) n sigma^3 g(sigma) = 1 + 4 phi g(sigma)   (phi = pi n sigma^3/6),
//   2D: Z = 1 + (pi/2) n sigma^2 g(sigma)   = 1 + 2 phi g(sigma)   (phi = pi n sigma^2/4),
// so g(sigma) = (Z - 1)/(2^(D-1) phi), with Z from Carnahan-Starling (3D) or Henderson (2D):
//   Z_CS = (1 + phi + phi^2 - phi^3)/(1 - phi)^3,   Z_H = (1 + phi^2/8)/(1 - phi)^2.
inline double z_theory(int dim, double phi) {
  if (dim == 3) return (1.0 + phi + phi * phi - phi * phi * phi) / std::pow(1.0 - phi, 3);
  return (1.0 + phi * phi / 8.0) / ((1.0 - phi) * (1.0 - phi));
}
inline double g_contact(int dim, double phi) {
  return (z_theory(dim, phi) - 1.0) / (std::pow(2.0, dim - 1) * phi);
}

// Excess chemical potential beta mu_ex = int_0^phi (Z - 1)/phi' dphi' + Z - 1:
//   CS: (8 phi - 9 phi^2 + 3 phi^3)/(1 - phi)^3;
//   Henderson: (Z - 1)/phi = (9/8)/(1 - phi)^2 + (7/8)/(1 - phi), so
//   beta mu_ex = (9/8)(1/(1 - phi) - 1) - (7/8) ln(1 - phi) + Z - 1.
// Both start as 2 B2 n = 2^D phi (8 phi in 3D, 4 phi in 2D).
inline double mu_excess(int dim, double phi) {
  if (dim == 3)
    return (8.0 * phi - 9.0 * phi * phi + 3.0 * phi * phi * phi) / std::pow(1.0 - phi, 3);
  return 9.0 / 8.0 * (1.0 / (1.0 - phi) - 1.0) - 7.0 / 8.0 * std::log(1.0 - phi) +
         z_theory(2, phi) - 1.0;
}

// Enskog collision rate of one grain: partners sit at contact with density n g(sigma), and a
// partner of relative velocity u is hit at rate n g(sigma) S |u|, with the cross-section S = pi
// sigma^2 (3D) or the width 2 sigma (2D). The relative velocity is Maxwellian with the reduced mass
// m/2:
//   3D <|u|> = sqrt(8 kT/(pi m/2)) = 4 sqrt(kT/(pi m)),  2D <|u|> = sqrt(pi kT/(2 m/2)) = sqrt(pi
//   kT/m), 3D Gamma = n g pi sigma^2 4 sqrt(kT/(pi m)) = 4 sqrt(pi) n sigma^2 g(sigma) sqrt(kT/m),
//   2D Gamma = n g 2 sigma sqrt(pi kT/m)        = 2 sqrt(pi) n sigma g(sigma) sqrt(kT/m).
inline double cross_section(int dim) { return dim == 3 ? kPi * kSigma * kSigma : 2.0 * kSigma; }
inline double mean_relative_speed_all(int dim) {
  return dim == 3 ? 4.0 / std::sqrt(kPi) : std::sqrt(kPi);
}
inline double enskog_rate(int dim, double n, double phi, double kT) {
  return n * g_contact(dim, phi) * cross_section(dim) * mean_relative_speed_all(dim) *
         std::sqrt(kT);
}

// Speeds in units of sqrt(kT/m): c = |v| sqrt(m/kT). Maxwell speed densities
//   3D f(c) = sqrt(2/pi) c^2 exp(-c^2/2),   2D f(c) = c exp(-c^2/2).
inline double maxwell(int dim, double c) {
  return dim == 3 ? std::sqrt(2.0 / kPi) * c * c * std::exp(-0.5 * c * c)
                  : c * std::exp(-0.5 * c * c);
}

// <|v - v'|> over a Maxwellian v' (units sqrt(kT/m)), the speed-dependent rate being
// lambda(v) = n g(sigma) S <|v - v'|>.
//   3D, u0 = sqrt(2), x = c/u0: u0 [(x + 1/(2x)) erf(x) + exp(-x^2)/sqrt(pi)] (2/sqrt(pi) u0 at c =
//   0). 2D: (1/2 pi) int d^2w exp(-w^2/2) |c - w|, the mean of a Rice variable of offset c and unit
//   width:
//       sqrt(pi/2) exp(-y) [(1 + 2y) I0(y) + 2y I1(y)], y = c^2/4.
inline double mean_relative_speed(int dim, double c) {
  if (dim == 3) {
    const double u0 = std::sqrt(2.0), x = c / u0;
    if (x < 1e-6) return u0 * 2.0 / std::sqrt(kPi) * (1.0 + x * x / 3.0);
    return u0 * ((x + 0.5 / x) * std::erf(x) + std::exp(-x * x) / std::sqrt(kPi));
  }
  const double y = 0.25 * c * c;
  return std::sqrt(kPi / 2.0) * std::exp(-y) *
         ((1.0 + 2.0 * y) * std::cyl_bessel_i(0.0, y) + 2.0 * y * std::cyl_bessel_i(1.0, y));
}

// int_0^inf f(c) h(c) dc by Simpson's rule on [0, 12].
template <class F>
inline double maxwell_average(int dim, F h) {
  const int n = 4000;
  const double cmax = 12.0, dc = cmax / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double c = k * dc, w = k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += w * maxwell(dim, c) * h(c);
  }
  return s * dc / 3.0;
}

// Free times. Between collisions a grain's speed v is constant and it collides at rate lambda(v)
// (molecular chaos), so an interval that starts at speed v lasts tau with density
// lambda e^(-lambda tau). Intervals are started by collisions; in equilibrium the speeds leaving
// collisions are distributed as those entering them, f(v) lambda(v)/<lambda>. Hence:
//   intervals between consecutive collisions: P(tau) = <lambda^2 e^(-lambda tau)>/<lambda>,
//     mean 1/<lambda> (the Enskog free time), P(tau > x/<lambda>) = <lambda e^(-x
//     lambda/<lambda>)>/<lambda>;
//   time from a fixed instant to a grain's next collision (speed then Maxwellian):
//     P(w) = <lambda e^(-lambda w)> (the plain Maxwell-weighted mixture), mean <1/lambda>,
//     P(w > x/<lambda>) = <e^(-x lambda/<lambda>)>.
// Both are universal in units of 1/<lambda>: lambda is proportional to <|v - v'|>.
struct FreeTimeTheory {
  int dim;
  double mean_rel = 0.0;          // <lambda> / (n g S), in units of sqrt(kT/m)
  std::vector<double> weight, l;  // Simpson weight x f(c_k), lambda(c_k)/<lambda>: tabulated once
  explicit FreeTimeTheory(int d) : dim(d) {
    const int n = 4000;
    const double cmax = 12.0, dc = cmax / n;
    for (int k = 0; k <= n; ++k) {
      const double c = k * dc, w = k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0);
      weight.push_back(w * dc / 3.0 * maxwell(d, c));
      l.push_back(mean_relative_speed(d, c));
      mean_rel += weight.back() * l.back();
    }
    for (double& x : l) x /= mean_rel;
  }
  double interval_tail(double x) const {
    double s = 0.0;
    for (std::size_t k = 0; k < l.size(); ++k) s += weight[k] * l[k] * std::exp(-x * l[k]);
    return s;
  }
  double wait_tail(double x) const {
    double s = 0.0;
    for (std::size_t k = 0; k < l.size(); ++k) s += weight[k] * std::exp(-x * l[k]);
    return s;
  }
};

}  // namespace chute::test

// prepare_grains: random sequential addition at the largest dilute scale that places every grain,
// then growth to full size by an elastic engine (Engine<D, Mode::growth>).
#include "core/prepare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "core/engine.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"

namespace chute {
namespace {

// Radius of grain i: uniform a(1 + delta(2U - 1)); one-sided a(1 - delta U); gaussian
// a(1 + delta N) redrawn outside +-gaussian_cut std and below gaussian_min_radius a.
double draw_radius(const GrainsSpec& g, std::uint64_t seed, int i) {
  const double a = g.radius, d = g.polydispersity;
  switch (g.form) {
    case Polydispersity::uniform:
      return a * (1.0 + d * (2.0 * uniform(seed, Stream::radius, i, 0) - 1.0));
    case Polydispersity::one_sided:
      return a * (1.0 - d * uniform(seed, Stream::radius, i, 0));
    case Polydispersity::gaussian:
      for (std::uint64_t k = 0; k < 1000; ++k) {
        const double x = normal(seed, Stream::radius, i, k);
        const double r = a * (1.0 + d * x);
        if (std::abs(x) <= gaussian_cut && r >= gaussian_min_radius * a) return r;
      }
      return a;
  }
  return a;
}

// Random sequential addition at scale s0 inside the box (walls keep a radius away); false when a
// grain finds no free spot in 100,000 tries.
template <int D>
bool place_random(State<D>& st, const World<D>& w, double s0, std::uint64_t seed) {
  const int n = st.size();
  double rmax = 0.0;
  for (double r : st.radius) rmax = std::max(rmax, r * s0);
  const double cell = 2.0 * rmax;
  std::array<long long, D> nc;
  for (int a = 0; a < D; ++a) nc[a] = std::max(1LL, static_cast<long long>(w.L[a] / cell));
  std::unordered_map<long long, std::vector<int>> grid;
  auto key = [&](const std::array<long long, D>& c) {
    long long k = 0;
    for (int a = D - 1; a >= 0; --a) k = k * (nc[a] + 2) + (c[a] + 1);
    return k;
  };
  auto cell_of = [&](const Vec<D>& r) {
    std::array<long long, D> c;
    for (int a = 0; a < D; ++a)
      c[a] = std::min(nc[a] - 1, static_cast<long long>(r[a] / w.L[a] * nc[a]));
    return c;
  };
  for (int i = 0; i < n; ++i) {
    const double ri = st.radius[i] * s0;
    bool placed = false;
    for (std::uint64_t attempt = 0; attempt < 100000 && !placed; ++attempt) {
      Vec<D> r;
      for (int a = 0; a < D; ++a) {
        const double u = uniform(seed, Stream::position, i, attempt * D + a);
        r[a] = w.inv_period[a] != 0.0 ? u * w.L[a] : ri + u * (w.L[a] - 2.0 * ri);
      }
      const auto c = cell_of(r);
      bool free = true;
      std::array<int, D> o;
      o.fill(-1);
      while (free) {
        std::array<long long, D> cc;
        for (int a = 0; a < D; ++a) {
          cc[a] = c[a] + o[a];
          if (w.inv_period[a] != 0.0) cc[a] = (cc[a] + nc[a]) % nc[a];
        }
        if (auto it = grid.find(key(cc)); it != grid.end())
          for (int j : it->second) {
            Vec<D> d = st.r[j] - r;
            for (int a = 0; a < D; ++a) d[a] -= w.L[a] * std::nearbyint(d[a] * w.inv_period[a]);
            const double s = ri + st.radius[j] * s0;
            if (d.squaredNorm() < s * s) free = false;
          }
        int a = 0;
        while (a < D && ++o[a] > 1) o[a++] = -1;
        if (a == D) break;
      }
      if (free) {
        st.r[i] = r;
        grid[key(c)].push_back(i);
        placed = true;
      }
    }
    if (!placed) return false;
  }
  return true;
}

}  // namespace

template <int D>
State<D> prepare_grains(const GrainsSpec& g, const World<D>& w, const std::string& file) {
  const int n = static_cast<int>(g.count);
  State<D> st;
  st.r.assign(n, Vec<D>::Zero());
  st.v.assign(n, Vec<D>::Zero());
  st.radius.resize(n);
  st.mass.resize(n);
  double vol = 0.0;
  for (int i = 0; i < n; ++i) {
    st.radius[i] = draw_radius(g, w.seed, i);
    st.mass[i] = std::pow(st.radius[i] / g.radius, D);
    vol += grain_volume<D>(st.radius[i]);
  }
  const double phi = vol / w.L.prod();
  const double phi_rsa = D == 2 ? 0.35 : 0.25;
  double s0 = g.placement == "random" || phi <= phi_rsa ? 1.0 : std::pow(phi_rsa / phi, 1.0 / D);
  // Growth starts from the largest scale (a tenth smaller each time) at which every grain finds a
  // spot: a thin slab (spheres in 2D) packs like disks, so phi_rsa can be too much for it.
  while (!place_random<D>(st, w, s0, w.seed)) {
    if (g.placement == "random" || s0 < 0.3)
      throw InputError(file + ": key 'grains.count': cannot place " + std::to_string(n) +
                       " grains without overlap; lower the count or enlarge the box");
    s0 *= 0.9;
  }
  Vec<D> p = Vec<D>::Zero();
  double m = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a)
      st.v[i][a] = normal(w.seed, Stream::velocity, i, a) * std::sqrt(g.temperature / st.mass[i]);
    p += st.mass[i] * st.v[i];
    m += st.mass[i];
  }
  if (n > 1)
    for (int i = 0; i < n; ++i) st.v[i] -= p / m;
  if (s0 < 1.0) {
    World<D> gw = w;
    for (Face& f : gw.faces) {
      f.kind = WallKind::reflecting;
      f.law = Restitution{};
    }
    gw.g = 0.0;
    gw.law = Restitution{};
    gw.tc = 0.0;
    gw.gamma = g.growth_rate;
    gw.scale = s0;
    gw.temperature = g.temperature;
    for (int i = 0; i < n; ++i) st.radius[i] *= s0;
    Engine<D, Mode::growth> grow(gw, st);
    grow.run_until((1.0 - s0) / g.growth_rate);
    st = grow.state();
    for (int i = 0; i < n; ++i) st.radius[i] = draw_radius(g, w.seed, i);
  }
  return st;
}

template State<2> prepare_grains<2>(const GrainsSpec&, const World<2>&, const std::string&);
template State<3> prepare_grains<3>(const GrainsSpec&, const World<3>&, const std::string&);

}  // namespace chute

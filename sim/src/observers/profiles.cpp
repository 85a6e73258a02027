// Slab sums: w = V_in/V per grain and slab; u = s + m1/w, dv^2 = m2/w - (m1/w)^2, kurtosis from
// central moments mu4/mu2^2; collisional r_ij,a J_i,b shared by the segment fraction f per slab.
#include "observers/profiles.hpp"

#include <limits>

namespace chute {

template <int D>
Profiles<D>::Profiles(const ProfilesSpec& spec, const Window<D>& w)
    : dy_(spec.dy), every_(spec.every), t0_(w.t0), T_(w.T), Ly_(w.world.L[1]) {
  if (!(dy_ > 0.0) || !(every_ > 0.0))
    throw InputError("observe.profiles: dy and every must be positive");
  for (int a = 0; a < D; ++a)
    if (a != 1) area_ *= w.world.L[a];
  nslab_ = bins::count(Ly_, dy_);
  periodic_ = w.world.inv_period[1] != 0.0;
  m_.assign(nslab_, SlabMoments<D>{});
  coll_.assign(static_cast<std::size_t>(nslab_) * D * D, 0.0);
  if (spec.block < 0.0) throw InputError("observe.profiles: block must be >= 0");
  if (spec.block > 0.0) {
    const std::vector<double> t = sample_times();
    blocks_.emplace(spec.block, t0_, t.empty() ? T_ : t.back() - t0_, nslab_);
  }
}

template <int D>
std::vector<double> Profiles<D>::slab_volumes() const {
  std::vector<double> V(nslab_);
  for (int k = 0; k < nslab_; ++k)
    V[k] = ((k + 1 == nslab_ ? Ly_ : (k + 1) * dy_) - k * dy_) * area_;
  return V;
}

template <int D>
std::vector<double> Profiles<D>::shifts_y() const {
  std::vector<double> s(nslab_);
  for (int k = 0; k < nslab_; ++k) s[k] = m_[k].shift[1];
  return s;
}

template <int D>
std::optional<ProfileBlocksResult> Profiles<D>::blocks_result() const {
  if (!blocks_) return std::nullopt;
  return blocks_->result(slab_volumes(), shifts_y());
}

template <int D>
void Profiles<D>::sample(double t, const State<D>& s) {
  ++n_samples_;
  if (blocks_) blocks_->start_sample(t);
  for (int i = 0; i < s.size(); ++i) {
    if (!s.in_box(i)) continue;  // waiting above the lid
    const double y = s.r[i][1], R = s.radius[i], V = grain_volume<D>(R), m = s.mass[i];
    const Vec<D>& v = s.v[i];
    bins::for_each_overlap(
        y - R, y + R, dy_, nslab_, Ly_, periodic_, [&](int k, double a, double b) {
          const double vol = bins::volume_below<D>(b - y, R) - bins::volume_below<D>(a - y, R);
          if (!(vol > 0.0)) return;
          SlabMoments<D>& M = m_[k];
          if (!M.shifted) {
            for (int c = 0; c < D; ++c) M.shift[c] = v[c];
            M.shifted = true;
          }
          const double mw = m * vol / V;
          double c[D];
          for (int e = 0; e < D; ++e) c[e] = v[e] - M.shift[e];
          M.w += mw;
          M.vol += vol;
          for (int e = 0; e < D; ++e) {
            M.m1[e] += mw * c[e];
            for (int f = 0; f < D; ++f) M.m2[e][f] += mw * c[e] * c[f];
          }
          const double cy2 = c[1] * c[1];
          M.m3y += mw * cy2 * c[1];
          M.m4y += mw * cy2 * cy2;
          ++M.count;
          if (blocks_) blocks_->add(k, mw, vol, c[1]);
        });
  }
}

template <int D>
void Profiles<D>::pair(const PairHit& h) {
  if (h.t < t0_ - 1e-9 || h.t > t0_ + T_ + 1e-9) return;
  double K[D][D];  // r_ij,a J_i,b with J_i = -impulse q
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) K[a][b] = (h.ri[a] - h.rj[a]) * (-h.impulse * h.q[b]);
  bins::split_segment(h.ri[1], h.rj[1], dy_, nslab_, Ly_, periodic_, [&](int k, double f) {
    double* P = &coll_[static_cast<std::size_t>(k) * D * D];
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) P[a * D + b] += f * K[a][b];
  });
}

template <int D>
ProfilesResult Profiles<D>::result() const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = nslab_, DD = D * D;
  ProfilesResult r;
  r.nslab = n;
  r.dim = D;
  r.n_samples = n_samples_;
  r.y.resize(n);
  r.phi.resize(n);
  r.kurtosis_vy.resize(n);
  r.acceleration_y.assign(n, nan);
  r.samples.resize(n);
  r.velocity.assign(n * D, nan);
  r.fluctuation.assign(n * D, nan);
  r.pressure_kinetic.assign(n * DD, n_samples_ > 0 ? 0.0 : nan);
  r.pressure_collisional.assign(n * DD, 0.0);
  r.pressure.resize(n * DD);
  const double ns = static_cast<double>(n_samples_);
  const std::vector<double> volumes = slab_volumes();
  for (int k = 0; k < n; ++k) {
    const SlabMoments<D>& M = m_[k];
    const double lo = k * dy_, hi = k + 1 == n ? Ly_ : (k + 1) * dy_, V = volumes[k];
    r.y[k] = 0.5 * (lo + hi);
    r.phi[k] = n_samples_ > 0 ? M.vol / (V * ns) : nan;
    r.samples[k] = M.count;
    r.kurtosis_vy[k] = nan;
    if (M.w > 0.0) {
      double d[D];
      for (int a = 0; a < D; ++a) d[a] = M.m1[a] / M.w;
      for (int a = 0; a < D; ++a) {
        r.velocity[k * D + a] = M.shift[a] + d[a];
        r.fluctuation[k * D + a] = M.m2[a][a] / M.w - d[a] * d[a];
        for (int b = 0; b < D; ++b)
          r.pressure_kinetic[k * DD + a * D + b] = (M.m2[a][b] - M.m1[a] * d[b]) / (V * ns);
      }
      const double e2 = M.m2[1][1] / M.w, e3 = M.m3y / M.w, e4 = M.m4y / M.w, u = d[1];
      const double mu2 = e2 - u * u,
                   mu4 = e4 - 4.0 * u * e3 + 6.0 * u * u * e2 - 3.0 * u * u * u * u;
      if (mu2 > 0.0) r.kurtosis_vy[k] = mu4 / (mu2 * mu2);
    }
    for (int e = 0; e < DD; ++e) {
      if (T_ > 0.0) r.pressure_collisional[k * DD + e] = coll_[k * DD + e] / (V * T_);
      r.pressure[k * DD + e] = r.pressure_kinetic[k * DD + e] + r.pressure_collisional[k * DD + e];
    }
  }
  for (int k = 0; k < n && n > 1; ++k) {  // central differences, one-sided at the ends
    const int lo = std::max(k - 1, 0), hi = std::min(k + 1, n - 1);
    const double u = r.velocity[k * D + 1];
    r.acceleration_y[k] =
        u * (r.velocity[hi * D + 1] - r.velocity[lo * D + 1]) / (r.y[hi] - r.y[lo]);
  }
  return r;
}

template <int D>
void Profiles<D>::write(H5Writer& w, const std::string& g) const {
  const ProfilesResult r = result();
  const hsize_t n = static_cast<hsize_t>(r.nslab), d = D;
  const std::string pu = D == 3 ? "M g / a^2" : "M g / a";
  // Dimension scales: the slabs, then the components a (and b of the tensors), 0 x, 1 y, 2 z.
  const std::vector<std::string> axes = {g + "/y", g + "/component_a", g + "/component_b"};
  auto put = [&](const std::string& name, const std::vector<double>& x, std::vector<hsize_t> dims,
                 const std::string& units, const std::string& meaning) {
    const std::size_t rank = dims.size();
    w.dataset(g + "/" + name, x, std::move(dims), units);
    w.attr(g + "/" + name, "meaning", meaning);
    w.attach_scales(g + "/" + name, std::vector<std::string>(axes.begin(), axes.begin() + rank));
  };
  w.group(g);
  w.dataset(axes[0], r.y, {n}, "a");
  w.attr(axes[0], "meaning", "slab centres");
  w.scale(axes[0]);
  const std::vector<std::int64_t> component = {0, 1, 2};
  for (const char* ab : {"a", "b"}) {
    const std::string path = g + "/component_" + ab;
    w.dataset(path, std::vector<std::int64_t>(component.begin(), component.begin() + D), {d}, "1");
    w.attr(path, "meaning", std::string("Cartesian component ") + ab + ": 0 x, 1 y, 2 z");
    w.scale(path);
  }
  put("phi", r.phi, {n}, "1", "packing fraction: exact grain volume inside the slab / slab volume");
  put("velocity", r.velocity, {n, d}, "sqrt(g a)", "u_a = <v_a>, weights m V_in/V");
  put("fluctuation", r.fluctuation, {n, d}, "g a", "variance <v_a^2> - <v_a>^2, weights m V_in/V");
  put("kurtosis_vy", r.kurtosis_vy, {n}, "1", "<c_y^4>/<c_y^2>^2, c = v - u");
  put("pressure_kinetic", r.pressure_kinetic, {n, d, d}, pu,
      "sum m w c_a c_b / (V_slab N_samples)");
  put("pressure_collisional", r.pressure_collisional, {n, d, d}, pu,
      "sum_coll f r_ij,a J_i,b / (V_slab T), f the segment fraction in the slab");
  put("pressure", r.pressure, {n, d, d}, pu, "pressure_kinetic + pressure_collisional");
  put("acceleration_y", r.acceleration_y, {n}, "g",
      "convenience: steady-state material derivative u_y du_y/dy, central differences of "
      "velocity[:,1]");
  w.dataset(g + "/samples", r.samples, {n}, "count");
  w.attr(g + "/samples", "meaning", "grain samples touching the slab (all sampling times)");
  w.attach_scales(g + "/samples", {axes[0]});
  w.attr(g, "dy", dy_);
  w.attr(g, "every", every_);
  w.attr(g, "t0", t0_);
  w.attr(g, "T", T_);
  w.attr(g, "n_samples", n_samples_);
  if (blocks_) {
    w.attr(g, "block", blocks_->length());
    blocks_->write(w, g, axes[0], slab_volumes(), shifts_y());
  }
}

template <int D>
void Profiles<D>::save(H5Writer& w, const std::string& g) const {
  std::vector<double> sums;
  std::vector<std::int64_t> flags;
  for (const SlabMoments<D>& M : m_) {
    for_each_sum<D>(M, [&](double x) { sums.push_back(x); });
    flags.push_back(M.shifted);
    flags.push_back(M.count);
  }
  w.dataset(g + "/sums", sums, {sums.size()}, "1");
  w.dataset(g + "/flags", flags, {flags.size()}, "1");
  w.dataset(g + "/collisional", coll_, {coll_.size()}, "1");
  w.attr(g, "n_samples", n_samples_);
  if (blocks_) blocks_->save(w, g);
}

template <int D>
void Profiles<D>::load(const H5Reader& r, const std::string& g) {
  std::vector<double> sums;  // sized as save() packs m_
  for (const SlabMoments<D>& M : m_) for_each_sum<D>(M, [&](double x) { sums.push_back(x); });
  std::vector<std::int64_t> flags(2 * m_.size());
  r.fill(g + "/sums", sums);
  r.fill(g + "/flags", flags);
  r.fill(g + "/collisional", coll_);
  std::size_t k = 0;
  for (std::size_t s = 0; s < m_.size(); ++s) {
    for_each_sum<D>(m_[s], [&](double& x) { x = sums[k++]; });
    m_[s].shifted = flags[2 * s] != 0;
    m_[s].count = flags[2 * s + 1];
  }
  n_samples_ = r.attr_int64(g, "n_samples");
  if (blocks_) blocks_->load(r, g);
}

template class Profiles<2>;
template class Profiles<3>;

}  // namespace chute

// Bin sums per height window: u_y = s_y + m_y/w, dv_y^2 = m_yy/w - (m_y/w)^2, n = count/(V_bin
// N_s); V_bin = dx_k (window height inside the box) (depth in 3D); collisions by segment midpoint
// in y.
#include "observers/width.hpp"

#include <cmath>
#include <limits>

namespace chute {

template <int D>
WidthProfiles<D>::WidthProfiles(const WidthSpec& spec, const Window<D>& w)
    : heights_(spec.heights),
      half_(spec.half_height),
      dx_(spec.dx),
      every_(spec.every),
      t0_(w.t0),
      T_(w.T),
      Lx_(w.world.L[0]),
      Ly_(w.world.L[1]) {
  if (!(dx_ > 0.0) || !(half_ > 0.0) || !(every_ > 0.0))
    throw InputError("observe.width: dx, half_height and every must be positive");
  if (heights_.empty()) throw InputError("observe.width: heights must not be empty");
  if constexpr (D == 3) depth_ = w.world.L[2];
  nx_ = bins::count(Lx_, dx_);
  periodic_x_ = w.world.inv_period[0] != 0.0;
  periodic_y_ = w.world.inv_period[1] != 0.0;
  b_.assign(heights_.size() * nx_, Bin{});
}

template <int D>
double WidthProfiles<D>::dy_from(double y, double h) const {
  double d = y - h;
  if (periodic_y_) d -= Ly_ * std::nearbyint(d / Ly_);
  return d;
}

template <int D>
double WidthProfiles<D>::window_volume(int ih, int k) const {
  const double h = heights_[ih];
  const double height = periodic_y_ ? std::min(2.0 * half_, Ly_)
                                    : std::min(h + half_, Ly_) - std::max(h - half_, 0.0);
  const double width = (k + 1 == nx_ ? Lx_ : (k + 1) * dx_) - k * dx_;
  return std::max(height, 0.0) * width * depth_;
}

template <int D>
void WidthProfiles<D>::sample(double, const State<D>& s) {
  ++n_samples_;
  const int nh = static_cast<int>(heights_.size());
  for (int i = 0; i < s.size(); ++i) {
    if (!s.in_box(i)) continue;  // waiting above the lid
    const Vec<D>& r = s.r[i];
    const Vec<D>& v = s.v[i];
    const double m = s.mass[i];
    const int k = bins::bin_of(r[0], dx_, nx_, Lx_, periodic_x_);
    for (int ih = 0; ih < nh; ++ih) {
      if (std::abs(dy_from(r[1], heights_[ih])) > half_) continue;
      Bin& B = b_[ih * nx_ + k];
      if (!B.shifted) {
        B.sx = v[0];
        B.sy = v[1];
        B.shifted = true;
      }
      const double cx = v[0] - B.sx, cy = v[1] - B.sy;
      B.w += m;
      B.mx += m * cx;
      B.my += m * cy;
      B.mxx += m * cx * cx;
      B.myy += m * cy * cy;
      B.mxy += m * cx * cy;
      ++B.count;
    }
  }
}

template <int D>
void WidthProfiles<D>::pair(const PairHit& h) {
  if (h.t < t0_ - 1e-9 || h.t > t0_ + T_ + 1e-9) return;
  const double K = (h.ri[0] - h.rj[0]) * (-h.impulse * h.q[1]);  // r_ij,x J_i,y
  const double ymid = 0.5 * (h.ri[1] + h.rj[1]);
  const int nh = static_cast<int>(heights_.size());
  for (int ih = 0; ih < nh; ++ih) {
    if (std::abs(dy_from(ymid, heights_[ih])) > half_) continue;
    Bin* row = &b_[ih * nx_];
    bins::split_segment(h.ri[0], h.rj[0], dx_, nx_, Lx_, periodic_x_,
                        [&](int k, double f) { row[k].coll += f * K; });
  }
}

template <int D>
WidthResult WidthProfiles<D>::result() const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  WidthResult r;
  r.nh = static_cast<int>(heights_.size());
  r.nx = nx_;
  r.n_samples = n_samples_;
  r.heights = heights_;
  for (int k = 0; k < nx_; ++k)
    r.x.push_back(0.5 * (k * dx_ + (k + 1 == nx_ ? Lx_ : (k + 1) * dx_)));
  const std::size_t n = b_.size();
  r.vy.assign(n, nan);
  r.fluctuation_vy.assign(n, nan);
  r.number_density.assign(n, nan);
  r.pxy_kinetic.assign(n, nan);
  r.pxy_collisional.assign(n, 0.0);
  r.pxy.resize(n);
  r.samples.resize(n);
  const double ns = static_cast<double>(n_samples_);
  for (int ih = 0; ih < r.nh; ++ih)
    for (int k = 0; k < nx_; ++k) {
      const std::size_t e = ih * nx_ + k;
      const Bin& B = b_[e];
      const double V = window_volume(ih, k);
      r.samples[e] = B.count;
      if (n_samples_ > 0 && V > 0.0) {
        r.number_density[e] = B.count / (V * ns);
        r.pxy_kinetic[e] = B.w > 0.0 ? (B.mxy - B.mx * B.my / B.w) / (V * ns) : 0.0;
      }
      if (B.w > 0.0) {
        const double dy = B.my / B.w;
        r.vy[e] = B.sy + dy;
        r.fluctuation_vy[e] = B.myy / B.w - dy * dy;
      }
      if (T_ > 0.0 && V > 0.0) r.pxy_collisional[e] = B.coll / (V * T_);
      r.pxy[e] = r.pxy_kinetic[e] + r.pxy_collisional[e];
    }
  return r;
}

template <int D>
void WidthProfiles<D>::write(H5Writer& w, const std::string& g) const {
  const WidthResult r = result();
  const hsize_t nh = static_cast<hsize_t>(r.nh), nx = static_cast<hsize_t>(r.nx);
  const std::string pu = D == 3 ? "M g / a^2" : "M g / a", nu = D == 3 ? "a^-3" : "a^-2";
  const std::vector<std::string> axes = {g + "/heights", g + "/x"};  // dimension scales of tables
  auto put = [&](const std::string& name, const std::vector<double>& x, std::vector<hsize_t> dims,
                 const std::string& units, const std::string& meaning) {
    const bool axis = dims.size() == 1;
    w.dataset(g + "/" + name, x, std::move(dims), units);
    w.attr(g + "/" + name, "meaning", meaning);
    if (axis)
      w.scale(g + "/" + name);
    else
      w.attach_scales(g + "/" + name, axes);
  };
  w.group(g);
  put("x", r.x, {nx}, "a", "bin centres");
  put("heights", r.heights, {nh}, "a", "window centres h, window |y - h| <= half_height");
  put("vy", r.vy, {nh, nx}, "sqrt(g a)", "mass-weighted mean v_y of grain centres in the bin");
  put("fluctuation_vy", r.fluctuation_vy, {nh, nx}, "g a", "variance <v_y^2> - <v_y>^2");
  put("number_density", r.number_density, {nh, nx}, nu, "grain centres per bin volume");
  put("pxy_kinetic", r.pxy_kinetic, {nh, nx}, pu, "sum m c_x c_y / (V_bin N_samples)");
  put("pxy_collisional", r.pxy_collisional, {nh, nx}, pu,
      "sum_coll f r_ij,x J_i,y / (V_bin T), segment midpoint in the window, f its x fraction in "
      "the bin");
  put("pxy", r.pxy, {nh, nx}, pu, "pxy_kinetic + pxy_collisional");
  w.dataset(g + "/samples", r.samples, {nh, nx}, "count");
  w.attr(g + "/samples", "meaning", "grain samples in the bin (all sampling times)");
  w.attach_scales(g + "/samples", axes);
  w.attr(g, "dx", dx_);
  w.attr(g, "half_height", half_);
  w.attr(g, "every", every_);
  w.attr(g, "t0", t0_);
  w.attr(g, "T", T_);
  w.attr(g, "n_samples", n_samples_);
}

template <int D>
void WidthProfiles<D>::save(H5Writer& w, const std::string& g) const {
  std::vector<double> sums;
  std::vector<std::int64_t> flags;
  for (const Bin& B : b_) {
    Bin::for_each_sum(B, [&](double x) { sums.push_back(x); });
    flags.push_back(B.shifted);
    flags.push_back(B.count);
  }
  w.dataset(g + "/sums", sums, {sums.size()}, "1");
  w.dataset(g + "/flags", flags, {flags.size()}, "1");
  w.attr(g, "n_samples", n_samples_);
}

template <int D>
void WidthProfiles<D>::load(const H5Reader& r, const std::string& g) {
  std::vector<double> sums;  // sized as save() packs b_
  for (const Bin& B : b_) Bin::for_each_sum(B, [&](double x) { sums.push_back(x); });
  std::vector<std::int64_t> flags(2 * b_.size());
  r.fill(g + "/sums", sums);
  r.fill(g + "/flags", flags);
  std::size_t k = 0;
  for (std::size_t e = 0; e < b_.size(); ++e) {
    Bin::for_each_sum(b_[e], [&](double& x) { x = sums[k++]; });
    b_[e].shifted = flags[2 * e] != 0;
    b_[e].count = flags[2 * e + 1];
  }
  n_samples_ = r.attr_int64(g, "n_samples");
}

template class WidthProfiles<2>;
template class WidthProfiles<3>;

}  // namespace chute

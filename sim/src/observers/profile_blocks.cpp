// Block sums per (block, slab): sum m w, sum V_in, sum m w c_y and the grain samples; N_j per
// block.
#include "observers/profile_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "observers/profiles.hpp"

namespace chute {

ProfileBlocks::ProfileBlocks(double block, double t0, double span, int nslab)
    : block_(block), t0_(t0), nslab_(nslab) {
  if (!(block_ > 0.0)) throw InputError("observe.profiles: block must be positive");
  nblock_ = bins::count(span, block_);
  const std::size_t n = static_cast<std::size_t>(nblock_) * nslab_;
  w_.assign(n, 0.0);
  vol_.assign(n, 0.0);
  m1y_.assign(n, 0.0);
  count_.assign(n, 0);
  n_samples_.assign(nblock_, 0);
}

void ProfileBlocks::start_sample(double t) {
  const double j = std::ceil((t - t0_) / block_ - 1e-9) - 1.0;
  open_ = static_cast<int>(std::clamp(j, 0.0, nblock_ - 1.0));
  ++n_samples_[open_];
}

ProfileBlocksResult ProfileBlocks::result(const std::vector<double>& slab_volume,
                                          const std::vector<double>& shift) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = static_cast<std::size_t>(nblock_) * nslab_;
  ProfileBlocksResult r;
  r.nblock = nblock_;
  r.nslab = nslab_;
  r.t.resize(nblock_);
  r.phi.assign(n, nan);
  r.mass.assign(n, nan);
  r.vy.assign(n, nan);
  r.samples = count_;
  r.n_samples = n_samples_;
  for (int j = 0; j < nblock_; ++j) {
    r.t[j] = t0_ + j * block_;
    const double ns = static_cast<double>(n_samples_[j]);
    for (int k = 0; k < nslab_; ++k) {
      const std::size_t i = static_cast<std::size_t>(j) * nslab_ + k;
      if (ns > 0.0) {
        r.phi[i] = vol_[i] / (slab_volume[k] * ns);
        r.mass[i] = w_[i] / ns;
      }
      if (w_[i] > 0.0) r.vy[i] = shift[k] + m1y_[i] / w_[i];
    }
  }
  return r;
}

void ProfileBlocks::write(H5Writer& w, const std::string& group, const std::string& y_scale,
                          const std::vector<double>& slab_volume,
                          const std::vector<double>& shift) const {
  const ProfileBlocksResult r = result(slab_volume, shift);
  const std::string g = group + "/blocks", t = g + "/t";
  const hsize_t nb = static_cast<hsize_t>(nblock_), ns = static_cast<hsize_t>(nslab_);
  w.group(g);
  w.dataset(t, r.t, {nb}, "sqrt(a/g)");
  w.attr(t, "meaning", "block start times t_j = t0 + j block; block j holds (t_j, t_j + block]");
  w.scale(t);
  auto put = [&](const std::string& name, const auto& x, const std::string& units,
                 const std::string& meaning) {
    w.dataset(g + "/" + name, x, {nb, ns}, units);
    w.attr(g + "/" + name, "meaning", meaning);
    w.attach_scales(g + "/" + name, {t, y_scale});
  };
  put("phi", r.phi, "1", "packing fraction: sum V_in / V_slab, averaged over the block's samples");
  put("mass", r.mass, "M",
      "grain mass in the slab: sum m V_in / V, averaged over the block's samples");
  put("vy", r.vy, "sqrt(g a)", "u_y = <v_y> over the block, weights m V_in/V");
  put("samples", r.samples, "count", "grain samples touching the slab in the block");
  w.dataset(g + "/n_samples", r.n_samples, {nb}, "count");
  w.attr(g + "/n_samples", "meaning", "sampling times in the block");
  w.attach_scales(g + "/n_samples", {t});
}

void ProfileBlocks::save(H5Writer& w, const std::string& group) const {
  std::vector<double> sums;
  for (const std::vector<double>* v : {&w_, &vol_, &m1y_})
    sums.insert(sums.end(), v->begin(), v->end());
  std::vector<std::int64_t> counts = count_;
  counts.insert(counts.end(), n_samples_.begin(), n_samples_.end());
  w.dataset(group + "/block_sums", sums, {sums.size()}, "1");
  w.dataset(group + "/block_counts", counts, {counts.size()}, "1");
}

void ProfileBlocks::load(const H5Reader& r, const std::string& group) {
  const std::size_t n = w_.size();
  std::vector<double> sums(3 * n);
  std::vector<std::int64_t> counts(n + n_samples_.size());
  r.fill(group + "/block_sums", sums);
  r.fill(group + "/block_counts", counts);
  std::copy_n(sums.begin(), n, w_.begin());
  std::copy_n(sums.begin() + n, n, vol_.begin());
  std::copy_n(sums.begin() + 2 * n, n, m1y_.begin());
  std::copy_n(counts.begin(), n, count_.begin());
  std::copy(counts.begin() + n, counts.end(), n_samples_.begin());
}

}  // namespace chute

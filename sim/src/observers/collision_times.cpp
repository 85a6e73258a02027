// CollisionTimes: binning of pair and face hits into per-region, per-block histograms, and the
// HDF5 layout /observers/collision_times/{shared edges, <region>/<histograms>}, units on each.
#include "observers/collision_times.hpp"

#include <algorithm>
#include <cmath>

namespace chute {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("[observe.collision_times]: " + what);
}

const char* kIntervalRule =
    "an interval runs from a grain's event at t_s to its next event of the same kind at t_e; it "
    "counts iff t0 <= t_s and t_e <= t0 + T, in the block of t_e and in every region holding the "
    "grain's centre at t_e; a sieve transmission ends all open intervals of the grain";

}  // namespace

template <int D>
CollisionTimes<D>::CollisionTimes(const CollisionTimesSpec& spec, const Window<D>& w)
    : spec_(spec),
      t0_(w.t0),
      t1_(w.t0 + w.T),
      T_(w.T),
      blocks_(spec.blocks),
      world_(w.world),
      cut_(spec.cutoffs),
      ncut_(static_cast<int>(spec.cutoffs.size())) {
  require(spec.tau_min > 0.0 && spec.tau_max > spec.tau_min, "need 0 < tau_min < tau_max");
  require(spec.impulse_min > 0.0 && spec.impulse_max > spec.impulse_min,
          "need 0 < impulse_min < impulse_max");
  require(spec.per_decade >= 1, "per_decade must be >= 1");
  require(spec.linear_max > 0.0 && spec.linear_bins >= 1, "need linear_max > 0, linear_bins >= 1");
  require(spec.blocks >= 1, "blocks must be >= 1");
  require(w.T >= 0.0, "measured duration T must be >= 0");
  for (double c : cut_) require(c >= 0.0, "cut-offs must be >= 0");
  tau_bins_ = LogBins(spec.tau_min, spec.tau_max, spec.per_decade);
  impulse_bins_ = LogBins(spec.impulse_min, spec.impulse_max, spec.per_decade);
  lin_bins_ = LinBins(spec.linear_max, spec.linear_bins);
  const int nt = tau_bins_.size(), nj = impulse_bins_.size();
  for (const RegionSpec& r : spec.regions) {
    require(!r.name.empty() && r.name.find('/') == std::string::npos,
            "region name '" + r.name + "' must be non-empty and free of '/'");
    require(std::find(reserved_region_names.begin(), reserved_region_names.end(), r.name) ==
                reserved_region_names.end(),
            "region name '" + r.name + "' is reserved");
    for (const Region& q : regions_) require(q.name != r.name, "duplicate region '" + r.name + "'");
    require(r.x.size() == 2 && r.y.size() == 2 && r.x[0] <= r.x[1] && r.y[0] <= r.y[1],
            "region '" + r.name + "' needs x = [x0, x1], y = [y0, y1] with x0 <= x1, y0 <= y1");
    regions_.push_back({r.name, r.x[0], r.x[1], r.y[0], r.y[1], CountTable(blocks_, nt),
                        CountTable(blocks_, lin_bins_.size()), CountTable(blocks_, nt),
                        CountTable(blocks_, nj), CountTable(blocks_, nj),
                        CountTable(blocks_, nt * nj), CountTable(ncut_ * blocks_, nt),
                        CountTable(ncut_ * blocks_, nt), CountTable(blocks_, nt)});
  }
  members_.resize(regions_.size());
  ensure(std::max(w.n, 1) - 1);
}

template <int D>
void CollisionTimes<D>::ensure(int id) {
  const std::size_t need = static_cast<std::size_t>(id) + 1, have = last_pair_.size();
  if (need <= have) return;
  resize_grains(std::max(need, 2 * have));
}

template <int D>
void CollisionTimes<D>::resize_grains(std::size_t n) {
  last_pair_.resize(n, kNone);
  last_r_.resize(n * D, 0.0);
  last_wall_.resize(n, kNone);
  last_cut_.resize(n * ncut_, kNone);
  last_wall_cut_.resize(n * ncut_, kNone);
}

template <int D>
int CollisionTimes<D>::block(double t) const {
  if (!(T_ > 0.0)) return 0;
  const int b = static_cast<int>((t - t0_) / T_ * blocks_);
  return std::clamp(b, 0, blocks_ - 1);
}

template <int D>
int CollisionTimes<D>::regions_at(const double* r) {
  double x = r[0], y = r[1];
  if (world_.inv_period[0] != 0.0) x -= world_.L[0] * std::floor(x * world_.inv_period[0]);
  if (world_.inv_period[1] != 0.0) y -= world_.L[1] * std::floor(y * world_.inv_period[1]);
  int m = 0;
  for (int k = 0; k < static_cast<int>(regions_.size()); ++k) {
    const Region& q = regions_[k];
    if (x >= q.x0 && x <= q.x1 && y >= q.y0 && y <= q.y1) members_[m++] = k;
  }
  return m;
}

template <int D>
void CollisionTimes<D>::forget(int g) {
  last_pair_[g] = kNone;
  last_wall_[g] = kNone;
  for (int c = 0; c < ncut_; ++c) last_cut_[g * ncut_ + c] = last_wall_cut_[g * ncut_ + c] = kNone;
}

template <int D>
void CollisionTimes<D>::end_pair_interval(int g, const double* r, double t, double J, int sJ,
                                          bool in, int b) {
  const int m = in ? regions_at(r) : 0;
  double* last_r = &last_r_[static_cast<std::size_t>(g) * D];
  if (m > 0 && last_pair_[g] >= t0_) {
    const double tau = t - last_pair_[g];
    double d2 = 0.0;
    for (int a = 0; a < D; ++a) {
      double d = r[a] - last_r[a];
      d -= world_.L[a] * std::nearbyint(d * world_.inv_period[a]);
      d2 += d * d;
    }
    const int st = tau_bins_.slot(tau), sl = lin_bins_.slot(tau),
              sd = tau_bins_.slot(std::sqrt(d2));
    const int s2 = st * impulse_bins_.size() + sJ;
    for (int k = 0; k < m; ++k) {
      Region& q = regions_[members_[k]];
      q.tau_log.add(b, st);
      q.tau_lin.add(b, sl);
      q.distance.add(b, sd);
      q.tau_impulse.add(b, s2);
    }
  }
  for (int c = 0; c < ncut_; ++c) {
    if (!(J > cut_[c])) continue;
    double& last = last_cut_[g * ncut_ + c];
    if (m > 0 && last >= t0_) {
      const int st = tau_bins_.slot(t - last);
      for (int k = 0; k < m; ++k) regions_[members_[k]].cutoff_tau.add(c * blocks_ + b, st);
    }
    last = t;
  }
  last_pair_[g] = t;
  for (int a = 0; a < D; ++a) last_r[a] = r[a];
}

template <int D>
void CollisionTimes<D>::pair(const PairHit& h) {
  if (h.t > t1_) return;
  ensure(std::max(h.i, h.j));
  const bool in = h.t >= t0_;
  const int b = block(h.t), sJ = impulse_bins_.slot(h.impulse);
  if (in) {
    double mid[D];
    for (int a = 0; a < D; ++a) mid[a] = 0.5 * (h.ri[a] + h.rj[a]);
    const int m = regions_at(mid);
    for (int k = 0; k < m; ++k) regions_[members_[k]].impulse.add(b, sJ);
  }
  end_pair_interval(h.i, h.ri, h.t, h.impulse, sJ, in, b);
  end_pair_interval(h.j, h.rj, h.t, h.impulse, sJ, in, b);
}

template <int D>
void CollisionTimes<D>::face(const FaceHit& h) {
  if (h.t > t1_) return;
  ensure(h.i);
  if (h.transmitted) {
    forget(h.i);
    return;
  }
  double J2 = 0.0;
  for (int a = 0; a < D; ++a) J2 += h.dp[a] * h.dp[a];
  const double J = std::sqrt(J2);
  const bool in = h.t >= t0_;
  const int b = block(h.t), m = in ? regions_at(h.r) : 0;
  if (m > 0) {
    const int sJ = impulse_bins_.slot(J);
    const int st = last_wall_[h.i] >= t0_ ? tau_bins_.slot(h.t - last_wall_[h.i]) : -1;
    for (int k = 0; k < m; ++k) {
      Region& q = regions_[members_[k]];
      q.wall_impulse.add(b, sJ);
      if (st >= 0) q.wall_tau.add(b, st);
    }
  }
  last_wall_[h.i] = h.t;
  for (int c = 0; c < ncut_; ++c) {
    if (!(J > cut_[c])) continue;
    double& last = last_wall_cut_[h.i * ncut_ + c];
    if (m > 0 && last >= t0_) {
      const int st = tau_bins_.slot(h.t - last);
      for (int k = 0; k < m; ++k) regions_[members_[k]].wall_cutoff_tau.add(c * blocks_ + b, st);
    }
    last = h.t;
  }
}

namespace {

using Dims = std::vector<hsize_t>;
using Names = std::vector<std::string>;

// Bin centres of `edges`: geometric means (logarithmic bins) or midpoints (linear bins).
std::vector<double> centres(const std::vector<double>& edges, bool logarithmic) {
  std::vector<double> c;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k)
    c.push_back(logarithmic ? std::sqrt(edges[k] * edges[k + 1]) : 0.5 * (edges[k] + edges[k + 1]));
  return c;
}

// A dataset with its `meaning` and the dimension scales of its axes (paths, "" for none).
template <class T>
void put(H5Writer& w, const std::string& path, const std::vector<T>& x, const Dims& dims,
         const std::string& units, const std::string& meaning, const Names& scales) {
  w.dataset(path, x, dims, units);
  w.attr(path, "meaning", meaning);
  w.attach_scales(path, scales);
}

// A table of log-bin rows (slot 0 underflow, last overflow) as <base>_counts (lead x n),
// <base>_underflow and <base>_overflow (lead): `what` is counted, `lead` and `bins` name the
// dimension scales of the leading axes and of the bins.
void write_log(H5Writer& w, const std::string& g, const std::string& base, const CountTable& t,
               Dims lead, Names scales, const std::string& bins, const std::string& what) {
  const int n = t.cols - 2;
  std::vector<std::int64_t> counts, under, over;
  for (int r = 0; r < t.rows; ++r) {
    under.push_back(t.at(r, 0));
    over.push_back(t.at(r, n + 1));
    for (int k = 1; k <= n; ++k) counts.push_back(t.at(r, k));
  }
  put(w, g + "/" + base + "_underflow", under, lead, "count",
      what + ", below the first edge (0 included)", scales);
  put(w, g + "/" + base + "_overflow", over, lead, "count", what + ", at or above the last edge",
      scales);
  lead.push_back(static_cast<hsize_t>(n));
  scales.push_back(bins);
  put(w, g + "/" + base + "_counts", counts, lead, "count", what + ", per bin", scales);
}

// A dimension scale of the group: a coordinate along histogram axes.
void put_scale(H5Writer& w, const std::string& path, const std::vector<double>& x,
               const std::string& units, const std::string& meaning) {
  w.dataset(path, x, {x.size()}, units);
  w.attr(path, "meaning", meaning);
  w.scale(path);
}

}  // namespace

template <int D>
void CollisionTimes<D>::write(H5Writer& w, const std::string& group) const {
  w.group(group);
  const std::vector<double> tau_edges = tau_bins_.edges(), lin_edges = lin_bins_.edges(),
                            j_edges = impulse_bins_.edges();
  std::vector<double> block_edges(blocks_ + 1);
  for (int b = 0; b <= blocks_; ++b) block_edges[b] = t0_ + T_ * b / blocks_;
  const std::string tl = group + "/tau_log_centres", dc = group + "/distance_centres",
                    tn = group + "/tau_lin_centres", jc = group + "/impulse_centres",
                    bc = group + "/block_centres", cc = group + "/cutoffs";
  put_scale(w, group + "/tau_log_edges", tau_edges, "sqrt(a/g)",
            "edges of the logarithmic tau bins");
  put_scale(w, group + "/distance_edges", tau_edges, "a", "edges of the distance bins");
  put_scale(w, group + "/tau_lin_edges", lin_edges, "sqrt(a/g)", "edges of the linear tau bins");
  put_scale(w, group + "/impulse_edges", j_edges, "M sqrt(g a)", "edges of the |J| bins");
  put_scale(w, group + "/block_edges", block_edges, "sqrt(a/g)", "edges of the time blocks");
  put_scale(w, cc, cut_, "M sqrt(g a)", "cut-offs J_c of reading B");
  put_scale(w, tl, centres(tau_edges, true), "sqrt(a/g)",
            "centres of the logarithmic tau bins (geometric means of the edges)");
  put_scale(w, dc, centres(tau_edges, true), "a",
            "centres of the distance bins (geometric means of the edges)");
  put_scale(w, tn, centres(lin_edges, false), "sqrt(a/g)", "centres of the linear tau bins");
  put_scale(w, jc, centres(j_edges, true), "M sqrt(g a)",
            "centres of the |J| bins (geometric means of the edges)");
  put_scale(w, bc, centres(block_edges, false), "sqrt(a/g)", "mid-times of the time blocks");
  w.attr(group, "per_decade", static_cast<std::int64_t>(spec_.per_decade));
  w.attr(group, "tau_min", spec_.tau_min);
  w.attr(group, "tau_max", spec_.tau_max);
  w.attr(group, "linear_max", spec_.linear_max);
  w.attr(group, "linear_bins", static_cast<std::int64_t>(spec_.linear_bins));
  w.attr(group, "impulse_min", spec_.impulse_min);
  w.attr(group, "impulse_max", spec_.impulse_max);
  w.attr(group, "blocks", static_cast<std::int64_t>(blocks_));
  w.attr(group, "t0", t0_);
  w.attr(group, "T", T_);
  w.attr(group, "interval_rule", kIntervalRule);
  w.attr(group, "wall_hits", "every non-transmitted face hit (side walls, floor, lid); |J| = |dp|");
  w.attr(group, "impulse_region", "pair: midpoint of the two centres; wall: the grain's centre");
  w.attr(group, "cutoff_rule", "reading B: intervals between consecutive events with |J| > J_c");
  const hsize_t B = blocks_, C = ncut_;
  const int nt = tau_bins_.bins(), nj = impulse_bins_.bins();
  const std::string pair_tau = "intervals tau between a grain's consecutive pair collisions";
  for (const Region& q : regions_) {
    const std::string g = group + "/" + q.name;
    w.group(g);
    w.attr(g, "x", std::vector<double>{q.x0, q.x1});
    w.attr(g, "y", std::vector<double>{q.y0, q.y1});
    write_log(w, g, "tau_log", q.tau_log, {B}, {bc}, tl, pair_tau);
    write_log(w, g, "distance", q.distance, {B}, {bc}, dc,
              "distances between a grain's centres at consecutive pair collisions (minimum image)");
    write_log(w, g, "impulse", q.impulse, {B}, {bc}, jc,
              "pair collisions by |J|, midpoint of the two centres in the region");
    write_log(w, g, "wall_impulse", q.wall_impulse, {B}, {bc}, jc,
              "wall hits by |J| = |dp|, the grain's centre in the region");
    write_log(w, g, "wall_tau", q.wall_tau, {B}, {bc}, tl,
              "intervals tau between a grain's consecutive wall hits");
    write_log(
        w, g, "cutoff_tau", q.cutoff_tau, {C, B}, {cc, bc}, tl,
        "reading B: intervals tau between a grain's consecutive pair collisions with |J| > J_c");
    write_log(w, g, "wall_cutoff_tau", q.wall_cutoff_tau, {C, B}, {cc, bc}, tl,
              "intervals tau between a grain's consecutive wall hits with |J| > J_c");
    std::vector<std::int64_t> lin, lin_over, tj, tj_out;
    for (int b = 0; b < blocks_; ++b) {
      for (int k = 0; k < lin_bins_.bins(); ++k) lin.push_back(q.tau_lin.at(b, k));
      lin_over.push_back(q.tau_lin.at(b, lin_bins_.bins()));
      std::int64_t out = 0;
      for (int s = 0; s < nt + 2; ++s)
        for (int k = 0; k < nj + 2; ++k) {
          const std::int64_t v = q.tau_impulse.at(b, s * (nj + 2) + k);
          if (s >= 1 && s <= nt && k >= 1 && k <= nj)
            tj.push_back(v);
          else
            out += v;
        }
      tj_out.push_back(out);
    }
    put(w, g + "/tau_lin_counts", lin, {B, static_cast<hsize_t>(lin_bins_.bins())}, "count",
        pair_tau + ", linear bins", {bc, tn});
    put(w, g + "/tau_lin_overflow", lin_over, {B}, "count", pair_tau + ", tau > linear_max", {bc});
    const std::string pairs =
        "pairs (tau, |J|): tau between a grain's consecutive pair collisions, |J| of the one "
        "ending it";
    put(w, g + "/tau_impulse_counts", tj, {B, static_cast<hsize_t>(nt), static_cast<hsize_t>(nj)},
        "count", pairs, {bc, tl, jc});
    put(w, g + "/tau_impulse_outside", tj_out, {B}, "count",
        pairs + ", tau or |J| outside the bins", {bc});
  }
}

template <int D>
void CollisionTimes<D>::save(H5Writer& w, const std::string& group) const {
  for (const Region& q : regions_)
    Region::for_each_table(q, [&](const char* name, const CountTable& t) {
      w.dataset(group + "/" + q.name + "/" + name, t.c, {t.c.size()}, "count");
    });
  w.group(group);
  w.attr(group, "grains", static_cast<std::int64_t>(last_pair_.size()));
  w.dataset(group + "/last_pair", last_pair_, {last_pair_.size()}, "sqrt(a/g)");
  w.dataset(group + "/last_r", last_r_, {last_r_.size()}, "a");
  w.dataset(group + "/last_wall", last_wall_, {last_wall_.size()}, "sqrt(a/g)");
  w.dataset(group + "/last_cut", last_cut_, {last_cut_.size()}, "sqrt(a/g)");
  w.dataset(group + "/last_wall_cut", last_wall_cut_, {last_wall_cut_.size()}, "sqrt(a/g)");
}

template <int D>
void CollisionTimes<D>::load(const H5Reader& r, const std::string& group) {
  for (Region& q : regions_)
    Region::for_each_table(q, [&](const char* name, CountTable& t) {
      r.fill(group + "/" + q.name + "/" + name, t.c);
    });
  const std::int64_t grains = r.attr_int64(group, "grains");
  if (grains < 1 || grains > (std::int64_t{1} << 40))
    throw InputError(r.file() + ": '" + group + "@grains' out of range");
  resize_grains(static_cast<std::size_t>(grains));
  r.fill(group + "/last_pair", last_pair_);
  r.fill(group + "/last_r", last_r_);
  r.fill(group + "/last_wall", last_wall_);
  r.fill(group + "/last_cut", last_cut_);
  r.fill(group + "/last_wall_cut", last_wall_cut_);
}

template class CollisionTimes<2>;
template class CollisionTimes<3>;

}  // namespace chute

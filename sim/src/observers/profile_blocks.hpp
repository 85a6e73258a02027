// Time blocks of the slab profiles: block j holds the samples at times t in (t_j, t_j + block],
// t_j = t0 + j block, j < n_b = ceil(span / block), span = last sampling time - t0; so every
// block holds a sample, and the last one may hold fewer than the others.
// Per block and slab, with the window's weights w = V_in/V and shift s (profiles.hpp):
//   phi_j = sum V_in / (V_slab N_j),  M_j = sum m w / N_j,  v_y,j = s + sum m w c_y / sum m w,
// N_j the samples in block j, so that sum_j N_j phi_j / N = phi and
// sum_j N_j M_j v_y,j / sum_j N_j M_j = u_y, the whole-window profiles.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/h5_reader.hpp"
#include "io/h5_writer.hpp"

namespace chute {

// The finished blocks, n_b x n_s row-major; v_y is NaN where a slab held no grain volume in the
// block (all of them before the block's samples are taken).
struct ProfileBlocksResult {
  int nblock = 0, nslab = 0;
  std::vector<double> t, phi, mass, vy;  // t: block start times t_j
  std::vector<std::int64_t> samples, n_samples;
};

class ProfileBlocks {
 public:
  ProfileBlocks(double block, double t0, double span, int nslab);
  double length() const { return block_; }
  // Opens the block of a sampling time t (a sample at a block's end belongs to that block).
  void start_sample(double t);
  // One grain's share of slab k in the open block: mass weight m w, volume V_in, c_y = v_y - s.
  void add(int k, double mw, double vol, double cy) {
    const std::size_t i = static_cast<std::size_t>(open_) * nslab_ + k;
    w_[i] += mw;
    vol_[i] += vol;
    m1y_[i] += mw * cy;
    ++count_[i];
  }
  // slab_volume[k] = V_slab of slab k, shift[k] = s of slab k.
  ProfileBlocksResult result(const std::vector<double>& slab_volume,
                             const std::vector<double>& shift) const;
  // Datasets under group/blocks, axis 1 labelled by the slab scale `y_scale`.
  void write(H5Writer& w, const std::string& group, const std::string& y_scale,
             const std::vector<double>& slab_volume, const std::vector<double>& shift) const;
  // The sums, as datasets block_sums, block_counts of a checkpoint group.
  void save(H5Writer& w, const std::string& group) const;
  void load(const H5Reader& r, const std::string& group);

 private:
  double block_, t0_;
  int nslab_, nblock_, open_ = 0;
  std::vector<double> w_, vol_, m1y_;    // sum m w, sum V_in, sum m w c_y: n_b x n_s
  std::vector<std::int64_t> count_;      // grain samples that touched the slab: n_b x n_s
  std::vector<std::int64_t> n_samples_;  // N_j
};

}  // namespace chute

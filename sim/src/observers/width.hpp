// Profiles across x in windows |y - h| <= half_height (grain centres, mass weights): v_y, dv_y^2,
// n, P_xy = sum m c_x c_y/(V_bin N_s) + sum_coll f r_ij,x J_i,y/(V_bin T), f the segment fraction
// in x.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "observers/profiles.hpp"

namespace chute {

// The finished profiles, nh x nx row-major (NaN where a bin saw no mass).
struct WidthResult {
  int nh = 0, nx = 0;
  std::int64_t n_samples = 0;
  std::vector<double> x, heights, vy, fluctuation_vy, number_density, pxy_kinetic, pxy_collisional,
      pxy;
  std::vector<std::int64_t> samples;
};

template <int D>
class WidthProfiles : public Observer<D> {
 public:
  WidthProfiles(const WidthSpec& spec, const Window<D>& w);
  std::string name() const override { return "width"; }
  bool wants_pairs() const override { return true; }
  std::vector<double> sample_times() const override { return regular_times(t0_, T_, every_); }
  void sample(double t, const State<D>& s) override;
  void pair(const PairHit& h) override;
  void write(H5Writer& w, const std::string& group) const override;
  void save(H5Writer& w, const std::string& group) const override;
  void load(const H5Reader& r, const std::string& group) override;
  WidthResult result() const;

 private:
  // Sums per (height, bin), about a shift s (the first velocity seen there) against round-off.
  struct Bin {
    double w = 0.0, mx = 0.0, my = 0.0, mxx = 0.0, myy = 0.0, mxy = 0.0, sx = 0.0, sy = 0.0;
    bool shifted = false;
    std::int64_t count = 0;
    double coll = 0.0;  // sum f r_ij,x J_i,y
    // Visits the doubles in a fixed order (B const or not): checkpoint packing.
    template <class B, class F>
    static void for_each_sum(B& b, F&& f) {
      for (auto* x : {&b.w, &b.mx, &b.my, &b.mxx, &b.myy, &b.mxy, &b.sx, &b.sy, &b.coll}) f(*x);
    }
  };
  double dy_from(double y, double h) const;  // y - h, nearest image on a periodic y
  double window_volume(int ih, int k) const;

  std::vector<double> heights_;
  double half_, dx_, every_, t0_, T_, Lx_, Ly_, depth_ = 1.0;
  int nx_;
  bool periodic_x_, periodic_y_;
  std::vector<Bin> b_;  // nh x nx
  std::int64_t n_samples_ = 0;
};

}  // namespace chute

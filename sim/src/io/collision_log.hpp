// The optional raw collision log, /log/collisions/{t,i,j,impulse,position}: one row per
// grain-grain collision after warm-up, streamed to HDF5 in chunks (no per-event allocation).
#pragma once
#include <cstdint>

#include "core/world.hpp"
#include "io/h5_writer.hpp"

namespace chute {

class CollisionLog : public EventSink {
 public:
  CollisionLog(H5Writer& w, int dim)
      : t_(w, "/log/collisions/t", 0, "sqrt(a/g)"),
        i_(w, "/log/collisions/i", 0, "1"),
        j_(w, "/log/collisions/j", 0, "1"),
        impulse_(w, "/log/collisions/impulse", 0, "M sqrt(g a)"),
        position_(w, "/log/collisions/position", dim, "a"),
        dim_(dim) {}

  void pair(const PairHit& h) override {
    const std::int64_t ii = h.i, jj = h.j;
    double contact[3];
    for (int a = 0; a < dim_; ++a) contact[a] = h.ri[a] + h.q[a] * h.Ri;
    t_.append(&h.t);
    i_.append(&ii);
    j_.append(&jj);
    impulse_.append(&h.impulse);
    position_.append(contact);
  }

  void finish() {
    t_.finish();
    i_.finish();
    j_.finish();
    impulse_.finish();
    position_.finish();
  }

 private:
  H5DoubleAppender t_;
  H5Int64Appender i_, j_;
  H5DoubleAppender impulse_, position_;
  int dim_;
};

}  // namespace chute

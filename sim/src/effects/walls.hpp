// Boundaries: a face is a plane x_axis = 0 or L_axis plus a response. reflecting: v_n -> -mu v_n;
// lossy: also v_y -> (1 - loss) v_y; sieve: reflect with probability p, else leave for the waiting
// line above the lid.
#pragma once
#include <array>

#include "effects/restitution.hpp"
#include "io/scene.hpp"

namespace chute {

struct Face {
  WallKind kind = WallKind::reflecting;
  int axis = 0, side = 0;  // side 0: plane at 0 (normal +axis); 1: plane at L (normal -axis)
  double loss = 0.0, p = 1.0, rest_speed = 0.0;
  double drop = 0.0;         // sieve: re-entry speed v_y -> -sqrt(v_y^2 + 2 g drop)
  double entry_depth = 0.0;  // sieve: re-entry layers reach this far below the lid
  Restitution law;           // normal restitution (elastic by default)
};

// Per-face tallies: momentum the face took (sum of m (v_before - v_after)), hits, rests.
struct FaceTally {
  std::array<double, 3> momentum{0.0, 0.0, 0.0};
  long long hits = 0, rests = 0, transmitted = 0;
};

inline Face make_face(const WallSpec& w, int axis, int side) {
  Face f;
  f.kind = w.kind;
  f.axis = axis;
  f.side = side;
  f.loss = w.kind == WallKind::lossy ? w.loss : 0.0;
  f.p = w.kind == WallKind::sieve ? w.p : 1.0;
  f.drop = w.kind == WallKind::sieve ? w.drop : 0.0;
  f.entry_depth = w.kind == WallKind::sieve ? w.entry_depth : 0.0;
  f.rest_speed = w.rest_speed;
  if (w.restitution) f.law = Restitution::from(*w.restitution);
  return f;
}

}  // namespace chute

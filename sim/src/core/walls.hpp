// Boundaries as a world describes them: a face is a plane x_axis = 0 or L_axis plus the kind of
// its response and the response's parameters. reflecting: v_n -> -mu v_n; lossy: also
// v_y -> (1 - loss) v_y; sieve: reflect with probability p, else re-enter below the lid by the
// face's Reentry rule (the responses: effects/responses.hpp, effects/sieve.hpp).
#pragma once
#include <array>
#include <string_view>
#include <vector>

#include "core/restitution.hpp"

namespace chute {

// periodic is an axis without faces; every other kind is a face response.
enum class WallKind { reflecting, lossy, periodic, sieve };
// The scene's name of each kind (`type = "..."`), indexed by WallKind.
inline const std::vector<std::string_view> wall_names{"reflecting", "lossy", "periodic", "sieve"};

// The sieve's re-entry rule (docs/model.md, "The sieve and re-entry"). line: every transmitted
// grain waits above the lid for a free spot of the entry band, so the sieve reflects a fraction p
// of arrivals; capped: a transmitted grain that finds no free spot at once is reflected instead,
// so the top caps the flux and the reflected fraction is p or more.
enum class Reentry { line, capped };
// The scene's name of each rule (`reentry = "..."`), indexed by Reentry.
inline const std::vector<std::string_view> reentry_names{"line", "capped"};

struct Face {
  WallKind kind = WallKind::reflecting;
  int axis = 0, side = 0;  // side 0: plane at 0 (normal +axis); 1: plane at L (normal -axis)
  double loss = 0.0, p = 1.0, rest_speed = 0.0;
  double drop = 0.0;                // sieve: re-entry speed v_y -> -sqrt(v_y^2 + 2 g drop)
  double entry_depth = 0.0;         // sieve: re-entry layers reach this far below the lid
  Reentry reentry = Reentry::line;  // sieve: what a grain whose entry is blocked does
  Restitution law;                  // normal restitution (elastic by default)
};

// Per-face tallies: momentum the face took (sum of m (v_before - v_after)), hits, rests.
struct FaceTally {
  std::array<double, 3> momentum{0.0, 0.0, 0.0};
  long long hits = 0, rests = 0, transmitted = 0;
};

}  // namespace chute

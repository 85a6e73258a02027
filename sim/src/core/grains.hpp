// How the grains of a run are drawn and placed from the seed (core/prepare.hpp): the scene's
// [grains] section as the engine's preparation takes it.
#pragma once
#include <cstdint>
#include <string>

namespace chute {

// Radii: uniform a(1 + delta u), u in [-1, 1]; one-sided a(1 - delta u), u in [0, 1];
// gaussian a(1 + delta z), z normal, redrawn outside |z| <= 3 or below r = 0.05 a.
enum class Polydispersity { uniform, one_sided, gaussian };
inline constexpr double gaussian_cut = 3.0;          // gaussian radii: |z| <= 3 std
inline constexpr double gaussian_min_radius = 0.05;  // gaussian radii: r >= 0.05 a

struct GrainsSpec {
  std::int64_t count = 0;
  double radius = 1.0;
  double polydispersity = 0.0;  // delta
  Polydispersity form = Polydispersity::uniform;
  std::string placement = "grow";  // "grow" (Lubachevsky-Stillinger) or "random"
  double temperature = 1.0;        // initial kT per grain (velocities from the seed)
  double growth_rate = 0.01;       // LS: d(radius scale)/dt during preparation
  bool operator==(const GrainsSpec&) const = default;
};

}  // namespace chute

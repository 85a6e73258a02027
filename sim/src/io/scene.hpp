// Scene: the resolved, validated description of one run (TOML in, this struct out).
// Contract: every field has its default here; parse_scene() refuses anything else (exit 2).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/grains.hpp"
#include "core/restitution.hpp"
#include "core/walls.hpp"

namespace chute {

// mu(v_n): elastic (1), constant (mu), or paper Eq. 2 (mu0, v0, exponent 0.7).
struct RestitutionSpec {
  LawKind law = LawKind::elastic;
  double mu = 1.0;                 // constant law
  double mu0 = 0.9;                // velocity-dependent law, Eq. 2
  double v0 = 1.4142135623730951;  // sqrt(2 g a)
  double exponent = 0.7;
  std::optional<double> tc;    // TC model (Luding & McNamara): off when absent
  double elastic_below = 0.0;  // elastic threshold velocity (0 = off)
  bool operator==(const RestitutionSpec&) const = default;
};

// One face (or both faces) of an axis. Normal component: restitution law (elastic if absent);
// lossy: tangential-vertical velocity scaled by (1 - loss); sieve: reflect with probability p.
struct WallSpec {
  WallKind kind = WallKind::reflecting;
  double loss = 0.1;                // lossy: fraction of v_y removed at each hit
  double p = 0.1;                   // sieve: reflection probability
  double drop = 0.0;                // sieve: a transmitted grain re-enters as if it had
                                    // fallen this far above the lid (a)
  double entry_depth = 0.0;         // sieve: re-entry spots reach this far below the lid (a)
  Reentry reentry = Reentry::line;  // sieve: a blocked entry waits (line) or reflects (capped)
  std::optional<RestitutionSpec> restitution;  // normal restitution; elastic when absent
  double rest_speed = 1e-9;                    // floor rest rule: below this outgoing speed, rest
  bool operator==(const WallSpec&) const = default;
};

struct ExplicitGrain {
  std::vector<double> position, velocity;
  double radius = 1.0;
  int line = 0;          // source line, for messages
  bool waiting = false;  // [state]: in the sieve's waiting line (at its entry spot)
};

struct RunSpec {
  double warmup = 0.0;
  double duration = 0.0;
  std::uint64_t seed = 1;
  double rebase_every = 100.0;      // clock rebase / full resync interval
  double shell = 0.4;               // neighbour box half-width, in units of a
  bool drift = true;                // neighbour boxes drift along y at the median fall speed
  double progress_every = 5.0;      // wall seconds between progress lines
  double overlap_tolerance = 1e-9;  // invariant check (units of a), exit 3 beyond it
  double stall_rate = 3e4;          // stall: events per grain per time unit, over
  double stall_window = 60.0;       // this many wall-clock seconds: exit 3
  bool operator==(const RunSpec&) const = default;
};

// [observe.profiles]: slabs of height dy along y, sampled every `every` after warm-up; with
// block > 0 also phi and v_y per time block of that length (0: none).
struct ProfilesSpec {
  double dy = 2.0;
  double every = 0.1;
  double block = 0.0;
  bool operator==(const ProfilesSpec&) const = default;
};

// [observe.width]: bins of width dx along x in windows [h - half_height, h + half_height].
struct WidthSpec {
  std::vector<double> heights;
  double half_height = 2.0;
  double dx = 1.0;
  double every = 0.1;
  bool operator==(const WidthSpec&) const = default;
};

// A region of the chute: x in [x[0], x[1]], y in [y[0], y[1]], all z.
// Names of the datasets beside the region groups in /observers/collision_times: no region may
// take one (the scene reader refuses it; the observer writes them).
inline constexpr std::array<std::string_view, 11> reserved_region_names{
    "tau_log_edges",   "tau_lin_edges",   "distance_edges",  "impulse_edges",
    "block_edges",     "cutoffs",         "tau_log_centres", "distance_centres",
    "tau_lin_centres", "impulse_centres", "block_centres"};

struct RegionSpec {
  std::string name;
  std::vector<double> x, y;
  bool operator==(const RegionSpec&) const = default;
};

// [observe.collision_times]: per-grain intervals between collisions, impulses, (tau, |J|) pairs.
struct CollisionTimesSpec {
  std::vector<RegionSpec> regions;
  double tau_min = 1e-8, tau_max = 1e4;  // log bins
  int per_decade = 20;
  double linear_max = 20.0;  // linear bins on [0, linear_max]
  int linear_bins = 200;
  double impulse_min = 1e-8, impulse_max = 1e2;
  int blocks = 10;              // histograms kept per block of time
  std::vector<double> cutoffs;  // reading B: intervals between collisions above J_c
  bool operator==(const CollisionTimesSpec&) const = default;
};

// [observe.snapshots]: positions, radii and velocities at these times (with an XDMF sidecar).
struct SnapshotsSpec {
  std::vector<double> times;  // absolute times in (warmup, warmup + duration]
  bool operator==(const SnapshotsSpec&) const = default;
};

struct ObserveSpec {
  std::optional<ProfilesSpec> profiles;
  std::optional<WidthSpec> width;
  std::optional<CollisionTimesSpec> collision_times;
  std::optional<SnapshotsSpec> snapshots;
  bool operator==(const ObserveSpec&) const = default;
};

struct OutputSpec {
  bool collision_log = false;
  bool operator==(const OutputSpec&) const = default;
};

struct Scene {
  std::string file;  // path it came from
  std::string name;  // file stem
  int dimension = 3;
  std::vector<double> box;  // size per axis, D entries
  double g = 0.0;           // gravity along -y; 0 = absent section
  bool has_gravity = false;
  // The rest rule of grains on grains (docs/model.md): a grain whose speed after a bounce off a
  // sleeping grain below it (or the floor) is at most sleep_speed sleeps; an approach faster than
  // wake_speed wakes a sleeper and the sleepers it holds up. sleep_speed = 0: no rule.
  double sleep_speed = 1e-2;
  double wake_speed = 0.2;
  RestitutionSpec restitution;
  // faces: [axis][0 = low, 1 = high]; axis 0 = x, 1 = y, 2 = z
  std::array<std::array<WallSpec, 2>, 3> walls{};
  std::optional<GrainsSpec> grains;
  std::vector<ExplicitGrain> grain_list;  // [[grain]] tables, or the grains of [state] file
  std::string state_file;                 // [state] file: /state of an earlier output (empty: none)
  RunSpec run;
  OutputSpec output;
  ObserveSpec observe;
  std::optional<double> checkpoint_every;
  std::string resolved_toml;  // the resolved scene, re-emitted for HDF5 and `check`
};

// Parse and validate; `sets` are "key.path=value" overrides applied before validation.
// Errors throw InputError; a --set value is reported with "--set" in place of FILE:LINE.
Scene parse_scene(const std::string& path, const std::vector<std::string>& sets = {});

// The scene as TOML with every default explicit; parse_scene() of it gives the same Scene
// (x and z walls are written from their low face; seed must stay below 2^63).
std::string to_toml(const Scene& scene);

// Largest radius the [grains] distribution draws: a(1 + delta), a, a(1 + 3 delta).
double largest_radius(const GrainsSpec& grains);

// Smallest radius it draws: a(1 - delta), a(1 - delta), a max(0.05, 1 - 3 delta).
double smallest_radius(const GrainsSpec& grains);

// Mean of r^D over the [grains] radius distribution (the packing check's grain volume).
double mean_radius_power(const GrainsSpec& grains, int dimension);

}  // namespace chute

// parse_scene: a TOML scene file plus --set overrides in, a validated Scene out
// (scenes/REFERENCE.md). Contract: absent sections keep the defaults of scene.hpp; anything
// unknown, unused or impossible throws.
#include "io/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/scene_reader.hpp"

namespace chute {
using namespace scene_io;

namespace {

std::string read_text(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (std::filesystem::is_directory(path, ec) || !in)
    throw InputError(path + ": cannot read scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read scene file");
  return text.str();
}

// mu(v_n) of [restitution] or of a wall's `restitution = { ... }` (which has no tc).
RestitutionSpec read_law(SceneReader r, bool with_tc) {
  RestitutionSpec law;
  law.law = static_cast<LawKind>(r.choice("law", 0, law_names));
  if (law.law == LawKind::constant) law.mu = r.number("mu", law.mu, unit);
  if (law.law == LawKind::velocity_dependent) {
    law.mu0 = r.number("mu0", law.mu0, unit);
    law.v0 = r.number("v0", law.v0, positive);
    law.exponent = r.number("exponent", law.exponent, positive);
  }
  if (!with_tc && r.has("tc")) r.fail("tc", "the TC model is set in [restitution] only");
  if (law.law != LawKind::elastic) {
    law.elastic_below = r.number("elastic_below", law.elastic_below, non_negative);
    if (with_tc) law.tc = r.optional_number("tc", non_negative);
  }
  r.finish({"mu", "mu0", "v0", "exponent", "tc", "elastic_below"},
           "with law = " + quoted(law_names[static_cast<int>(law.law)]));
  return law;
}

// One wall table; `face` is x, y, z (both faces) or bottom, top (one y face).
WallSpec read_wall(SceneReader r, std::string_view face) {
  WallSpec wall;
  wall.kind = static_cast<WallKind>(r.choice("type", 0, wall_names));
  const bool one_face = face == "bottom" || face == "top";
  if (wall.kind == WallKind::sieve && face != "bottom")
    r.fail("type", "sieve is allowed only on [walls.bottom]");
  if (wall.kind == WallKind::periodic && one_face)
    r.fail("type", "periodic needs both faces of the axis: use [walls.y]");
  if (wall.kind == WallKind::lossy && (one_face || face == "y"))
    r.fail("type",
           "lossy is allowed only on side faces ([walls.x], [walls.z]): it removes v_y, "
           "the velocity along a y face's normal");
  if (wall.kind == WallKind::lossy) wall.loss = r.number("loss", wall.loss, unit);
  if (wall.kind == WallKind::sieve) {
    wall.p = r.number("p", wall.p, unit);
    wall.drop = r.number("drop", wall.drop, non_negative);
    wall.entry_depth = r.number("entry_depth", wall.entry_depth, non_negative);
    wall.reentry = static_cast<Reentry>(r.choice("reentry", 0, reentry_names));
  }
  if (wall.kind != WallKind::periodic) {
    if (auto law = r.table("restitution")) wall.restitution = read_law(*law, false);
    wall.rest_speed = r.number("rest_speed", wall.rest_speed, non_negative);
  }
  r.finish({"loss", "p", "drop", "entry_depth", "reentry", "restitution", "rest_speed"},
           "with type = " + quoted(wall_names[static_cast<int>(wall.kind)]));
  return wall;
}

void read_walls(SceneReader& top, Scene& s) {
  auto walls = top.table("walls");
  if (!walls) return;
  if (s.dimension == 2 && walls->has("z")) walls->fail("z", "dimension = 2 has no z axis");
  if (walls->has("y") && (walls->has("bottom") || walls->has("top")))
    walls->fail("y", "give [walls.y] or [walls.bottom]/[walls.top], not both");
  const std::array<std::string_view, 3> axes{"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis)
    if (auto t = walls->table(axes[axis]))
      s.walls[axis][0] = s.walls[axis][1] = read_wall(*t, axes[axis]);
  if (auto t = walls->table("bottom")) s.walls[1][0] = read_wall(*t, "bottom");
  if (auto t = walls->table("top")) s.walls[1][1] = read_wall(*t, "top");
  walls->finish();
}

void read_run(SceneReader& top, RunSpec& run) {
  auto r = top.table("run");
  if (!r) return;
  run.warmup = r->number("warmup", run.warmup, non_negative);
  run.duration = r->number("duration", run.duration, non_negative);
  run.seed = static_cast<std::uint64_t>(r->integer("seed", static_cast<std::int64_t>(run.seed), 0,
                                                   std::numeric_limits<std::int64_t>::max()));
  run.rebase_every = r->number("rebase_every", run.rebase_every, positive);
  run.shell = r->number("shell", run.shell, positive);
  run.drift = r->boolean("drift", run.drift);
  run.progress_every = r->number("progress_every", run.progress_every, positive);
  run.overlap_tolerance = r->number("overlap_tolerance", run.overlap_tolerance, positive);
  run.stall_rate = r->number("stall_rate", run.stall_rate, positive);
  run.stall_window = r->number("stall_window", run.stall_window, positive);
  r->finish();
}

// Minimum images stay unique: a periodic axis spans at least twice the neighbour range
// 2 r_max + 2 h (h = shell a, the cube half-width), L >= 2 (2 r_max + 2 h).
void check_periodic_axes(const SceneReader& top, const Scene& s) {
  double r_max = s.grains ? largest_radius(*s.grains) : 0.0;
  for (const auto& g : s.grain_list) r_max = std::max(r_max, g.radius);
  const double h = s.run.shell * (s.grains ? s.grains->radius : 1.0);
  const double least = 2.0 * (2.0 * r_max + 2.0 * h);
  for (int k = 0; k < s.dimension; ++k)
    if (s.walls[k][0].kind == WallKind::periodic && s.box[k] < least)
      fail_at(top.raw().at_path("box.size").node(), top.file(), "box.size",
              std::string("periodic axis ") + "xyz"[k] + " is " + format_plain(s.box[k]) +
                  ", shorter than twice the neighbour range 2 (2 r_max + 2 shell) = " +
                  format_brief(least) + ": widen the box or lower run.shell");
}

// Bounds of what the engine represents (scenes/REFERENCE.md "Bounds"): lengths resolved by
// doubles, an int-indexed neighbour grid, absolute times and the rebase interval.
constexpr double min_radius = 1e-6, max_radius = 1e6;  // a
constexpr double box_in_radii = 1e6;                   // box edge / smallest radius
constexpr double max_cells = 268435456.0;              // 2^28 neighbour-grid cells
constexpr double max_time = 1e9;                       // sqrt(a/g), warmup + duration
constexpr double min_rebase_every = 1e-2;              // sqrt(a/g)
constexpr double max_speed = 1e2;                      // sqrt(g a): speed scales of a scene
constexpr double min_shell = 1e-3, max_shell = 1.0;    // a, run.shell
constexpr double round_off = 0x1p-52;                  // relative spacing of doubles

// The key to blame for a grain radius out of bounds: grains.radius, state.file or the radius of
// the [[grain]] table k.
void fail_radius(const SceneReader& top, const Scene& s, std::size_t k,
                 const std::string& message) {
  const toml::table& root = top.raw();
  if (s.grains) {
    const toml::node* radius = root.at_path("grains.radius").node();
    fail_at(radius ? radius : root.get("grains"), top.file(), "grains.radius", message);
  }
  if (!s.state_file.empty())
    fail_at(root.at_path("state.file").node(), top.file(), "state.file", message);
  const std::string key = "grain[" + std::to_string(k) + "].radius";
  fail_at(root.at_path(key).node(), top.file(), key, message);
}

// Speeds stay below max_speed, ten times the fastest of the paper's scenes: the initial thermal
// speed sqrt(kT / m) of the lightest grain (m = (r/a)^D), the speed of a fall through the box
// and the sieve's drop, and given velocities. A grain at speed v between faces 1e-3 a apart (the
// least gap [grains] allows) hits them v / 1e-3 times a time unit, a hundredth of the 1e7 the
// engine calls a collapse.
void check_speeds(const SceneReader& top, const Scene& s, double lightest_radius) {
  const toml::table& root = top.raw();
  const std::string why =
      " (sqrt(g a)): faster grains make more events than a run can tell from an inelastic "
      "collapse";
  if (s.grains) {
    const double v = std::sqrt(s.grains->temperature / std::pow(lightest_radius, s.dimension));
    if (v > max_speed) {
      const toml::node* t = root.at_path("grains.temperature").node();
      fail_at(t ? t : root.at_path("grains.radius").node(), top.file(),
              t ? "grains.temperature" : "grains.radius",
              "the thermal speed sqrt(kT / m) of the lightest grain is " + format_brief(v) +
                  ", above 100" + why);
    }
  }
  const double fall = std::sqrt(2.0 * s.g * (s.box[1] + s.walls[1][0].drop));
  if (s.has_gravity && fall > max_speed) {
    const bool drop =
        s.walls[1][0].kind == WallKind::sieve && 2.0 * s.g * s.box[1] <= max_speed * max_speed;
    const std::string key = drop ? "walls.bottom.drop" : "gravity.g";
    fail_at(root.at_path(key).node(), top.file(), key,
            "a fall through the box (and the sieve's drop) reaches sqrt(2 g (L_y + drop)) = " +
                format_brief(fall) + ", above 100" + why);
  }
  for (std::size_t k = 0; k < s.grain_list.size(); ++k) {
    double v2 = 0.0;
    for (double v : s.grain_list[k].velocity) v2 += v * v;
    if (!(std::sqrt(v2) <= max_speed)) {
      const std::string message = "the speed of grain " + std::to_string(k) + " is " +
                                  format_brief(std::sqrt(v2)) + ", above 100" + why;
      if (!s.state_file.empty())
        fail_at(root.at_path("state.file").node(), top.file(), "state.file", message);
      const std::string key = "grain[" + std::to_string(k) + "].velocity";
      fail_at(root.at_path(key).node(), top.file(), key, message);
    }
  }
}

void check_bounds(const SceneReader& top, const Scene& s) {
  const toml::table& root = top.raw();
  const auto fail_box = [&](const std::string& message) {
    fail_at(root.at_path("box.size").node(), top.file(), "box.size", message);
  };
  double r_min = s.grains ? smallest_radius(*s.grains) : inf;
  double r_max = s.grains ? largest_radius(*s.grains) : 0.0;
  std::size_t k_min = 0, k_max = 0;
  for (std::size_t k = 0; k < s.grain_list.size(); ++k) {
    const double r = s.grain_list[k].radius;
    if (r < r_min) r_min = r, k_min = k;
    if (r > r_max) r_max = r, k_max = k;
  }
  const std::string range =
      "grain radii must lie in [1e-06, 1e+06] (lengths are counted in "
      "grain radii), got ";
  if (r_min < min_radius) fail_radius(top, s, k_min, range + format_plain(r_min));
  if (r_max > max_radius) fail_radius(top, s, k_max, range + format_plain(r_max));
  const double L = *std::max_element(s.box.begin(), s.box.end());
  if (L > box_in_radii * r_min)
    fail_box("the box edge " + format_plain(L) +
             " spans more than 1e6 of the smallest grain radius " + format_plain(r_min) +
             ": contacts would be resolved to worse than 1e-10 of a radius");
  const double a = s.grains ? s.grains->radius : 1.0;
  if (L * round_off > s.run.overlap_tolerance * a)
    fail_box("positions up to " + format_plain(L) + " are rounded to " +
             format_brief(L * round_off / a) +
             " a, more than run.overlap_tolerance = " + format_plain(s.run.overlap_tolerance) +
             ": round-off alone would stop the run; shrink the box or raise the tolerance");
  if (s.run.shell < min_shell)
    fail_at(root.at_path("run.shell").node(), top.file(), "run.shell",
            "must be >= 0.001, got " + format_plain(s.run.shell) +
                ": a grain leaves its neighbour box every shell / v, and at speeds up to 100 a "
                "smaller shell makes more such events than a run can tell from an inelastic "
                "collapse");
  if (s.run.shell > max_shell)
    fail_at(root.at_path("run.shell").node(), top.file(), "run.shell",
            "must be <= 1, got " + format_plain(s.run.shell) +
                ": a neighbour box of a packed pile would hold more grains than a neighbour list "
                "has room for (32 in 2D, 64 in 3D)");
  const double cell = 2.0 * r_max + 2.0 * s.run.shell * a;
  double cells = 1.0;
  for (double edge : s.box) cells *= std::max(1.0, std::floor(edge / cell));
  if (cells > max_cells)
    fail_box("the neighbour grid (cells of 2 r_max + 2 shell = " + format_brief(cell) +
             ") would have " + format_brief(cells) +
             " cells, more than 2^28 (1 GiB of cell heads): shrink the box or raise run.shell");
  check_speeds(top, s, r_min / a);
  const double end = s.run.warmup + s.run.duration;
  if (end > max_time) {
    const std::string key = root.at_path("run.duration") ? "run.duration" : "run.warmup";
    fail_at(root.at_path(key).node(), top.file(), key,
            "warmup + duration = " + format_plain(end) +
                " is beyond 1e9: absolute times would be resolved to worse than 1e-7");
  }
  if (s.run.rebase_every < min_rebase_every)
    fail_at(root.at_path("run.rebase_every").node(), top.file(), "run.rebase_every",
            "must be >= 0.01, got " + format_plain(s.run.rebase_every) +
                ": each rebase predicts every grain's events again; more than 100 rebases per "
                "time unit would cost more than the events of a flowing chute (about 100 per "
                "grain per time unit)");
}

void read_sections(SceneReader& top, Scene& s) {
  s.dimension = static_cast<int>(top.required_integer("dimension", 2, 3));
  auto box = top.table("box");
  if (!box) top.fail("box", "required section [box] is missing");
  s.box = box->numbers("size", static_cast<std::size_t>(s.dimension), positive);
  box->finish();
  if (auto gravity = top.table("gravity")) {
    s.has_gravity = true;
    s.g = gravity->required_number("g", non_negative);
    s.sleep_speed = gravity->number("sleep_speed", s.sleep_speed, non_negative);
    s.wake_speed = gravity->number("wake_speed", s.wake_speed, non_negative);
    if (s.wake_speed < s.sleep_speed)
      gravity->fail("wake_speed", "must be at least sleep_speed (" + format_plain(s.sleep_speed) +
                                      "): a grain must not wake at the speed it falls asleep at");
    gravity->finish();
  }
  if (auto law = top.table("restitution")) s.restitution = read_law(*law, true);
  read_walls(top, s);
  read_grains(top, s);  // after the walls: a state's grains may cross periodic faces
  read_run(top, s.run);
  check_periodic_axes(top, s);
  check_bounds(top, s);
  read_observe(top, s);
  if (auto output = top.table("output")) {
    s.output.collision_log = output->boolean("collision_log", s.output.collision_log);
    output->finish();
  }
  if (auto checkpoint = top.table("checkpoint")) {
    s.checkpoint_every = checkpoint->required_number("every", positive);
    checkpoint->finish();
  }
  top.finish();
}

}  // namespace

Scene parse_scene(const std::string& path, const std::vector<std::string>& sets) {
  const std::string text = read_text(path);
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) +
                     ": syntax error: " + std::string(e.description()));
  }
  for (const auto& set : sets) apply_set(root, set);
  Scene s;
  s.file = path;
  s.name = std::filesystem::path(path).stem().string();
  SceneReader top(root, "", path);
  read_sections(top, s);
  s.resolved_toml = to_toml(s);
  return s;
}

}  // namespace chute

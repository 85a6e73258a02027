// Grains of a scene: [grains] (a radius distribution to draw), [[grain]] tables (given one by one)
// or [state] file (the final /state of an earlier output: a warm state to start from).
// Contract: [grains] packs at most 0.74 (3D) / 0.90 (2D) of the box; explicit grains lie inside it,
// apart; the grains of a state file may overlap or poke out by round-off, at most state_slack a.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "io/h5_reader.hpp"
#include "io/scene_reader.hpp"

namespace chute {
using namespace scene_io;

double largest_radius(const GrainsSpec& g) {
  switch (g.form) {
    case Polydispersity::uniform:
      return g.radius * (1.0 + g.polydispersity);
    case Polydispersity::one_sided:
      return g.radius;
    case Polydispersity::gaussian:
      return g.radius * (1.0 + gaussian_cut * g.polydispersity);
  }
  return g.radius;
}

double smallest_radius(const GrainsSpec& g) {
  switch (g.form) {
    case Polydispersity::uniform:
    case Polydispersity::one_sided:
      return g.radius * (1.0 - g.polydispersity);
    case Polydispersity::gaussian:
      return g.radius * std::max(gaussian_min_radius, 1.0 - gaussian_cut * g.polydispersity);
  }
  return g.radius;
}

// Simpson's rule over the distribution's unit variable: exact for uniform and one-sided
// (r^D is a polynomial of degree D <= 3 there), converged to ~1e-12 for the truncated gaussian.
double mean_radius_power(const GrainsSpec& g, int dimension) {
  const double delta = g.polydispersity;
  double lo = -1.0, hi = 1.0, sign = 1.0;
  if (g.form == Polydispersity::one_sided) lo = 0.0, sign = -1.0;
  if (g.form == Polydispersity::gaussian) {
    hi = gaussian_cut;
    lo = delta > 0 ? std::max(-gaussian_cut, (gaussian_min_radius - 1.0) / delta) : -gaussian_cut;
  }
  const int n = 2000;
  double moment = 0.0, mass = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double u = lo + (hi - lo) * k / n;
    const double simpson = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const double weight =
        simpson * (g.form == Polydispersity::gaussian ? std::exp(-0.5 * u * u) : 1.0);
    moment += weight * std::pow(1.0 + sign * delta * u, dimension);
    mass += weight;
  }
  return std::pow(g.radius, dimension) * moment / mass;
}

namespace {

constexpr std::int64_t max_count = 50'000'000;  // below 2^26, the ids a neighbour list holds
constexpr Range growth_rates{1e-3, 1.0};        // 1 / sqrt(a/g)
constexpr double min_gap = 1e-3;                // a: room between a grain and two opposite faces
// [state] is read before [run], so the slack is the default run.overlap_tolerance (in a)
const double state_slack = RunSpec{}.overlap_tolerance;
const char* const axis_names[] = {"x", "y", "z"};

void read_distribution(SceneReader r, const SceneReader& top, Scene& s) {
  GrainsSpec g;
  g.count = r.required_integer("count", 1, max_count);
  g.radius = r.number("radius", g.radius, positive);
  g.polydispersity = r.number("polydispersity", g.polydispersity, Range{0.0, 1.0, false, true});
  g.form = static_cast<Polydispersity>(r.choice("form", 0, form_names));
  g.placement = std::string(placement_names[r.choice("placement", 0, placement_names)]);
  g.temperature = r.number("temperature", g.temperature, positive);
  g.growth_rate = r.number("growth_rate", g.growth_rate, positive);
  if (!growth_rates.contains(g.growth_rate))
    r.fail("growth_rate", growth_rates.text() + ", got " + format_plain(g.growth_rate) +
                              ": the growth takes up to 0.7 / growth_rate time units, and grains "
                              "growing faster than about their thermal speed jam");
  r.finish();
  const int D = s.dimension;
  const double diameter = 2.0 * largest_radius(g);
  for (int k = 0; k < D; ++k)
    if (s.box[k] < diameter + min_gap * g.radius)
      fail_at(
          top.raw().at_path("box.size").node(), top.file(), "box.size",
          std::string("axis ") + axis_names[k] + " is " + format_plain(s.box[k]) +
              ", smaller than the largest grain diameter " + format_plain(diameter) +
              " plus a gap of 0.001 a (a grain touching both faces would hit them without end)");
  const double volume = std::accumulate(s.box.begin(), s.box.end(), 1.0, std::multiplies<>());
  const double grain = (D == 3 ? 4.0 / 3.0 : 1.0) * std::numbers::pi * mean_radius_power(g, D);
  const double fraction = static_cast<double>(g.count) * grain / volume;
  const double limit = D == 3 ? 0.74 : 0.90;
  if (fraction > limit)
    r.fail("count", std::to_string(g.count) + " grains would fill a packing fraction " +
                        format_brief(fraction) + " of the box; at most " + format_brief(limit) +
                        " fit");
  s.grains = g;
}

// The pair (a, b), a < b in file order, with the smallest b whose disks or spheres overlap by
// more than `slack`.
std::optional<std::pair<std::size_t, std::size_t>> first_overlap(
    const std::vector<ExplicitGrain>& gs, double slack = 0.0) {
  std::vector<std::size_t> order(gs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](auto i, auto j) { return gs[i].position[0] < gs[j].position[0]; });
  double r_max = 0.0;
  for (const auto& g : gs) r_max = std::max(r_max, g.radius);
  std::optional<std::pair<std::size_t, std::size_t>> best;
  for (std::size_t p = 0; p < order.size(); ++p) {
    const auto& gi = gs[order[p]];
    for (std::size_t q = p + 1; q < order.size(); ++q) {
      const auto& gj = gs[order[q]];
      if (gj.position[0] - gi.position[0] >= gi.radius + r_max) break;
      double d2 = 0.0;
      for (std::size_t k = 0; k < gi.position.size(); ++k)
        d2 += (gi.position[k] - gj.position[k]) * (gi.position[k] - gj.position[k]);
      const double contact = gi.radius + gj.radius - slack;
      if (d2 >= contact * contact) continue;
      const auto pair = std::minmax(order[p], order[q]);
      if (!best ||
          std::make_pair(pair.second, pair.first) < std::make_pair(best->second, best->first))
        best = pair;
    }
  }
  return best;
}

void read_list(SceneReader& top, Scene& s) {
  const toml::node* list = top.node("grain");
  const toml::array* grains = list->as_array();
  if (!grains || !grains->is_array_of_tables())
    top.fail("grain", "must be an array of tables ([[grain]]), got " + show(*list));
  const auto D = static_cast<std::size_t>(s.dimension);
  for (std::size_t i = 0; i < grains->size(); ++i) {
    const toml::table& t = *grains->get(i)->as_table();
    SceneReader r(t, "grain[" + std::to_string(i) + "]", top.file());
    ExplicitGrain g;
    g.position = r.numbers("position", D, any);
    g.velocity = r.numbers("velocity", D, any, std::vector<double>(D, 0.0));
    g.radius = r.number("radius", g.radius, positive);
    g.line = static_cast<int>(t.source().begin.line);
    r.finish();
    for (std::size_t k = 0; k < D; ++k)
      if (g.position[k] < g.radius || g.position[k] > s.box[k] - g.radius)
        r.fail("position", "grain of radius " + format_plain(g.radius) + " at " + axis_names[k] +
                               " = " + format_plain(g.position[k]) + " pokes out of the box [0, " +
                               format_plain(s.box[k]) + "]");
    s.grain_list.push_back(std::move(g));
  }
  if (auto pair = first_overlap(s.grain_list)) {
    const auto [a, b] = *pair;
    const toml::table& t = *grains->get(b)->as_table();
    fail_at(t.get("position"), top.file(), "grain[" + std::to_string(b) + "].position",
            "overlaps grain[" + std::to_string(a) + "] (line " +
                std::to_string(s.grain_list[a].line) + ")");
  }
}

// [state] file = "OUT.h5": the grains of /state/{position,velocity,radius} of a chute output of
// the same dimension, as explicit grains; the path is relative to the working directory.
void read_state(SceneReader r, Scene& s) {
  s.state_file = r.required_string("file");
  r.finish();
  const auto D = static_cast<std::size_t>(s.dimension);
  std::vector<double> position, velocity, radius;
  std::vector<std::int64_t> waiting;  // absent in outputs without a sieve's waiting line
  std::vector<hsize_t> dims, vdims;
  std::int64_t dimension = 0;
  try {
    const H5Reader h5(s.state_file);
    dimension = h5.attr_int64("/", "dimension");
    position = h5.doubles("/state/position", &dims);
    velocity = h5.doubles("/state/velocity", &vdims);
    radius = h5.doubles("/state/radius");
    if (h5.has_object("/state/waiting")) waiting = h5.int64s("/state/waiting");
  } catch (const InputError& e) {
    r.fail("file", std::string("cannot read the state: ") + e.what());
  }
  if (dimension != s.dimension)
    r.fail("file", s.state_file + " holds a " + std::to_string(dimension) +
                       "D state, the scene is " + std::to_string(s.dimension) + "D");
  const std::size_t n = radius.size();
  if (n == 0 || dims != std::vector<hsize_t>{n, D} || vdims != dims ||
      (!waiting.empty() && waiting.size() != n))
    r.fail("file", s.state_file + ": /state/position, velocity and radius disagree in shape");
  for (std::size_t i = 0; i < n; ++i) {
    ExplicitGrain g;
    g.position.assign(position.begin() + i * D, position.begin() + (i + 1) * D);
    g.velocity.assign(velocity.begin() + i * D, velocity.begin() + (i + 1) * D);
    g.radius = radius[i];
    g.waiting = !waiting.empty() && waiting[i] != 0;
    for (std::size_t k = 0; k < D; ++k) {
      const double inset = s.walls[k][0].kind == WallKind::periodic ? 0.0 : g.radius;
      if (!(g.radius > 0) || !(g.position[k] >= inset - state_slack) ||
          !(g.position[k] <= s.box[k] - inset + state_slack))
        r.fail("file", s.state_file + ": grain " + std::to_string(i) + " of radius " +
                           format_plain(g.radius) + " at " + axis_names[k] + " = " +
                           format_plain(g.position[k]) + " is outside the box [0, " +
                           format_plain(s.box[k]) + "]");
    }
    s.grain_list.push_back(std::move(g));
  }
  std::vector<ExplicitGrain> in_box;  // waiting grains sit at their entry spot, out of the box
  for (const ExplicitGrain& g : s.grain_list)
    if (!g.waiting) in_box.push_back(g);
  if (auto pair = first_overlap(in_box, state_slack))
    r.fail("file", s.state_file + ": grains " + std::to_string(pair->first) + " and " +
                       std::to_string(pair->second) + " overlap");
}

}  // namespace

void scene_io::read_grains(SceneReader& top, Scene& s) {
  const int given = top.has("grains") + top.has("grain") + top.has("state");
  if (given > 1)  // refused at the later of the two forms in this order
    top.fail(top.has("state") ? "state" : "grain",
             "give one of [grains], [[grain]] tables and [state], not several");
  if (given == 0)
    top.fail("grains", "no grains: give a [grains] section, [[grain]] tables or a [state] file");
  if (top.has("grains"))
    read_distribution(*top.table("grains"), top, s);
  else if (top.has("state"))
    read_state(*top.table("state"), s);
  else
    read_list(top, s);
}

}  // namespace chute

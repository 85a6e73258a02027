// [observe.*]: the observers a scene names (profiles, width, collision_times, snapshots).
// Contract: read after [box] and [run]; values are checked against the box and the measured window.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "io/scene_reader.hpp"

namespace chute {
using namespace scene_io;

namespace {

const std::vector<std::string_view> observer_names{"profiles", "width", "collision_times",
                                                   "snapshots"};

[[noreturn]] void fail_entry(const SceneReader& r, std::string_view key, std::size_t k,
                             const std::string& message) {
  const toml::node* entry = r.raw().get(key)->as_array()->get(k);
  fail_at(entry, r.file(), r.path(key), "entry " + std::to_string(k) + " " + message);
}

// Refuses lo >= hi; blames the upper key, or the lower one when the upper is a default.
void ordered(const SceneReader& r, std::string_view lo_key, double lo, std::string_view hi_key,
             double hi) {
  if (lo < hi) return;
  if (r.has(hi_key))
    r.fail(hi_key, "must be > " + std::string(lo_key) + " = " + format_plain(lo) + ", got " +
                       format_plain(hi));
  r.fail(lo_key, "must be < " + std::string(hi_key) + " = " + format_plain(hi) +
                     " (its default), got " + format_plain(lo));
}

// Bounds of an observer's work and memory: samples of every grain, and histogram bins.
constexpr double min_every = 1e-2;          // sqrt(a/g): at most 100 samples per time unit
constexpr double max_bins = 1e6;            // slabs or width bins of one observer
constexpr double max_counts = 134217728.0;  // 2^27 collision-time counts (1 GiB)

// Refuses an `every` below min_every.
void sampled(const SceneReader& r, double every) {
  if (every < min_every)
    r.fail("every", "must be >= 0.01, got " + format_plain(every) +
                        ": each sample brings every grain to its time; more than 100 samples per "
                        "time unit would cost more than the events of a flowing chute");
}

// Refuses more than max_bins bins, blaming `key`.
void binned(const SceneReader& r, std::string_view key, double bins) {
  if (bins > max_bins)
    r.fail(key, format_brief(bins) + " bins, more than 1e6 (each kept per sample)");
}

ProfilesSpec read_profiles(SceneReader r, const Scene& s) {
  ProfilesSpec p;
  p.dy = r.number("dy", p.dy, positive);
  p.every = r.number("every", p.every, positive);
  binned(r, "dy", std::ceil(s.box[1] / p.dy));
  sampled(r, p.every);
  p.block = r.number("block", p.block, non_negative);
  if (p.block > 0.0) {
    if (p.block < p.every)
      r.fail("block", "must be 0 or >= every = " + format_plain(p.every) + ", got " +
                          format_plain(p.block) + ": a shorter block holds no sample");
    binned(r, "block", std::ceil(s.run.duration / p.block - 1e-9) * std::ceil(s.box[1] / p.dy));
  }
  r.finish();
  return p;
}

WidthSpec read_width(SceneReader r, const Scene& s) {
  WidthSpec w;
  w.heights = r.list("heights", Range{0.0, s.box[1]});
  w.half_height = r.number("half_height", w.half_height, positive);
  w.dx = r.number("dx", w.dx, positive);
  w.every = r.number("every", w.every, positive);
  binned(r, "dx", std::ceil(s.box[0] / w.dx) * static_cast<double>(w.heights.size()));
  sampled(r, w.every);
  r.finish();
  return w;
}

std::vector<double> interval(SceneReader& r, std::string_view key, double length) {
  std::vector<double> v = r.numbers(key, 2, Range{0.0, length});
  if (!(v[0] < v[1]))
    r.fail(key, "must be [lo, hi] with lo < hi, got [" + format_plain(v[0]) + ", " +
                    format_plain(v[1]) + "]");
  return v;
}

bool plain_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::vector<RegionSpec> read_regions(SceneReader& c, const Scene& s) {
  const std::string table = "[[" + c.path("region") + "]]";
  const toml::node* list = c.node("region");
  if (!list) c.fail("region", "required: at least one " + table + " table");
  const toml::array* regions = list->as_array();
  if (!regions || regions->empty() || !regions->is_array_of_tables())
    c.fail("region", "must be one or more " + table + " tables, got " + show(*list));
  std::vector<RegionSpec> out;
  std::map<std::string, std::size_t> seen;
  for (std::size_t k = 0; k < regions->size(); ++k) {
    SceneReader r(*regions->get(k)->as_table(), c.path("region") + "[" + std::to_string(k) + "]",
                  c.file());
    RegionSpec g;
    g.name = r.required_string("name");
    if (!plain_name(g.name))
      r.fail("name", "must be letters, digits and _ only, got " + quoted(g.name));
    if (std::find(reserved_region_names.begin(), reserved_region_names.end(), g.name) !=
        reserved_region_names.end())
      r.fail("name", quoted(g.name) + " is reserved (a dataset of /observers/collision_times)");
    if (auto [it, fresh] = seen.emplace(g.name, k); !fresh)
      r.fail("name",
             quoted(g.name) + " is already the name of region[" + std::to_string(it->second) + "]");
    g.x = interval(r, "x", s.box[0]);
    g.y = interval(r, "y", s.box[1]);
    r.finish();
    out.push_back(std::move(g));
  }
  return out;
}

CollisionTimesSpec read_collision_times(SceneReader r, const Scene& s) {
  CollisionTimesSpec c;
  c.tau_min = r.number("tau_min", c.tau_min, positive);
  c.tau_max = r.number("tau_max", c.tau_max, positive);
  ordered(r, "tau_min", c.tau_min, "tau_max", c.tau_max);
  c.per_decade = static_cast<int>(r.integer("per_decade", c.per_decade, 1, 1000));
  c.linear_max = r.number("linear_max", c.linear_max, positive);
  c.linear_bins = static_cast<int>(r.integer("linear_bins", c.linear_bins, 1, 1'000'000));
  c.impulse_min = r.number("impulse_min", c.impulse_min, positive);
  c.impulse_max = r.number("impulse_max", c.impulse_max, positive);
  ordered(r, "impulse_min", c.impulse_min, "impulse_max", c.impulse_max);
  c.blocks = static_cast<int>(r.integer("blocks", c.blocks, 1, 10'000));
  if (r.has("cutoffs")) c.cutoffs = r.list("cutoffs", positive, 0);
  c.regions = read_regions(r, s);
  // Per region and block: tau, distance, wall-tau and 2 ncut cut-off rows of nt bins, two
  // impulse rows of nj, the linear row and the (tau, |J|) table of nt nj.
  const auto log_bins = [&](double lo, double hi) {
    return std::max(1.0, std::ceil(c.per_decade * std::log10(hi / lo) - 1e-9)) + 2.0;
  };
  const double nt = log_bins(c.tau_min, c.tau_max), nj = log_bins(c.impulse_min, c.impulse_max);
  const double counts = static_cast<double>(c.regions.size()) * c.blocks *
                        (nt * nj + nt * (3.0 + 2.0 * c.cutoffs.size()) + 2.0 * nj + c.linear_bins);
  if (counts > max_counts)
    r.fail("per_decade", "the histograms would hold " + format_brief(counts) +
                             " counts, more than 2^27 (1 GiB): fewer per_decade, blocks, "
                             "regions or a narrower tau or |J| range");
  r.finish();
  return c;
}

// Times are absolute; the driver runs the engine to each, so they lie in (warmup, warmup +
// duration].
SnapshotsSpec read_snapshots(SceneReader r, const RunSpec& run) {
  SnapshotsSpec sp;
  sp.times = r.list("times", non_negative);
  const double end = run.warmup + run.duration;
  for (std::size_t k = 0; k < sp.times.size(); ++k) {
    const double t = sp.times[k];
    const std::string got = ", got " + format_plain(t);
    if (t <= run.warmup)
      fail_entry(r, "times", k,
                 "must be > warmup = " + format_plain(run.warmup) +
                     " (snapshots are taken after the warm-up)" + got);
    if (t > end)
      fail_entry(r, "times", k, "must be <= warmup + duration = " + format_plain(end) + got);
    if (k > 0 && t <= sp.times[k - 1])
      fail_entry(r, "times", k,
                 "must be > entry " + std::to_string(k - 1) + " = " +
                     format_plain(sp.times[k - 1]) + " (times increase)" + got);
  }
  r.finish();
  return sp;
}

}  // namespace

void scene_io::read_observe(SceneReader& top, Scene& s) {
  auto observe = top.table("observe");
  if (!observe) return;
  for (auto&& [key, value] : observe->raw())
    if (std::find(observer_names.begin(), observer_names.end(), key.str()) == observer_names.end())
      observe->fail(key.str(),
                    "unknown observer; the observers are \"profiles\", \"width\", "
                    "\"collision_times\", \"snapshots\"");
  if (auto t = observe->table("profiles")) s.observe.profiles = read_profiles(*t, s);
  if (auto t = observe->table("width")) s.observe.width = read_width(*t, s);
  if (auto t = observe->table("collision_times"))
    s.observe.collision_times = read_collision_times(*t, s);
  if (auto t = observe->table("snapshots")) s.observe.snapshots = read_snapshots(*t, s.run);
  observe->finish();
}

}  // namespace chute

// `chute run`: prepare, warm up, measure, write. Everything the run measured goes into one
// HDF5 file that appears only when complete (H5Writer writes OUT.tmp and renames on commit).
#include "io/run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <memory>

#include "core/engine.hpp"
#include "io/build.hpp"
#include "io/collision_log.hpp"
#include "io/h5_writer.hpp"
#include "observers/observer.hpp"
#include "observers/snapshots.hpp"

namespace chute {
namespace {

const char* kFaceNames[6] = {"x_low", "x_high", "bottom", "top", "z_low", "z_high"};

template <int D>
void write_state(H5Writer& w, const State<D>& s) {
  const int n = s.size();
  std::vector<double> r(static_cast<std::size_t>(n) * D), v(r.size());
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < D; ++a) {
      r[static_cast<std::size_t>(i) * D + a] = s.r[i][a];
      v[static_cast<std::size_t>(i) * D + a] = s.v[i][a];
    }
  const hsize_t N = n;
  w.dataset("/state/position", r, {N, D}, "a");
  w.dataset("/state/velocity", v, {N, D}, "sqrt(g a)");
  w.dataset("/state/radius", s.radius, {N}, "a");
  w.dataset("/state/mass", s.mass, {N}, "M");
}

void write_counters(H5Writer& w, const Counters& c, const Counters& at_warmup) {
  auto put = [&](const char* name, long long v) { w.attr("/run", name, static_cast<std::int64_t>(v)); };
  put("events", c.events);
  put("collisions", c.collisions);
  put("measured_events", c.events - at_warmup.events);
  put("measured_collisions", c.collisions - at_warmup.collisions);
  put("face_hits", c.face_hits);
  put("cube_exits", c.cube_exits);
  put("stale_events", c.stale);
  put("tc_elastic", c.tc_elastic);
  put("floor_rests", c.rests);
  put("apex_events", c.apexes);
  put("grazing", c.grazing);
  put("sieve_reentries", c.reentries);
  put("rebases", c.rebases);
  w.attr("/run", "max_overlap", c.max_overlap);
}

template <int D, Mode M>
void run_engine(const Scene& s, const RunOptions& o, H5Writer& out) {
  const auto wall0 = std::chrono::steady_clock::now();
  const World<D> world = build_world<D>(s);
  const State<D> start = initial_state<D>(s, world);
  const double prep_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  Engine<D, M> engine(world, start);
  if (!o.quiet) engine.set_progress(s.run.progress_every, s.run.warmup + s.run.duration);
  engine.run_until(s.run.warmup);
  const Counters at_warmup = engine.counters;
  engine.tally = {};
  std::unique_ptr<CollisionLog> log;
  if (s.output.collision_log) {
    log = std::make_unique<CollisionLog>(out, D);
    engine.add_sink(log.get(), true, false);
  }
  const Window<D> window{s.run.warmup, s.run.duration, world, start.size()};
  const auto observers = make_observers<D>(s, window);
  std::vector<std::pair<double, Observer<D>*>> samples;
  for (const auto& ob : observers) {
    engine.add_sink(ob.get(), ob->wants_pairs(), ob->wants_faces());
    for (double t : ob->sample_times()) samples.emplace_back(t, ob.get());
  }
  std::stable_sort(samples.begin(), samples.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto wall1 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < samples.size();) {  // sampling times, shared by the observers
    const double t = samples[k].first;
    engine.run_until(t);
    const State<D> now = engine.state();
    for (; k < samples.size() && samples[k].first == t; ++k) samples[k].second->sample(t, now);
  }
  engine.run_until(s.run.warmup + s.run.duration);
  const double measured_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall1).count();
  if (log) log->finish();

  write_state<D>(out, engine.state());
  out.group("/run");
  write_counters(out, engine.counters, at_warmup);
  out.attr("/run", "sim_time", engine.time());
  out.attr("/run", "warmup", s.run.warmup);
  out.attr("/run", "duration", s.run.duration);
  double rm = 0.0, r2 = 0.0;
  for (double r : start.radius) {
    rm += r / start.size();
    r2 += r * r / start.size();
  }
  out.attr("/run", "radius_mean", rm);
  out.attr("/run", "radius_std_over_mean", std::sqrt(std::max(r2 - rm * rm, 0.0)) / rm);
  out.attr("/run", "prepare_seconds", prep_seconds);
  out.attr("/run", "measured_seconds", measured_seconds);
  out.attr("/run", "wall_seconds",
           std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  for (const auto& ob : observers) ob->write(out, "/observers/" + ob->name());
  for (const Face& f : world.faces) {
    const int idx = 2 * f.axis + f.side;
    const FaceTally& t = engine.tally[idx];
    const std::string g = std::string("/faces/") + kFaceNames[idx];
    out.dataset(g + "/momentum", std::vector<double>(t.momentum.begin(), t.momentum.begin() + D),
                {static_cast<hsize_t>(D)}, "M sqrt(g a)");
    out.attr(g, "hits", static_cast<std::int64_t>(t.hits));
    out.attr(g, "rests", static_cast<std::int64_t>(t.rests));
    out.attr(g, "sieve_transmitted", static_cast<std::int64_t>(t.transmitted));
    out.attr(g, "sieve_blocked", static_cast<std::int64_t>(t.blocked));
  }
  out.commit();
  for (const auto& ob : observers)  // sidecars name the finished file, so they come after it
    if (const auto* snaps = dynamic_cast<const Snapshots<D>*>(ob.get()))
      snaps->write_xdmf(o.output, o.output + ".xmf");
  if (!o.quiet)
    std::fprintf(stderr, "done: %lld events, %lld collisions, %.3g s (%.3g events/s measured)\n",
                 engine.counters.events, engine.counters.collisions, measured_seconds,
                 (engine.counters.events - at_warmup.events) / std::max(measured_seconds, 1e-9));
}

}  // namespace

void run_scene(const Scene& s, const RunOptions& o) {
  H5Writer out(o.output);
  out.attr("/", "chute_version", std::string(CHUTE_VERSION));
  out.attr("/", "git_commit", std::string(CHUTE_GIT_COMMIT));
  out.attr("/", "scene", s.resolved_toml);
  out.attr("/", "seed", static_cast<std::uint64_t>(s.run.seed));
  out.attr("/", "dimension", static_cast<std::int64_t>(s.dimension));
  if (s.dimension == 2) {
    if (s.has_gravity) run_engine<2, Mode::gravity>(s, o, out);
    else run_engine<2, Mode::free>(s, o, out);
  } else {
    if (s.has_gravity) run_engine<3, Mode::gravity>(s, o, out);
    else run_engine<3, Mode::free>(s, o, out);
  }
}

}  // namespace chute

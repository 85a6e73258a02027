// `chute run`: prepare, warm up, measure, write. Everything the run measured goes into one
// HDF5 file that appears only when complete (H5Writer writes OUT.tmp and renames on commit).
// With [checkpoint], the run saves itself at clock rebases (OUT.h5.ckpt); --resume continues
// from there, and the output is the same as the uninterrupted run's but for wall-clock times.
#include "app/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/progress.hpp"
#include "app/watch.hpp"
#include "core/engine.hpp"
#include "io/build.hpp"
#include "io/checkpoint.hpp"
#include "io/collision_log.hpp"
#include "io/h5_writer.hpp"
#include "io/version.hpp"
#include "observers/observer.hpp"
#include "observers/snapshots.hpp"

namespace chute {
namespace {

using Clock = std::chrono::steady_clock;

// The layout version of the output (root attribute `format`; docs/output.md lists the versions).
constexpr std::int64_t kOutputFormat = 4;

const char* kFaceNames[6] = {"x_low", "x_high", "bottom", "top", "z_low", "z_high"};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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
  std::vector<std::int32_t> waiting(n, 0);  // 1: in the sieve's waiting line, at its entry spot
  for (int i = 0; i < std::ssize(s.waiting); ++i) waiting[i] = s.waiting[i];
  w.dataset("/state/waiting", waiting, {N}, "1");
}

// The counters of core/counters.hpp as its registry says: totals, measured values, both.
void write_counters(H5Writer& w, const Counters& c, const Counters& at_warmup) {
  for (const CounterEntry& e : kCounters) {
    const std::string name(e.name);
    if (e.kind == CounterKind::internal) continue;
    if (e.count != nullptr) {
      if (e.kind != CounterKind::measured)
        w.attr("/run", name, static_cast<std::int64_t>(c.*e.count));
      if (e.kind != CounterKind::total)
        w.attr("/run", e.kind == CounterKind::both ? "measured_" + name : name,
               static_cast<std::int64_t>(c.*e.count - at_warmup.*e.count));
    } else {
      if (e.kind != CounterKind::measured) w.attr("/run", name, c.*e.value);
      if (e.kind != CounterKind::total)
        w.attr("/run", e.kind == CounterKind::both ? "measured_" + name : name,
               c.*e.value - at_warmup.*e.value);
    }
  }
}

// Checkpoints are taken at every m-th clock rebase after the first, m = ceil(every / rebase_every);
// 0: none.
long long rebases_per_checkpoint(const Scene& s) {
  if (!s.checkpoint_every) return 0;
  return std::max(
      1LL, static_cast<long long>(std::ceil(*s.checkpoint_every / s.run.rebase_every - 1e-9)));
}

// Test hook: CHUTE_TEST_KILL_BEFORE_RENAME=K kills the process (SIGKILL) once its K-th
// checkpoint is complete and synced as OUT.h5.ckpt.tmp, before the rename.
void test_kill_before_rename(int written) {
  static const char* const k = std::getenv("CHUTE_TEST_KILL_BEFORE_RENAME");
  if (k != nullptr && std::atoi(k) == written) std::raise(SIGKILL);
}

template <int D>
bool world_has_sieve(const World<D>& w) {
  return std::any_of(w.faces.begin(), w.faces.end(),
                     [](const Face& f) { return f.kind == WallKind::sieve; });
}

template <int D, Mode M>
void run_engine(const Scene& s, const RunOptions& o) {
  const auto wall0 = Clock::now();
  catch_stop_signals();  // before preparation: a signal then is honoured once the run starts
  const World<D> world = build_world<D>(s);
  const int n = static_cast<int>(s.grains ? s.grains->count : std::ssize(s.grain_list));
  const std::string ckpt = checkpoint_path(o.output);
  std::optional<H5Reader> from;  // the checkpoint resumed from; read in full before any output
  if (o.resume && std::filesystem::exists(ckpt)) from.emplace(open_checkpoint(ckpt, s));
  Progress p = from ? read_progress(*from) : Progress{};
  auto make_engine = [&]() -> Engine<D, M> {
    if (from) return Engine<D, M>(world, read_image<D>(*from, n));
    const State<D> start = initial_state<D>(s, world);
    p.prepare_seconds = seconds_since(wall0);
    return Engine<D, M>(world, start);
  };
  Engine<D, M> engine = make_engine();
  const Window<D> window{s.run.warmup, s.run.duration, world, n};
  const auto observers = make_observers<D>(s, window);
  std::vector<std::pair<double, Observer<D>*>> samples;
  for (const auto& ob : observers)
    for (double t : ob->sample_times()) samples.emplace_back(t, ob.get());
  std::stable_sort(samples.begin(), samples.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const bool journal = s.output.collision_log && s.checkpoint_every;
  if (from) {
    if (p.next_sample > std::ssize(samples))
      throw InputError(ckpt + ": corrupt checkpoint: '/progress@next_sample' out of range");
    if (p.measuring)
      for (const auto& ob : observers) ob->load(*from, "/observers/" + ob->name());
    if (journal) CollisionLog::check_journal(journal_path(o.output), p.log_rows);
    from.reset();
  }

  H5Writer out(o.output);
  out.attr("/", "format", kOutputFormat);
  out.attr("/", "chute_version", std::string(CHUTE_VERSION));
  out.attr("/", "git_commit", std::string(git_describe()));
  out.attr("/", "scene", s.resolved_toml);
  out.attr("/", "seed", static_cast<std::uint64_t>(s.run.seed));
  out.attr("/", "dimension", static_cast<std::int64_t>(s.dimension));
  std::unique_ptr<CollisionLog> log;
  auto start_measuring = [&] {  // the sinks, from the end of the warm-up on
    if (s.output.collision_log) {
      log = std::make_unique<CollisionLog>(out, D);
      if (journal) log->keep_journal(journal_path(o.output), p.log_rows);
      engine.add_sink(log.get(), true, false);
    }
    for (const auto& ob : observers)
      engine.add_sink(ob.get(), ob->wants_pairs(), ob->wants_faces());
  };
  auto measure0 = Clock::now();  // this process's start of the measured time (set below)
  const long long every = rebases_per_checkpoint(s);
  int written = 0;
  auto save = [&] {  // a checkpoint of the engine just rebased
    H5Writer w(ckpt);
    write_checkpoint_state<D>(w, s, engine.image());
    Progress q = p;
    if (log) q.log_rows = log->sync_journal();
    q.wall_seconds += seconds_since(wall0);
    if (p.measuring) q.measured_seconds += seconds_since(measure0);
    write_progress(w, q);
    if (p.measuring)
      for (const auto& ob : observers) ob->save(w, "/observers/" + ob->name());
    w.seal();
    test_kill_before_rename(++written);
    w.commit();
  };
  // A stop signal ends the run at the next clock rebase, so that the resumed run is the
  // uninterrupted one bit for bit; when no rebase comes within kStopGrace of wall clock (a large
  // chute can take an hour between rebases; a cluster kills a job KillWait after its SIGTERM),
  // the engine is rebased at once, and the resumed run differs from an uninterrupted one by
  // round-off only.
  constexpr double kStopGrace = 10.0;
  std::optional<Clock::time_point> signalled;
  engine.on_rebase([&] {
    if (stop_requested()) {
      save();
      throw Interrupted("stopped by a signal: checkpoint at t = " + std::to_string(engine.time()) +
                        " written to " + ckpt + "; run again with --resume");
    }
    if (every == 0 || (engine.counters.rebases - 1) % every != 0) return;
    save();
  });
  ProgressLine progress(s.run.progress_every, s.run.warmup + s.run.duration, engine.time(),
                        engine.counters.events);
  if (!o.quiet) engine.on_tick([&] { progress.tick(engine.time(), engine.counters.events); });
  StallWatch stall(s.run.stall_window, s.run.stall_rate);
  engine.on_tick([&] {  // a stall: checkpoint at the present, then end the run
    if (stop_requested()) {
      if (!signalled) signalled = Clock::now();
      if (seconds_since(*signalled) > kStopGrace) engine.rebase_now();  // the hook above stops
    }
    const auto stalled = stall.check(engine.counters.events, engine.time(), n);
    if (!stalled) return;
    engine.rebase_now();
    save();
    throw StallError(*stalled);
  });

  if (!p.measuring) {
    engine.run_until(s.run.warmup);
    p.at_warmup = engine.counters;
    p.waiting_at_warmup = engine.waiting_integral();
    p.waiting_mass_at_warmup = engine.waiting_integral(true);
    engine.tally = {};
    p.measuring = true;
  }
  start_measuring();
  measure0 = Clock::now();
  for (std::size_t k = p.next_sample; k < samples.size();) {  // sampling times, shared
    p.next_sample = static_cast<std::int64_t>(k);
    const double t = samples[k].first;
    engine.run_until(t);
    const State<D> now = engine.state();
    if (p.waiting_t.empty() || p.waiting_t.back() != t) {
      p.waiting_t.push_back(t);
      p.waiting_n.push_back(engine.waiting());
    }
    for (; k < samples.size() && samples[k].first == t; ++k) samples[k].second->sample(t, now);
  }
  p.next_sample = std::ssize(samples);
  engine.run_until(s.run.warmup + s.run.duration);
  const double measured_seconds = p.measured_seconds + seconds_since(measure0);
  if (log) log->finish();

  const State<D> end = engine.state();
  write_state<D>(out, end);
  out.group("/run");
  write_counters(out, engine.counters, p.at_warmup);
  out.attr("/run", "sim_time", engine.time());
  out.attr("/run", "warmup", s.run.warmup);
  out.attr("/run", "duration", s.run.duration);
  out.attr("/run", "sieve_waiting_mean",
           (engine.waiting_integral() - p.waiting_at_warmup) / std::max(s.run.duration, 1e-300));
  out.attr("/run", "sieve_waiting_mass_time",
           engine.waiting_integral(true) - p.waiting_mass_at_warmup);
  out.attr("/run", "sieve_waiting_end", static_cast<std::int64_t>(engine.waiting()));
  if (world_has_sieve(world)) {
    const hsize_t k = p.waiting_t.size();
    out.dataset("/sieve/waiting_time", p.waiting_t, {k}, "sqrt(a/g)");
    out.dataset("/sieve/waiting", p.waiting_n, {k}, "count");
    out.attr("/sieve/waiting", "meaning",
             std::string("grains in the sieve's waiting line at each sampling time"));
  }
  double rm = 0.0, r2 = 0.0;
  for (double r : end.radius) {
    rm += r / end.size();
    r2 += r * r / end.size();
  }
  out.attr("/run", "radius_mean", rm);
  out.attr("/run", "radius_std_over_mean", std::sqrt(std::max(r2 - rm * rm, 0.0)) / rm);
  out.attr("/run", "prepare_seconds", p.prepare_seconds);
  out.attr("/run", "measured_seconds", measured_seconds);
  out.attr("/run", "wall_seconds", p.wall_seconds + seconds_since(wall0));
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
    if (f.kind == WallKind::sieve) {  // over the measured time, as the tally: blocked entries
      const double arrivals = static_cast<double>(t.hits + t.transmitted);  // are among the hits
      const long long blocked = engine.counters.entry_blocked - p.at_warmup.entry_blocked;
      out.attr(g, "sieve_blocked", static_cast<std::int64_t>(blocked));
      out.attr(g, "reflected_fraction", arrivals > 0 ? t.hits / arrivals : 0.0);
      out.attr(g, "reentry", std::string(reentry_names[static_cast<int>(f.reentry)]));
    }
  }
  out.commit();
  for (const auto& ob : observers)  // sidecars name the finished file, so they come after it
    if (const auto* snaps = dynamic_cast<const Snapshots<D>*>(ob.get()))
      snaps->write_xdmf(o.output, o.output + ".xmf");
  remove_checkpoint(o.output);
  if (!o.quiet)
    std::fprintf(stderr, "done: %lld events, %lld collisions, %.3g s (%.3g events/s measured)\n",
                 engine.counters.events, engine.counters.collisions, measured_seconds,
                 (engine.counters.events - p.at_warmup.events) / std::max(measured_seconds, 1e-9));
}

}  // namespace

// With g = 0 no face or grain can hold a grain up, so the rest rules have nothing to do: the free
// engine runs (straight flights, no rest rule), as for a scene without [gravity].
void run_scene(const Scene& s, const RunOptions& o) {
  const bool gravity = s.has_gravity && s.g != 0.0;
  if (s.dimension == 2) {
    if (gravity)
      run_engine<2, Mode::gravity>(s, o);
    else
      run_engine<2, Mode::free>(s, o);
  } else {
    if (gravity)
      run_engine<3, Mode::gravity>(s, o);
    else
      run_engine<3, Mode::free>(s, o);
  }
}

}  // namespace chute

// chute_bench: throughput, scaling, effect cost and memory of the engine; prints its figures.
// Not a test: nothing here passes or fails. Usage in sim/bench/README.md.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/run.hpp"
#include "core/engine.hpp"
#include "core/prepare.hpp"
#include "io/build.hpp"
#include "io/h5_reader.hpp"
#include "io/scene.hpp"

namespace chute {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// Resident memory now (MB), from /proc/self/statm.
double resident_mb() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

// Elastic monodisperse spheres in a periodic cube at packing fraction phi, grown (LS) from RSA.
State<3> grown_cube(int n, double phi, World<3>& w, const char* placement = "grow") {
  const double L = std::cbrt(n * grain_volume<3>(1.0) / phi);
  w = World<3>{};
  w.L = Vec<3>::Constant(L);
  w.inv_period = Vec<3>::Constant(1.0 / L);
  GrainsSpec g;
  g.count = n;
  g.growth_rate = 0.02;
  g.placement = placement;
  return prepare_grains<3>(g, w, "bench");
}

struct Rate {
  double per_second, collisions_per_second, seconds, stale_fraction;
};

// Run the engine for `seconds` of wall time (in chunks of simulated time) and report rates.
template <Mode M>
Rate measure(Engine<3, M>& e, double seconds) {
  const Counters c0 = e.counters;
  const auto t0 = std::chrono::steady_clock::now();
  double dt = 0.01;
  while (seconds_since(t0) < seconds) {
    const auto t1 = std::chrono::steady_clock::now();
    e.run_until(e.time() + dt);
    if (seconds_since(t1) < 0.2) dt *= 2.0;
  }
  const double s = seconds_since(t0);
  const double ev = e.counters.events - c0.events, co = e.counters.collisions - c0.collisions;
  return {ev / s, co / s, s, (e.counters.stale - c0.stale) / std::max(ev, 1.0)};
}

void cube(int n, const std::vector<double>& phis, double seconds, double shell) {
  std::printf(
      "# (a) elastic monodisperse spheres, periodic cube, N = %d, single thread, "
      "neighbour cube half-width %.2f a\n",
      n, shell);
  std::printf("%6s %12s %14s %10s %10s\n", "phi", "prepare_s", "collisions/s", "events/s",
              "stale/ev");
  for (double phi : phis) {
    World<3> w;
    const auto t0 = std::chrono::steady_clock::now();
    const State<3> s = grown_cube(n, phi, w);
    w.h = shell;
    const double prep = seconds_since(t0);
    Engine<3, Mode::free> e(w, s);
    // On stderr, the moment the equilibration starts (side_by_side.sh together starts the peer).
    std::fprintf(stderr, "# prepared phi %.2f\n", phi);
    measure(e, 2.0);  // equilibrate after growth
    const Rate r = measure(e, seconds);
    std::printf("%6.2f %12.1f %14.4g %10.4g %10.3f\n", phi, prep, r.collisions_per_second,
                r.per_second, r.stale_fraction);
    std::fflush(stdout);
  }
}

void scaling(const std::vector<int>& ns, double phi, double seconds) {
  std::printf(
      "# (c) cost per event against N, elastic periodic cube at phi = %.2f (random placement)\n",
      phi);
  // engine_B/grain: the resident memory the engine added (after its run, against before it was
  // built, the start state already in memory), per grain.
  std::printf("%9s %12s %12s %14s %15s\n", "N", "events/s", "ns/event", "peak_RSS_MB",
              "engine_B/grain");
  for (int n : ns) {
    World<3> w;
    const State<3> s = grown_cube(n, phi, w, "random");
    const double before = resident_mb();
    Engine<3, Mode::free> e(w, s);
    measure(e, 1.0);
    const Rate r = measure(e, seconds);
    const double engine = (resident_mb() - before) * 1048576.0 / n;
    std::printf("%9d %12.4g %12.1f %14.1f %15.0f\n", n, r.per_second, 1e9 / r.per_second,
                peak_rss_mb(), engine);
    std::fflush(stdout);
  }
}

// A scene run through the real driver (observers included) for `duration` after `warmup` (both as
// in the scene when negative); the rate is the driver's own: measured events over wall seconds.
double driver_rate(const std::string& path, std::vector<std::string> sets, double warmup,
                   double duration) {
  if (warmup >= 0.0) sets.push_back("run.warmup=" + std::to_string(warmup));
  if (duration >= 0.0) sets.push_back("run.duration=" + std::to_string(duration));
  const std::string out = "/tmp/chute_bench_" + std::to_string(getpid()) + ".h5";
  run_scene(parse_scene(path, sets), RunOptions{out, true});
  const double rate = read_attr_int64(out, "/run", "measured_events") /
                      read_attr_double(out, "/run", "measured_seconds");
  std::filesystem::remove(out);
  std::filesystem::remove(out + ".xmf");
  return rate;
}

void chute_scene(const std::string& path, double warmup, double seconds) {
  const Scene sc = parse_scene(path);
  std::printf("# (b) %s: %lld grains, after %.0f time units of warm-up\n", path.c_str(),
              static_cast<long long>(sc.grains ? sc.grains->count : 0), warmup);
  const World<3> w = build_world<3>(sc);
  const auto t0 = std::chrono::steady_clock::now();
  Engine<3, Mode::gravity> e(w, initial_state<3>(sc, w));
  std::printf("prepare_s %.1f\n", seconds_since(t0));
  const auto t1 = std::chrono::steady_clock::now();
  e.run_until(warmup);
  std::printf("warmup_s %.1f\n", seconds_since(t1));
  const double tsim0 = e.time();
  const Rate r = measure(e, seconds);
  const double per_hour = (e.time() - tsim0) / r.seconds * 3600.0;
  std::printf(
      "events/s %.4g\ncollisions/s %.4g\nstale/event %.3f\nsim_time_per_wall_hour %.4g\n"
      "peak_RSS_MB %.1f\nbytes_per_grain %.0f\n",
      r.per_second, r.collisions_per_second, r.stale_fraction, per_hour, peak_rss_mb(),
      peak_rss_mb() * 1048576.0 / std::max<long long>(sc.grains ? sc.grains->count : 1, 1));
}

// (f) soak: a scene's chute run for `events` events; every `every_s` wall seconds a line with the
// largest overlap so far, the event rate of the interval, the peak memory and each remedy's count.
void soak(const std::string& path, double events, double every_s) {
  const Scene sc = parse_scene(path);
  const World<3> w = build_world<3>(sc);
  Engine<3, Mode::gravity> e(w, initial_state<3>(sc, w));
  std::printf("# (f) soak %s: %lld grains, %.3g events\n", path.c_str(),
              static_cast<long long>(sc.grains ? sc.grains->count : 0), events);
  std::printf(
      "# wall_s events sim_time max_overlap events/s RSS_MB tc_elastic collide_now "
      "overlapping floor_rests grazing apexes\n");
  const auto t0 = std::chrono::steady_clock::now();
  double dt = 0.01, last_s = 0.0;
  long long last_events = 0;
  while (e.counters.events < events) {
    const auto t1 = std::chrono::steady_clock::now();
    e.run_until(e.time() + dt);
    const double step = seconds_since(t1);
    if (step < 0.2)
      dt *= 2.0;
    else if (step > 2.0)
      dt *= 0.5;
    const double s = seconds_since(t0);
    if (s - last_s >= every_s || e.counters.events >= events) {
      const Counters& c = e.counters;
      std::printf("%.0f %lld %.2f %.3g %.4g %.1f %lld %lld %lld %lld %lld %lld\n", s, c.events,
                  e.time(), c.max_overlap, (c.events - last_events) / (s - last_s), peak_rss_mb(),
                  c.tc_elastic, c.collide_now, c.overlapping, c.rests, c.grazing, c.apexes);
      std::fflush(stdout);
      last_s = s;
      last_events = c.events;
    }
  }
}

// (d) one scene against variants of it, each run `repeats` times, interleaved so that drifts of
// the machine hit all alike; the spread of the repeats is the noise floor.
struct Variant {
  std::string name, path;
  std::vector<std::string> sets;
};

void compare(const std::string& title, const std::vector<Variant>& variants, double warmup,
             double duration, int repeats) {
  std::printf("# (d) %s: events/s, mean +- standard error of %d repeats\n", title.c_str(), repeats);
  std::vector<std::vector<double>> r(variants.size());
  for (int k = 0; k < repeats; ++k)
    for (std::size_t v = 0; v < variants.size(); ++v)
      r[v].push_back(driver_rate(variants[v].path, variants[v].sets, warmup, duration));
  std::vector<double> mean(variants.size(), 0.0), se(variants.size(), 0.0);
  for (std::size_t v = 0; v < variants.size(); ++v) {
    for (double x : r[v]) mean[v] += x / r[v].size();
    for (double x : r[v])
      se[v] += (x - mean[v]) * (x - mean[v]) / std::max<std::size_t>(r[v].size() - 1, 1);
    se[v] = std::sqrt(se[v] / r[v].size());
    std::printf("%-50s %10.4g +- %.2g  (%+.1f%% vs first)\n", variants[v].name.c_str(), mean[v],
                se[v], 100.0 * (mean[v] / mean[0] - 1.0));
  }
}

void effects(const std::string& dir, double warmup, double duration, int repeats) {
  const std::string base = dir + "/inert_base.toml";
  compare(
      "optional effects present but inert, on " + base,
      {{"base (all optional effects absent)", base, {}},
       {"base again (noise floor)", base, {}},
       {"+ gravity, g = 0", base, {"gravity.g=0"}},
       {"+ lossy side walls, loss = 0", base, {"walls.x.type=lossy", "walls.x.loss=0"}},
       {"+ sieve, p = 1", base, {"walls.bottom.type=sieve", "walls.bottom.p=1"}},
       {"+ constant restitution, mu = 1", base, {"restitution.law=constant", "restitution.mu=1"}},
       {"+ constant mu = 1 and TC, t_c = 1e-300",
        base,
        {"restitution.law=constant", "restitution.mu=1", "restitution.tc=1e-300"}}},
      warmup, duration, repeats);
  const std::string on = dir + "/chute_observers_on.toml", off = dir + "/chute_observers_off.toml";
  compare("observers on a small 3D chute",
          {{"chute, no observers", off, {}},
           {"chute, no observers again (noise floor)", off, {}},
           {"chute, every observer on", on, {}}},
          -1.0, -1.0, repeats);
}

std::vector<double> doubles(const char* s) {
  std::vector<double> out;
  for (const char* p = s; *p;) {
    char* end;
    out.push_back(std::strtod(p, &end));
    p = *end ? end + 1 : end;
  }
  return out;
}

}  // namespace
}  // namespace chute

int main(int argc, char** argv) {
  using namespace chute;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
  const std::string what = argc > 1 ? argv[1] : "";
  try {
    if (what == "cube") {
      cube(argc > 3 ? std::atoi(argv[3]) : 32000, doubles(argc > 2 ? argv[2] : "0.3,0.5,0.58"),
           argc > 4 ? std::atof(argv[4]) : 10.0, argc > 5 ? std::atof(argv[5]) : 0.4);
    } else if (what == "scaling") {
      std::vector<int> ns;
      for (double x : doubles(argc > 2 ? argv[2] : "1000,10000,100000,1000000"))
        ns.push_back(static_cast<int>(x));
      scaling(ns, 0.25, argc > 3 ? std::atof(argv[3]) : 5.0);
    } else if (what == "chute" && argc > 2) {
      chute_scene(argv[2], argc > 3 ? std::atof(argv[3]) : 100.0,
                  argc > 4 ? std::atof(argv[4]) : 20.0);
    } else if (what == "soak" && argc > 2) {
      soak(argv[2], argc > 3 ? std::atof(argv[3]) : 1e9, argc > 4 ? std::atof(argv[4]) : 60.0);
    } else if (what == "effects" && argc > 2) {  // argv[2]: the folder of the bench scenes
      effects(argv[2], argc > 3 ? std::atof(argv[3]) : 20.0, argc > 4 ? std::atof(argv[4]) : 3.0,
              argc > 5 ? std::atoi(argv[5]) : 5);
    } else {
      std::fputs(
          "usage: chute_bench cube [PHIS [N [SECONDS [SHELL]]]]\n"
          "       chute_bench scaling [NS [SECONDS]]\n"
          "       chute_bench chute SCENE.toml [WARMUP [SECONDS]]\n"
          "       chute_bench effects SCENE_DIR [WARMUP [DURATION [REPEATS]]]\n"
          "       chute_bench soak SCENE.toml [EVENTS [REPORT_SECONDS]]\n",
          stderr);
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chute_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}

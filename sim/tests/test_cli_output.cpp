// The `chute` command line's outputs, on the real binary in a fresh directory per test: `check`
// prints a resolved scene that checks the same, the same seed gives bit-identical datasets,
// `--set` reaches the resolved scene, the collision log has one row per measured collision, and
// g = 0 holds no grain (the free engine runs).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cli.hpp"
#include "io/h5_reader.hpp"

namespace chute {
namespace {

TEST_F(Cli, CheckPrintsAResolvedSceneThatChecksTheSame) {
  for (const char* name :
       {"tests/chute_small_2d.toml", "tests/chute_small_3d.toml", "tests/collapse_2d.toml",
        "tests/collapse_3d.toml", "paper/disks_poly15.toml", "paper/spheres3d_poly15.toml",
        "bench/elastic_cube_0.5.toml"}) {
    const Result first = chute("check " + quote(source_scene(name)));
    ASSERT_EQ(first.status, 0) << name << ": " << first.err;
    EXPECT_NE(first.out.find("[run]"), std::string::npos);
    write("resolved.toml", first.out);
    const Result second = chute("check resolved.toml");
    ASSERT_EQ(second.status, 0) << name << ": " << second.err;
    EXPECT_EQ(second.out, first.out) << name;
    EXPECT_EQ(files(), std::set<std::string>{"resolved.toml"});
  }
}

// [gravity] with g = 0 runs the free engine: a grain meeting the floor at 0.005 (below the rest
// rule's sleep_speed 0.01) bounces back instead of falling asleep on it, in 2D and 3D.
TEST_F(Cli, GravityOfZeroHoldsNoGrain) {
  for (int d : {2, 3}) {
    const std::string box = d == 2 ? "[10.0, 10.0]" : "[10.0, 10.0, 10.0]";
    const std::string at = d == 2 ? "[5.0, 1.5]" : "[5.0, 1.5, 5.0]";
    const std::string v = d == 2 ? "[0.0, -0.005]" : "[0.0, -0.005, 0.0]";
    write("slow.toml", "dimension = " + std::to_string(d) + "\n[box]\nsize = " + box +
                           "\n[[grain]]\nposition = " + at + "\nvelocity = " + v +
                           "\n[gravity]\ng = 0.0\nsleep_speed = 0.01\n[run]\nwarmup = 0.0\n"
                           "duration = 200.0\n");
    const Result r = chute("run slow.toml -o slow.h5 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string out = path("slow.h5");
    EXPECT_EQ(read_attr_int64(out, "/run", "sleeps"), 0) << "D = " << d;
    EXPECT_EQ(read_attr_int64(out, "/run", "face_hits"), 1) << "D = " << d;
    EXPECT_DOUBLE_EQ(read_doubles(out, "/state/velocity")[1], 0.005) << "D = " << d;
  }
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

const char* const kLogged =
    "--quiet --set run.warmup=2 --set run.duration=3 --set output.collision_log=true";

// Same scene and seed: bit-identical state and log; another seed: other positions.
TEST_F(Cli, SameSeedGivesBitIdenticalDatasets) {
  for (int d : {2, 3}) {
    const std::string scene = copy_scene(chute_scene(d));
    ASSERT_EQ(chute("run " + scene + " -o a.h5 --seed 7 " + kLogged).status, 0);
    ASSERT_EQ(chute("run " + scene + " -o b.h5 --seed 7 " + kLogged).status, 0);
    ASSERT_EQ(chute("run " + scene + " -o c.h5 --seed 8 " + kLogged).status, 0);
    const std::string a = path("a.h5"), b = path("b.h5"), c = path("c.h5");
    EXPECT_EQ(read_attr_uint64(a, "/", "seed"), 7u);
    EXPECT_EQ(read_attr_uint64(c, "/", "seed"), 8u);
    for (const char* ds :
         {"/state/position", "/state/velocity", "/state/radius", "/state/mass", "/log/collisions/t",
          "/log/collisions/impulse", "/log/collisions/position"})
      EXPECT_TRUE(same_bits(read_doubles(a, ds), read_doubles(b, ds))) << "D = " << d << " " << ds;
    for (const char* ds : {"/log/collisions/i", "/log/collisions/j"})
      EXPECT_EQ(read_int64s(a, ds), read_int64s(b, ds)) << "D = " << d << " " << ds;
    EXPECT_GT(read_doubles(a, "/log/collisions/t").size(), 1000u);
    EXPECT_EQ(read_attr_int64(a, "/run", "events"), read_attr_int64(b, "/run", "events"));
    const std::vector<double> pa = read_doubles(a, "/state/position"),
                              pc = read_doubles(c, "/state/position");
    ASSERT_EQ(pa.size(), pc.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < pa.size(); ++k) differ += pa[k] != pc[k];
    EXPECT_GT(differ, pa.size() / 2) << "D = " << d;
    for (const char* f : {"a.h5", "b.h5", "c.h5"}) fs::remove(work_ / f);
  }
}

TEST_F(Cli, SetOverridesAndTheResolvedSceneShowsIt) {
  const std::string scene = copy_scene(chute_scene(2));
  const std::string sets =
      " --quiet --set run.warmup=1.5 --set run.duration=2.25 --set walls.bottom.p=0.375";
  ASSERT_EQ(chute("run " + scene + " -o out.h5" + sets).status, 0);
  const std::string f = path("out.h5");
  const std::string resolved = read_attr_string(f, "/", "scene");
  EXPECT_NE(resolved.find("duration = 2.25\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("warmup = 1.5\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("p = 0.375\n"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("duration = 200.0"), std::string::npos) << resolved;
  EXPECT_EQ(read_attr_double(f, "/run", "duration"), 2.25);
  EXPECT_EQ(read_attr_double(f, "/run", "warmup"), 1.5);
  EXPECT_EQ(read_attr_double(f, "/run", "sim_time"), 3.75);
  const Result check =
      chute("check " + scene +
            " --set run.warmup=1.5 --set run.duration=2.25 --set walls.bottom.p=0.375");
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_EQ(check.out, resolved);
}

// One row per grain-grain collision after the warm-up, in time order.
TEST_F(Cli, CollisionLogHasOneRowPerMeasuredCollision) {
  for (int d : {2, 3}) {
    const std::string scene = copy_scene(chute_scene(d));
    ASSERT_EQ(chute("run " + scene + " -o out.h5 " + kLogged).status, 0);
    const std::string f = path("out.h5");
    const std::vector<double> t = read_doubles(f, "/log/collisions/t");
    const std::vector<double> impulse = read_doubles(f, "/log/collisions/impulse");
    const std::vector<std::int64_t> i = read_int64s(f, "/log/collisions/i"),
                                    j = read_int64s(f, "/log/collisions/j");
    std::vector<hsize_t> dims;
    const std::vector<double> where = read_doubles(f, "/log/collisions/position", &dims);
    const std::int64_t measured = read_attr_int64(f, "/run", "measured_collisions");
    const std::int64_t n = read_attr_int64(f, "/run", "collisions");
    EXPECT_GT(measured, 1000);
    EXPECT_LT(measured, n);
    ASSERT_EQ(static_cast<std::int64_t>(t.size()), measured) << "D = " << d;
    EXPECT_EQ(static_cast<std::int64_t>(i.size()), measured);
    EXPECT_EQ(static_cast<std::int64_t>(j.size()), measured);
    EXPECT_EQ(static_cast<std::int64_t>(impulse.size()), measured);
    EXPECT_EQ(dims,
              (std::vector<hsize_t>{static_cast<hsize_t>(measured), static_cast<hsize_t>(d)}));
    EXPECT_TRUE(std::is_sorted(t.begin(), t.end())) << "D = " << d;
    EXPECT_GE(*std::min_element(t.begin(), t.end()), 2.0);
    EXPECT_LE(*std::max_element(t.begin(), t.end()), 5.0);
    const std::int64_t grains = d == 2 ? 300 : 400;
    for (std::size_t k = 0; k < t.size(); ++k) {
      ASSERT_TRUE(i[k] >= 0 && i[k] < grains && j[k] >= 0 && j[k] < grains && i[k] != j[k]) << k;
      ASSERT_GE(impulse[k], 0.0) << k;
    }
    fs::remove(work_ / scene);
    fs::remove(work_ / "out.h5");
  }
}

}  // namespace
}  // namespace chute

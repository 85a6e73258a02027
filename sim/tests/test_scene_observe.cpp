// Scene parsing of the [observe.*] sections: given values, defaults and absence, and refusals that
// name the key and the reason.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/scene.hpp"
#include "scene_fixture.hpp"

using chute::parse_scene;
using chute::Scene;
using chute::test::observe_scene;
using chute::test::SceneTest;

TEST_F(SceneTest, ObserveSectionsGiveTheirValues) {
  const Scene s = parse_scene(write("observe.toml", observe_scene));
  const chute::ObserveSpec& o = s.observe;
  ASSERT_TRUE(o.profiles && o.width && o.collision_times && o.snapshots);
  EXPECT_TRUE(*o.profiles == (chute::ProfilesSpec{.dy = 1.5, .every = 0.5}));
  EXPECT_TRUE(*o.width == (chute::WidthSpec{{50.0, 200.5}, 3.0, 0.5, 1.0}));
  const chute::CollisionTimesSpec& c = *o.collision_times;
  EXPECT_EQ(c.tau_min, 1e-6);
  EXPECT_EQ(c.tau_max, 1e3);
  EXPECT_EQ(c.per_decade, 30);
  EXPECT_EQ(c.linear_max, 10.0);
  EXPECT_EQ(c.linear_bins, 100);
  EXPECT_EQ(c.impulse_min, 1e-6);
  EXPECT_EQ(c.impulse_max, 10.0);
  EXPECT_EQ(c.blocks, 5);
  EXPECT_EQ(c.cutoffs, (std::vector<double>{0.1, 0.5}));
  ASSERT_EQ(c.regions.size(), 2u);
  EXPECT_TRUE(c.regions[0] == (chute::RegionSpec{"glass", {14.5, 17.5}, {2.0, 40.0}}));
  EXPECT_TRUE(c.regions[1] == (chute::RegionSpec{"Fluid_1", {0.0, 32.0}, {100.0, 150.0}}));
  EXPECT_EQ(o.snapshots->times, (std::vector<double>{10.5, 50.0, 110.0}));
}

TEST_F(SceneTest, ObserveDefaultsAndAbsence) {
  const std::string base = "dimension = 2\n[box]\nsize = [10, 10]\n[grains]\ncount = 3\n";
  const Scene none = parse_scene(write("none.toml", base));
  EXPECT_TRUE(none.observe == chute::ObserveSpec{});
  EXPECT_EQ(none.resolved_toml.find("observe"), std::string::npos);
  const Scene s = parse_scene(
      write("defaults.toml", base + "[observe.profiles]\n[observe.width]\nheights = [5]\n"
                                    "[[observe.collision_times.region]]\n"
                                    "name = \"all\"\nx = [0, 10]\ny = [0, 10]\n"));
  EXPECT_TRUE(*s.observe.profiles == chute::ProfilesSpec{});
  EXPECT_TRUE(*s.observe.width == (chute::WidthSpec{.heights = {5.0}}));
  chute::CollisionTimesSpec expected;
  expected.regions = {{"all", {0.0, 10.0}, {0.0, 10.0}}};
  EXPECT_TRUE(*s.observe.collision_times == expected);
  EXPECT_FALSE(s.observe.snapshots);
}

// A profiles block length is kept, resolved and read back; 0 (the default) leaves it out.
TEST_F(SceneTest, ProfilesBlockIsResolvedOnlyWhenSet) {
  const std::string path = write("observe.toml", observe_scene);
  const Scene s = parse_scene(path, {"observe.profiles.block=2.5"});
  EXPECT_TRUE(*s.observe.profiles == (chute::ProfilesSpec{.dy = 1.5, .every = 0.5, .block = 2.5}));
  EXPECT_NE(s.resolved_toml.find("block = 2.5\n"), std::string::npos) << s.resolved_toml;
  EXPECT_TRUE(parse_scene(write("resolved.toml", s.resolved_toml)).observe == s.observe);
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{}, std::vector<std::string>{"observe.profiles.block=0"}}) {
    const Scene none = parse_scene(path, sets);
    EXPECT_EQ(none.observe.profiles->block, 0.0);
    EXPECT_EQ(none.resolved_toml.find("block ="), std::string::npos) << none.resolved_toml;
  }
}

TEST_F(SceneTest, ObserveErrorsNameKeyAndReason) {
  const std::string path = write("observe.toml", observe_scene);
  const auto has = [&](const std::vector<std::string>& sets, const std::string& what) {
    const std::string message = error_of(path, sets);
    EXPECT_NE(message.find(what), std::string::npos) << message;
  };
  has({"observe.stress.every=1"}, "key 'observe.stress': unknown observer");
  has({"run.warmup=60"}, "key 'observe.snapshots.times': entry 0 must be > warmup = 60");
  has({"run.duration=50"}, "entry 2 must be <= warmup + duration = 60, got 110");
  has({"observe.collision_times.tau_max=1e-7"},
      "'observe.collision_times.tau_max': must be > "
      "tau_min = 1e-06, got 1e-07");
  has({"observe.width.heights=[401]"}, "entry 0 must be in [0, 400], got 401");
  has({"observe.collision_times.region=[]"},
      "must be one or more "
      "[[observe.collision_times.region]] tables");
  has({"observe.snapshots.times=[]"}, "must have at least 1 entry, got 0");
  has({"observe.profiles.every=0"}, "key 'observe.profiles.every': must be > 0");
  has({"observe.profiles.block=-1"}, "key 'observe.profiles.block': must be >= 0, got -1");
  has({"observe.profiles.block=true"}, "key 'observe.profiles.block': must be a number, got true");
  has({"observe.profiles.block=0.25"},
      "key 'observe.profiles.block': must be 0 or >= every = 0.5, got 0.25");
  has({"observe.collision_times.linear_bins=0"}, "must be in [1, 1000000], got 0");
  has({"observe=3"}, "key 'observe': must be a table, got 3");
  const std::string plain = write("plain.toml",
                                  "dimension = 2\n[box]\nsize = [10, 10]\n"
                                  "[grains]\ncount = 3\n"
                                  "[observe.collision_times]\ntau_min = 1e5\n"
                                  "[[observe.collision_times.region]]\n"
                                  "name = \"a\"\nx = [0, 1]\ny = [0, 1]\n");
  EXPECT_NE(error_of(plain).find("key 'observe.collision_times.tau_min': must be < tau_max = "
                                 "10000 (its default), got 1e+05"),
            std::string::npos)
      << error_of(plain);
}

// Every dataset name beside the region groups is refused as a region name, at check time with
// the file, line and key (the observer writes them: collision_times.cpp); observers whose
// samples or bins the engine cannot finish or hold are refused too.
TEST_F(SceneTest, ObserveRefusesReservedNamesAndTooMuchWork) {
  const std::string path = write("observe.toml", observe_scene);
  for (std::string_view name : chute::reserved_region_names) {
    const std::string message =
        error_of(path, {"observe.collision_times.region=[{ name = \"" + std::string(name) +
                        "\", x = [0, 1], y = [0, 1] }]"});
    EXPECT_NE(message.find("key 'observe.collision_times.region[0].name': \"" + std::string(name) +
                           "\" is reserved"),
              std::string::npos)
        << message;
  }
  const auto has = [&](const std::string& set, const std::string& what) {
    const std::string message = error_of(path, {set});
    EXPECT_NE(message.find(what), std::string::npos) << message;
  };
  has("observe.profiles.every=1e-300", "key 'observe.profiles.every': must be >= 0.01");
  has("observe.width.every=1e-6", "key 'observe.width.every': must be >= 0.01");
  has("observe.profiles.dy=1e-5", "key 'observe.profiles.dy': 4e+07 bins, more than 1e6");
  EXPECT_NE(error_of(path, {"observe.profiles.block=0.5", "run.duration=1e5"})
                .find("key 'observe.profiles.block': 5.34e+07 bins, more than 1e6"),
            std::string::npos)
      << error_of(path, {"observe.profiles.block=0.5", "run.duration=1e5"});
  has("observe.collision_times.per_decade=1000",
      "key 'observe.collision_times.per_decade': the histograms would hold");
}

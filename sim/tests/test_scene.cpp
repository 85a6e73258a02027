// Scene parsing: valid scenes give the right values, --set overrides apply, resolved TOML
// round-trips, and every malformed scene in sim/scenes/tests/bad/ is refused with its file, line
// and reason. The [observe.*] sections: test_scene_observe.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "io/scene.hpp"
#include "scene_fixture.hpp"

namespace fs = std::filesystem;
using chute::parse_scene;
using chute::Scene;
using chute::test::observe_scene;
using chute::test::SceneTest;

namespace {

const char* const fig1_scene = R"(dimension = 3

[box]
size = [32.0, 400.0, 32.0]

[grains]
count = 43200
radius = 1.0
polydispersity = 0.15

[gravity]
g = 1.0

[restitution]
law = "velocity-dependent"
mu0 = 0.9
v0 = 1.4142135623730951
tc = 1e-5

[walls.x]
type = "lossy"
loss = 0.1

[walls.z]
type = "periodic"

[walls.bottom]
type = "sieve"
p = 0.1
restitution = { law = "constant", mu = 0.9 }

[walls.top]
type = "reflecting"

[run]
warmup = 1.0e3
duration = 1.0e4
seed = 1

[output]
collision_log = true

[checkpoint]
every = 100.0
)";

const char* const pair_scene = R"(dimension = 2

[box]
size = [20, 40]

[[grain]]
position = [5.0, 1.0]
velocity = [0.5, 0.0]

[[grain]]
position = [7.0, 1.0]
radius = 1

[walls.y]
type = "periodic"
)";

void expect_same(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.box, b.box);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.has_gravity, b.has_gravity);
  EXPECT_TRUE(a.restitution == b.restitution);
  for (int axis = 0; axis < 3; ++axis)
    for (int face = 0; face < 2; ++face)
      EXPECT_TRUE(a.walls[axis][face] == b.walls[axis][face]) << axis << " " << face;
  EXPECT_EQ(a.grains.has_value(), b.grains.has_value());
  if (a.grains && b.grains) {
    EXPECT_TRUE(*a.grains == *b.grains);
  }
  ASSERT_EQ(a.grain_list.size(), b.grain_list.size());
  for (std::size_t i = 0; i < a.grain_list.size(); ++i) {
    EXPECT_EQ(a.grain_list[i].position, b.grain_list[i].position);
    EXPECT_EQ(a.grain_list[i].velocity, b.grain_list[i].velocity);
    EXPECT_EQ(a.grain_list[i].radius, b.grain_list[i].radius);
  }
  EXPECT_TRUE(a.run == b.run);
  EXPECT_TRUE(a.output == b.output);
  EXPECT_EQ(a.checkpoint_every, b.checkpoint_every);
  EXPECT_TRUE(a.observe == b.observe);
}

}  // namespace

TEST_F(SceneTest, Fig1ChuteSceneGivesItsValues) {
  const std::string path = write("fig1.toml", fig1_scene);
  const Scene s = parse_scene(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.name, "fig1");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.box, (std::vector<double>{32.0, 400.0, 32.0}));
  ASSERT_TRUE(s.grains);
  EXPECT_EQ(s.grains->count, 43200);
  EXPECT_EQ(s.grains->polydispersity, 0.15);
  EXPECT_EQ(s.grains->form, chute::Polydispersity::uniform);
  EXPECT_TRUE(s.grain_list.empty());
  EXPECT_TRUE(s.has_gravity);
  EXPECT_EQ(s.g, 1.0);
  EXPECT_EQ(s.restitution.law, chute::LawKind::velocity_dependent);
  EXPECT_EQ(s.restitution.mu0, 0.9);
  EXPECT_EQ(s.restitution.v0, std::sqrt(2.0));
  EXPECT_EQ(s.restitution.exponent, 0.7);
  EXPECT_EQ(s.restitution.tc, 1e-5);
  for (int face = 0; face < 2; ++face) {
    EXPECT_EQ(s.walls[0][face].kind, chute::WallKind::lossy);
    EXPECT_EQ(s.walls[0][face].loss, 0.1);
    EXPECT_EQ(s.walls[2][face].kind, chute::WallKind::periodic);
  }
  const auto& bottom = s.walls[1][0];
  EXPECT_EQ(bottom.kind, chute::WallKind::sieve);
  EXPECT_EQ(bottom.p, 0.1);
  ASSERT_TRUE(bottom.restitution);
  EXPECT_EQ(bottom.restitution->law, chute::LawKind::constant);
  EXPECT_EQ(bottom.restitution->mu, 0.9);
  EXPECT_EQ(s.walls[1][1].kind, chute::WallKind::reflecting);
  EXPECT_FALSE(s.walls[1][1].restitution);
  EXPECT_EQ(s.run.warmup, 1000.0);
  EXPECT_EQ(s.run.duration, 10000.0);
  EXPECT_EQ(s.run.seed, 1u);
  EXPECT_TRUE(s.output.collision_log);
  EXPECT_EQ(s.checkpoint_every, 100.0);
}

TEST_F(SceneTest, AbsentSectionsKeepDefaults) {
  const Scene s = parse_scene(write("minimal.toml",
                                    "dimension = 2\n[box]\nsize = [10, 10]\n"
                                    "[grains]\ncount = 3\n"));
  const Scene defaults;
  EXPECT_FALSE(s.has_gravity);
  EXPECT_EQ(s.g, 0.0);
  EXPECT_TRUE(s.restitution == defaults.restitution);
  for (const auto& axis : s.walls)
    for (const auto& face : axis) EXPECT_TRUE(face == chute::WallSpec{});
  EXPECT_TRUE(*s.grains == (chute::GrainsSpec{.count = 3}));
  EXPECT_TRUE(s.run == defaults.run);
  EXPECT_FALSE(s.checkpoint_every);
}

TEST_F(SceneTest, ExplicitGrainsAndPeriodicY) {
  const Scene s = parse_scene(write("pair.toml", pair_scene));
  ASSERT_EQ(s.grain_list.size(), 2u);
  EXPECT_EQ(s.grain_list[0].position, (std::vector<double>{5.0, 1.0}));
  EXPECT_EQ(s.grain_list[0].velocity, (std::vector<double>{0.5, 0.0}));
  EXPECT_EQ(s.grain_list[1].velocity, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(s.grain_list[0].line, 6);
  EXPECT_EQ(s.grain_list[1].line, 10);
  EXPECT_EQ(s.box, (std::vector<double>{20.0, 40.0}));
  EXPECT_EQ(s.walls[1][0].kind, chute::WallKind::periodic);
  EXPECT_EQ(s.walls[1][1].kind, chute::WallKind::periodic);
  EXPECT_FALSE(s.grains);
}

TEST_F(SceneTest, SetOverridesApplyBeforeValidation) {
  const std::string path = write("fig1.toml", fig1_scene);
  const Scene s =
      parse_scene(path, {"walls.bottom.p=0.5", "run.seed=3", "output.collision_log=false",
                         "walls.x={ type = \"lossy\", loss = 0.3 }", "grains.form=one-sided",
                         "checkpoint.every = 7"});
  EXPECT_EQ(s.walls[1][0].p, 0.5);
  EXPECT_EQ(s.run.seed, 3u);
  EXPECT_FALSE(s.output.collision_log);
  for (int face : {0, 1}) {
    EXPECT_EQ(s.walls[0][face].kind, chute::WallKind::lossy);
    EXPECT_EQ(s.walls[0][face].loss, 0.3);
  }
  EXPECT_EQ(s.grains->form, chute::Polydispersity::one_sided);
  EXPECT_EQ(s.checkpoint_every, 7.0);

  const std::string plain = write("plain.toml",
                                  "dimension = 2\n[box]\nsize = [10, 10]\n"
                                  "[grains]\ncount = 3\n");
  const Scene quoted = parse_scene(plain, {"restitution.law=\"constant\"", "restitution.mu=0.8"});
  const Scene bare = parse_scene(plain, {"restitution.law=constant", "restitution.mu=0.8"});
  EXPECT_EQ(quoted.restitution.law, chute::LawKind::constant);
  EXPECT_TRUE(quoted.restitution == bare.restitution);
  EXPECT_EQ(bare.restitution.mu, 0.8);
  const Scene fresh = parse_scene(plain, {"gravity.g=2", "walls.bottom.restitution.law=elastic"});
  EXPECT_TRUE(fresh.has_gravity);
  EXPECT_EQ(fresh.g, 2.0);
  ASSERT_TRUE(fresh.walls[1][0].restitution);
  EXPECT_EQ(fresh.walls[1][0].restitution->law, chute::LawKind::elastic);
}

TEST_F(SceneTest, BadSetNamesSetAndKey) {
  const std::string path = write("fig1.toml", fig1_scene);
  const auto starts = [](const std::string& s, const std::string& head) {
    return s.rfind(head, 0) == 0;
  };
  EXPECT_TRUE(
      starts(error_of(path, {"walls.bottom.p=0..5"}), "--set: key 'walls.bottom.p': cannot read"));
  EXPECT_TRUE(starts(error_of(path, {"walls.bottom.p=1.5"}),
                     "--set: key 'walls.bottom.p': must be in [0, 1], got 1.5"));
  EXPECT_TRUE(starts(error_of(path, {"run.seed=1\ndimension=2"}), "--set: key 'run.seed'"));
  EXPECT_TRUE(
      starts(error_of(path, {"walls.left.type=lossy"}), "--set: key 'walls.left': unknown key"));
  EXPECT_TRUE(starts(error_of(path, {"noequals"}), "--set: 'noequals': expected key.path=value"));
  EXPECT_TRUE(starts(error_of(path, {"=3"}), "--set: '=3'"));
}

TEST_F(SceneTest, ResolvedTomlRoundTrips) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {fig1_scene, {}},
      {pair_scene, {}},
      {fig1_scene, {"grains.form=gaussian", "restitution.elastic_below=0.01", "run.shell=0.25"}},
      {pair_scene, {"walls.x.type=lossy", "walls.x.restitution={law=\"velocity-dependent\",v0=2}"}},
      {observe_scene, {}},
      {observe_scene,
       {"observe.collision_times.cutoffs=[]", "observe.snapshots.times=[10.000000001, 42]"}}};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Scene first = parse_scene(write("case.toml", cases[k].first), cases[k].second);
    const Scene again = parse_scene(write("resolved.toml", first.resolved_toml));
    SCOPED_TRACE(first.resolved_toml);
    expect_same(first, again);
    EXPECT_EQ(first.resolved_toml, again.resolved_toml);
    EXPECT_EQ(chute::to_toml(again), again.resolved_toml);
  }
  const Scene s = parse_scene(write("fig1.toml", fig1_scene));
  for (const char* key : {"placement = \"grow\"", "exponent = 0.7", "rebase_every = 100.0",
                          "overlap_tolerance = 1e-09", "[walls.top]", "[walls.z]"})
    EXPECT_NE(s.resolved_toml.find(key), std::string::npos) << key;
}

TEST_F(SceneTest, MissingFileIsInputError) {
  const std::string path = (dir_ / "absent.toml").string();
  EXPECT_EQ(error_of(path), path + ": cannot read scene file");
  EXPECT_EQ(error_of(dir_.string()), dir_.string() + ": cannot read scene file");
}

TEST_F(SceneTest, TouchingGrainsAndWallsAreAllowed) {
  const std::string touching =
      "dimension = 3\n[box]\nsize = [4, 4, 2]\n"
      "[[grain]]\nposition = [1, 1, 1]\n[[grain]]\nposition = [3, 1, 1]\n";
  EXPECT_EQ(parse_scene(write("touch.toml", touching)).grain_list.size(), 2u);
}

TEST_F(SceneTest, PackingLimitUsesTheRadiusDistribution) {
  const std::string dense = "dimension = 3\n[box]\nsize = [10, 10, 10]\n[grains]\ncount = 150\n";
  EXPECT_NO_THROW(parse_scene(write("mono.toml", dense)));
  EXPECT_NE(error_of(write("poly.toml", dense), {"grains.polydispersity=0.5"}).find("at most 0.74"),
            std::string::npos);
}

TEST(SceneRadii, LargestRadiusAndMeanPower) {
  using chute::Polydispersity;
  const auto spec = [](Polydispersity form, double delta) {
    return chute::GrainsSpec{.count = 1, .radius = 2.0, .polydispersity = delta, .form = form};
  };
  EXPECT_DOUBLE_EQ(largest_radius(spec(Polydispersity::uniform, 0.15)), 2.3);
  EXPECT_DOUBLE_EQ(largest_radius(spec(Polydispersity::one_sided, 0.15)), 2.0);
  EXPECT_DOUBLE_EQ(largest_radius(spec(Polydispersity::gaussian, 0.15)), 2.9);
  const double d = 0.3;
  EXPECT_NEAR(mean_radius_power(spec(Polydispersity::uniform, d), 2), 4.0 * (1 + d * d / 3), 1e-12);
  EXPECT_NEAR(mean_radius_power(spec(Polydispersity::uniform, d), 3), 8.0 * (1 + d * d), 1e-12);
  EXPECT_NEAR(mean_radius_power(spec(Polydispersity::one_sided, d), 2), 4.0 * (1 - d + d * d / 3),
              1e-12);
  // Variance of a standard normal truncated at +-3: 1 - 6 phi(3) / (2 Phi(3) - 1).
  const double phi3 = std::exp(-4.5) / std::sqrt(2 * std::numbers::pi);
  const double truncated_variance = 1 - 6 * phi3 / std::erf(3 / std::sqrt(2.0));
  EXPECT_NEAR(mean_radius_power(spec(Polydispersity::gaussian, 0.1), 3),
              8.0 * (1 + 3 * 0.01 * truncated_variance), 1e-9);
  EXPECT_NEAR(mean_radius_power(spec(Polydispersity::gaussian, 0.0), 3), 8.0, 1e-12);
}

TEST_F(SceneTest, MalformedScenesAreRefusedWithFileLineAndReason) {
  const fs::path corpus = fs::path(CHUTE_SOURCE_DIR) / "sim/scenes/tests/bad";
  std::size_t checked = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().extension() != ".toml") continue;
    const std::string path = entry.path().string();
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string body = text.str();
    std::smatch expect, line;
    ASSERT_TRUE(std::regex_search(body, expect, std::regex("^# expect: (.*)\n"))) << path;
    const std::string message = error_of(path);
    SCOPED_TRACE(path + "\n  message: " + message);
    EXPECT_NE(message.find(expect[1].str()), std::string::npos);
    if (std::regex_search(body, line, std::regex("# line: ([0-9]+)\n$")))
      EXPECT_EQ(message.rfind(path + ":" + line[1].str() + ": ", 0), 0u);
    else
      EXPECT_EQ(message.rfind(path + ": ", 0), 0u);
    ++checked;
  }
  EXPECT_GE(checked, 25u);
}

// Values inside every key's range that the engine cannot represent or finish are refused at
// check time, naming the key to change (a --set one or the scene's line) and why (the bounds of
// REFERENCE.md; the corpus has one file each).
TEST_F(SceneTest, UnrepresentableValuesAreRefused) {
  const std::string paper =
      (fs::path(CHUTE_SOURCE_DIR) / "sim/scenes/paper/disks_poly15.toml").string();
  const auto refused = [&](const std::string& set, const std::string& what) {
    const std::string message = error_of(paper, {set});
    EXPECT_NE(message.find(what), std::string::npos) << set << ": " << message;
  };
  refused("grains.radius=1e-300", "key 'grains.radius': grain radii must lie in [1e-06, 1e+06]");
  refused("grains.radius=1e-5", "key 'box.size': the box edge 400 spans more than 1e6");
  refused("box.size=[1e308, 400.0]", "key 'box.size': the box edge 1e+308 spans more than 1e6");
  refused("run.overlap_tolerance=1e-15", "key 'box.size': positions up to 400 are rounded to");
  refused("box.size=[1e5, 1e5]", "more than 2^28");
  refused("run.shell=1e-6", "key 'run.shell': must be >= 0.001");
  refused("grains.temperature=1e7", "key 'grains.temperature': the thermal speed");
  refused("gravity.g=1e4", "key 'gravity.g': a fall through the box");
  refused("walls.bottom.drop=1e6", "key 'walls.bottom.drop': a fall through the box");
  refused("run.rebase_every=1e-6", "key 'run.rebase_every'");
  refused("run.duration=1e10", "key 'run.duration': warmup + duration = 10000001000 is beyond 1e9");
  refused("grains.growth_rate=1e-300", "key 'grains.growth_rate': must be in [0.001, 1]");
  for (const char* face : {"bottom", "top"})
    refused(std::string("walls.") + face + "={ type = \"lossy\" }",
            std::string("key 'walls.") + face + ".type': lossy is allowed only on side faces");
  const std::string plain = write("plain.toml",
                                  "dimension = 2\n[box]\nsize = [10, 10]\n"
                                  "[grains]\ncount = 3\n");
  EXPECT_NE(error_of(plain, {"walls.y.type=lossy"}).find("lossy is allowed only on side faces"),
            std::string::npos);
  EXPECT_NO_THROW(
      parse_scene(plain, {"walls.x.type=lossy", "run.shell=1", "grains.growth_rate=1"}));
}

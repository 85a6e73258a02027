// The two overlap counters of a pair collision (Counters, /run): `collide_now` counts the
// predictions that set a collision at once for a pair found overlapping and approaching (the
// collide-now rule), `overlapping` the collisions whose centres, at the predicted time, are
// closer than contact by round-off. A pair placed 1e-12 a inside contact and approaching collides
// at once (both counters 1); one approaching from afar collides without the rule; one overlapping
// but receding never collides. The registry of core/counters.hpp: each name once, and each
// name /run gets in docs/output.md's table of /run.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "helpers.hpp"

namespace chute {
namespace {

template <int D>
Vec<D> at(double x, double y) {
  Vec<D> r = Vec<D>::Constant(10.0);
  r[0] = x;
  r[1] = y;
  return r;
}

template <int D>
Counters pair_run(double gap, double vx) {
  const World<D> w = test::box_world<D>(Vec<D>::Constant(20.0));
  test::Grains<D> g;
  Vec<D> v = Vec<D>::Zero();
  v[0] = vx;
  g.add(at<D>(9.0, 10.0), v, 1.0).add(at<D>(11.0 + gap, 10.0), -v, 1.0);
  Engine<D, Mode::free> e(w, g.s);
  e.run_until(1.0);
  return e.counters;
}

template <int D>
void counters() {
  const Counters now = pair_run<D>(-1e-12, 1.0);
  EXPECT_EQ(now.collisions, 1);
  EXPECT_EQ(now.collide_now, 1);
  EXPECT_EQ(now.overlapping, 1);
  const Counters apart = pair_run<D>(0.5, 1.0);
  EXPECT_EQ(apart.collisions, 1);
  EXPECT_EQ(apart.collide_now, 0);
  const Counters receding = pair_run<D>(-1e-12, -1.0);
  EXPECT_EQ(receding.collisions, 0);
  EXPECT_EQ(receding.collide_now, 0);
}

TEST(Counters, CollideNowAndOverlapping2D) { counters<2>(); }
TEST(Counters, CollideNowAndOverlapping3D) { counters<3>(); }

}  // namespace
}  // namespace chute

namespace chute {
namespace {

TEST(Counters, RegistryNamesAreUniqueAndDocumented) {
  std::ifstream f(std::string(CHUTE_SOURCE_DIR) + "/docs/output.md");
  std::stringstream text;
  text << f.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty());
  std::set<std::string> seen;
  for (const CounterEntry& e : kCounters) {
    const std::string name(e.name);
    EXPECT_TRUE(seen.insert(name).second) << name;
    EXPECT_EQ((e.count != nullptr) + (e.value != nullptr), 1) << name;
    if (e.kind == CounterKind::internal) continue;
    EXPECT_NE(doc.find("| `" + name + "`"), std::string::npos) << name << " not in output.md";
    if (e.kind == CounterKind::both)
      EXPECT_NE(doc.find("| `measured_" + name + "`"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace chute

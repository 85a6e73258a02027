// Preparation of a scene's grains: the thin slab of spheres in 2D at the smoke scale (8a x 100a,
// 169 spheres, 15% polydispersity), where random placement at the usual starting scale finds no
// spot for the last grains, is placed at a smaller scale and grown: all grains, no overlap.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace chute {
namespace {

TEST(Prepare, ThinSlabOfSpheresIsPlacedAndGrown) {
  const Scene sc = parse_scene(test::scene_path("paper/spheres2d_poly15.toml"),
                               {"box.size=[8.0,100.0,2.3023]", "grains.count=169"});
  const World<3> w = build_world<3>(sc);
  const State<3> s = initial_state<3>(sc, w);
  ASSERT_EQ(s.size(), 169);
  double worst = 0.0;  // largest overlap, a
  for (int i = 0; i < s.size(); ++i)
    for (int j = i + 1; j < s.size(); ++j) {
      Vec<3> d = s.r[j] - s.r[i];
      for (int a = 0; a < 3; ++a) d[a] -= w.L[a] * std::nearbyint(d[a] * w.inv_period[a]);
      worst = std::max(worst, s.radius[i] + s.radius[j] - d.norm());
    }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace chute

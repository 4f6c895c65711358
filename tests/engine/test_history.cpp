// Tangential contact history: it survives neighbour-list rebuilds and the periodic wrap.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace packsim {
namespace {

const std::vector<Override> kFriction = {{"forces.particle.normal", "true"},
                                         {"forces.particle.tangential", "true"},
                                         {"time_step.value_s", "2e-7"}};

// Two 1 mm spheres touching along x, closing at 1e-3 m/s (a Hertz contact of ≈ 2000 steps
// of 2e-7 s) while sliding past each other in y slowly enough to stay in partial slip, the
// pair drifting along x at `drift` m/s (Galilean: the contact does not see the drift).
Particles sliding_pair(const Scene& s, double x0, double drift) {
  const double d = s.diameter_m, R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  p.add(Vec3(x0, 0.5 * L, 0.5 * L), R, 2500.0, Vec3(drift + 5e-4, 2e-5, 0));
  p.add(Vec3(x0 + d, 0.5 * L, 0.5 * L), R, 2500.0, Vec3(drift - 5e-4, -2e-5, 0));
  return p;
}

TEST(History, SurvivesARebuildBitForBit) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-3), kFriction);
  const double L = s.width_diameters * s.diameter_m;
  Simulation a(s, sliding_pair(s, 0.3 * L, 0.0)), b(s, sliding_pair(s, 0.3 * L, 0.0));
  for (int k = 0; k < 200; ++k) {
    a.step();
    b.step();
  }
  const Vec3 before = *a.pair_history(0, 1);
  ASSERT_GT(before.norm(), 0.0);
  const auto builds = a.pairs().builds;
  a.rebuild();
  ASSERT_EQ(a.pairs().builds, builds + 1);
  ASSERT_NE(a.pair_history(0, 1), nullptr);
  EXPECT_EQ(*a.pair_history(0, 1), before);  // exact: carried by key, nothing recomputed
  for (int k = 0; k < 200; ++k) {
    a.step();
    b.step();
  }
  // Nothing wrapped, so the rebuild changed no number: the runs agree to the bit.
  EXPECT_EQ(*a.pair_history(0, 1), *b.pair_history(0, 1));
  EXPECT_EQ(a.particles().position[0], b.particles().position[0]);
  EXPECT_EQ(a.state_hash(), b.state_hash());
}

TEST(History, SurvivesThePeriodicWrap) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-3), kFriction);
  const double d = s.diameter_m, L = s.width_diameters * d;
  // `wrap` starts with particle 1 at x = L − 0.2 d, drifting across x = L at 5 m/s (particle
  // 0 follows after 1.2 d, 1200 steps); `inside` is the same pair half a box away.
  Simulation wrap(s, sliding_pair(s, L - 1.2 * d, 5.0)), inside(s, sliding_pair(s, 0.3 * L, 5.0));
  bool crossed = false;
  for (int k = 0; k < 1500; ++k) {
    wrap.step();
    inside.step();
    if (k % 50 == 49) {
      const Vec3 before = *wrap.pair_history(0, 1);
      wrap.rebuild();  // wraps x into [0, L) and rebuilds the list
      EXPECT_EQ(*wrap.pair_history(0, 1), before) << "step " << k;
      crossed = crossed || wrap.particles().image_x[1] == 1;
    }
  }
  ASSERT_TRUE(crossed) << "particle 1 never crossed x = L";
  ASSERT_EQ(wrap.particles().image_x[0], 1) << "both particles should have wrapped";
  const Vec3 hw = *wrap.pair_history(0, 1), hi = *inside.pair_history(0, 1);
  ASSERT_GT(hi.norm(), 0.0);
  // The wrapped pair sees x − L instead of x: rounding of the positions (1e-16 L ≈ 1e-18 m
  // against an overlap of 1e-6 m) is all that differs, so ξ_s agrees to 1e-9 relative.
  EXPECT_NEAR((hw - hi).norm() / hi.norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace packsim

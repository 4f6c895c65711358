// The paper's coarse bed: 1024 spheres of 1000 µm settle to a porosity in [0.36, 0.42],
// later than the progress line's estimate of the earliest rest time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scene/initial_state.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

TEST(Bed, CoarseBedSettlesToRandomPackingPorosity) {
  // The paper's scene without van der Waals (F_v/m g = 0.21 at 1 mm: it would not change the
  // coarse packing much, and the test is about the bed, not cohesion).
  Scene s = load_scene(std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml",
                       {{"forces.particle.van_der_waals", "false"}, {"forces.floor.van_der_waals", "false"}});
  resolve_scene(s);
  Simulation sim(s, initial_column(s));
  const RunSummary r = sim.run();
  EXPECT_EQ(r.stop_reason, "settled");
  const Particles& p = sim.particles();
  const double d = s.diameter_m, L = s.width_diameters * d;
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z() + p.radius[i]);
  // Central slab: 2 d above the floor to 2 d below the highest sphere top (exact sphere–slab
  // volumes). Random close 0.36, random loose 0.40-0.45; the paper's poured bed 0.378.
  const double porosity = 1.0 - testing::slab_solid_fraction(p, L, 2.0 * d, top - 2.0 * d);
  RecordProperty("porosity", std::to_string(porosity));
  RecordProperty("steps", std::to_string(r.steps));
  std::printf("coarse bed: porosity %.4f, %lld steps, %.3f s simulated, %.1f s wall, %.1f ns/particle-step\n",
              porosity, static_cast<long long>(r.steps), r.simulated_time_s, r.wall_time_s,
              1e9 / r.particle_steps_per_s);
  EXPECT_GE(porosity, 0.36);
  EXPECT_LE(porosity, 0.42);
  // The progress line's "least time left" is meant as an underestimate of the settling time.
  const double earliest = earliest_rest_time_s(s);
  EXPECT_GT(earliest, 0.05);  // the 5 sqrt(d/g) = 0.050 s window alone
  EXPECT_LT(earliest, r.simulated_time_s);
}

TEST(Bed, EarliestRestTimeIsTheColumnsFallPlusOneWindow) {
  Scene s = load_scene(std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml", {});
  resolve_scene(s);
  // H = 1024 (π/6) d / (0.06 · 100) = 89.36 d; densest bed 89.36 · 0.06 / 0.64 = 8.38 d;
  // fall 89.36 − 8.38 − 1 = 79.98 d = 0.07998 m: sqrt(2 · 0.07998 / 9.81) = 0.12770 s,
  // + window 5 sqrt(1e-3 / 9.81) = 0.05048 s.
  EXPECT_NEAR(earliest_rest_time_s(s), 0.12770 + 0.05048, 2e-4);
  s.gravity = false;
  EXPECT_EQ(earliest_rest_time_s(s), 0.0);
}

}  // namespace
}  // namespace packsim

namespace packsim {
namespace {

// initial.random_speed_m_s: every particle at that speed, directions isotropic (the mean
// velocity of N unit vectors is ~1/sqrt(N)), and the positions of the seed unchanged.
TEST(Bed, RandomInitialSpeedKeepsPositionsAndIsIsotropic) {
  const std::string yaml = testing::isolated_yaml(1e-4);
  const Particles rest = initial_column(testing::resolved_scene(yaml, {{"particles.count", "1024"}}));
  const Particles moving = initial_column(testing::resolved_scene(
      yaml, {{"particles.count", "1024"}, {"initial.random_speed_m_s", "0.01"}}));
  ASSERT_EQ(rest.size(), 1024u);
  ASSERT_EQ(rest.size(), moving.size());
  Vec3 mean = Vec3::Zero();
  for (std::size_t k = 0; k < rest.size(); ++k) {
    EXPECT_EQ(rest.position[k], moving.position[k]);
    EXPECT_EQ(rest.velocity[k], Vec3::Zero());
    EXPECT_NEAR(moving.velocity[k].norm(), 0.01, 1e-15);
    mean += moving.velocity[k] / 0.01;
  }
  mean /= static_cast<double>(rest.size());
  EXPECT_LT(mean.norm(), 4.0 / std::sqrt(static_cast<double>(rest.size())));
}

}  // namespace
}  // namespace packsim

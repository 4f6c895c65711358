// van_der_waals.far_update_interval_steps (k): the far pairs' Eq. 8 is re-evaluated on steps
// that are multiples of k and after every list build, held in between; k = 1 is exact. A
// held force must be exactly the one of its update step, a list build must never count a pair
// twice, and a checkpoint between updates must continue to the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "forces/van_der_waals.hpp"
#include "scene/initial_state.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

// Two 1 µm spheres on the x axis at `gap`, approaching each other at `speed` each. Only the
// van der Waals and normal laws act (no gravity, no floor), so the force on 0 is Eq. 8 alone
// while the gap is open. At 1 µm the auto cut-off gap is 1.73 µm and the skin 0.1 µm: pairs
// with gaps between are far pairs.
struct Approach {
  Scene scene;
  VanDerWaals vdw;
  double R;
};

Approach approach_scene(std::int64_t interval) {
  Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6),
                                    {{"forces.particle.normal", "true"},
                                     {"forces.particle.van_der_waals", "true"},
                                     {"time_step.value_s", "2e-9"},
                                     {"van_der_waals.far_update_interval_steps", std::to_string(interval)}});
  return {s, VanDerWaals{s.material.hamaker_j, s.material.min_separation_m, *s.vdw_cutoff_gap_m},
          0.5 * s.diameter_m};
}

Particles approaching_pair(const Scene& s, double gap, double speed) {
  const double d = s.diameter_m, R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  p.add(Vec3(0.5 * L - R - 0.5 * gap, 0.5 * L, 0.5 * L), R, s.material.density_kg_m3);
  p.add(Vec3(0.5 * L + R + 0.5 * gap, 0.5 * L, 0.5 * L), R, s.material.density_kg_m3);
  p.velocity[0] = Vec3(speed, 0.0, 0.0);
  p.velocity[1] = Vec3(-speed, 0.0, 0.0);
  return p;
}

double gap_of(const Simulation& sim, double R) {
  return (sim.particles().position[1] - sim.particles().position[0]).norm() - 2.0 * R;
}

// The force on particle 0 after step n is Eq. 8 at the gap of the last update step: n itself
// when n is a multiple of k (or the list was rebuilt in step n), else the multiple before it.
// The gaps are formed from positions of 5e-6 m (ulp 9e-22 m) against gaps ≥ 1e-8 m: 1e-9
// relative is rounding; the approach at 0.05 m/s each changes the force by ≈ 4e-4 a step, so
// holding (or not holding) is seen 10^5 times over the tolerance.
TEST(FarInterval, TheHeldForceIsExactlyTheLastUpdatesForce) {
  const std::int64_t k = 5;
  const Approach a = approach_scene(k);
  Simulation sim(a.scene, approaching_pair(a.scene, 1.0e-6, 0.05));
  ASSERT_LT(1.0e-6, *a.scene.vdw_cutoff_gap_m);
  ASSERT_EQ(sim.pair_history(0, 1), nullptr) << "the test needs a far pair";
  ASSERT_TRUE(sim.pair_listed(0, 1));
  double update_gap = gap_of(sim, a.R);
  int held = 0;
  for (int n = 1; n <= 40; ++n) {
    const std::int64_t builds = sim.pairs().builds;
    sim.step();
    const double now = gap_of(sim, a.R);
    if (n % k == 0 || sim.pairs().builds != builds) update_gap = now;
    const double expected = a.vdw.pair(a.R, a.R, update_gap);
    EXPECT_NEAR(sim.particles().force[0].x() / expected, 1.0, 1e-9) << "step " << n;
    if (n % k != 0) {
      ++held;
      // It is really held: the exact force at this step is measurably different.
      EXPECT_GT(std::abs(a.vdw.pair(a.R, a.R, now) / expected - 1.0), 1e-5) << "step " << n;
    }
  }
  EXPECT_EQ(held, 32);
}

// Interval 1 is the every-step sum: the force follows the gap at every step.
TEST(FarInterval, IntervalOneIsExactAtEveryStep) {
  const Approach a = approach_scene(1);
  Simulation sim(a.scene, approaching_pair(a.scene, 1.0e-6, 0.05));
  for (int n = 1; n <= 20; ++n) {
    sim.step();
    EXPECT_NEAR(sim.particles().force[0].x() / a.vdw.pair(a.R, a.R, gap_of(sim, a.R)), 1.0, 1e-9) << n;
  }
}

// With k far beyond the run, only list builds update the far sum. The pair starts far (gap
// 1.5 skins) and closes at 0.05 m/s each: each sphere moves half a skin (a rebuild) in ≈ 500
// steps, after which the pair is a near one, evaluated every step by the pair kernel. A held
// far value that still counted it would double the force.
TEST(FarInterval, AListBuildRefreshesTheSumAndNeverCountsAPairTwice) {
  const Approach a = approach_scene(1000000);
  const double skin = a.scene.skin_diameters * a.scene.diameter_m;
  Simulation sim(a.scene, approaching_pair(a.scene, 1.5 * skin, 0.05));
  ASSERT_EQ(sim.pair_history(0, 1), nullptr);
  bool became_near = false;
  for (int n = 1; n <= 1200 && gap_of(sim, a.R) > 0.1 * skin; ++n) {
    const std::int64_t builds = sim.pairs().builds;
    sim.step();
    const bool near = sim.pair_history(0, 1) != nullptr;
    became_near = became_near || near;
    if (near || sim.pairs().builds != builds) {
      EXPECT_NEAR(sim.particles().force[0].x() / a.vdw.pair(a.R, a.R, gap_of(sim, a.R)), 1.0, 1e-9)
          << "step " << n << (near ? " (near pair)" : " (far pair, list just rebuilt)");
    }
  }
  EXPECT_TRUE(became_near);
  EXPECT_GT(sim.pairs().builds, 1);
}

// A checkpoint between two updates carries the held sum: the resumed run gives the same bits
// as the unbroken one (a 1 µm column, where most listed pairs are far ones).
TEST(FarInterval, ACheckpointBetweenUpdatesResumesToTheSameBits) {
  const Scene s = testing::resolved_scene(
      "particles: {diameter_m: 1.0e-6, count: 300}\nbox: {width_diameters: 6}\n"
      "initial: {porosity: 0.7}\nend: {max_time_s: 2.0e-8}\n",
      {{"van_der_waals.far_update_interval_steps", "7"}});
  const std::string path = ::testing::TempDir() + "/far-interval.ckpt";
  Simulation a(s, initial_column(s));
  a.run({}, [&](const Simulation& sim) {
    if (sim.steps() == 1503) write_checkpoint(path, sim);  // 1503 = 7 × 214 + 5: mid-interval
  });
  ASSERT_GT(a.steps(), 1600);
  Simulation b = read_checkpoint(path, s);
  EXPECT_EQ(b.steps(), 1503);
  b.run();
  EXPECT_EQ(b.state_hash(), a.state_hash());
  // And the interval matters here: the exact (k = 1) run of the same scene ends elsewhere.
  const Scene exact = testing::resolved_scene(
      "particles: {diameter_m: 1.0e-6, count: 300}\nbox: {width_diameters: 6}\n"
      "initial: {porosity: 0.7}\nend: {max_time_s: 2.0e-8}\n", {});
  Simulation c(exact, initial_column(exact));
  c.run();
  EXPECT_NE(c.state_hash(), a.state_hash());
}

TEST(FarInterval, BadIntervalsAreRefusedNamingTheKey) {
  for (const std::string bad : {"0", "-3", "2.5", "often", "2000000"}) {
    try {
      testing::resolved_scene("", {{"van_der_waals.far_update_interval_steps", bad}});
      ADD_FAILURE() << bad << " accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("van_der_waals.far_update_interval_steps"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace packsim

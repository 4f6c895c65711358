// A sphere rolling on the floor: deceleration −(5/7) μ_r g, and ω never reverses.
#include <gtest/gtest.h>

#include <cmath>

#include "forces/hertz_normal.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

// Rolling without slip along +x: v = ω_y R. Forces and torques about the centre:
//   m dv/dt = F                   (F: tangential contact force on the ball, along x)
//   I dω/dt = −R F − μ_r R m g    (contact point at −R ẑ: (−R ẑ) × F x̂ = −R F ŷ;
//                                  Eq. 7 rolling torque −μ_r R |F_n| ω̂ with |F_n| = m g)
// No slip, dv/dt = R dω/dt, with I = (2/5) m R²:
//   (2/5) m dv/dt = −F − μ_r m g = −m dv/dt − μ_r m g   ⇒   dv/dt = −(5/7) μ_r g.
// The friction needed, F = −(2/7) μ_r m g, is far below μ m g: the spring sticks.
TEST(Rolling, DeceleratesAtFiveSeventhsMuRG) {
  Scene s = testing::resolved_scene(
      testing::isolated_yaml(1e-3),
      {{"particles.count", "1"}, {"box.floor", "true"}, {"forces.gravity", "true"},
       {"forces.floor.normal", "true"}, {"forces.floor.tangential", "true"}, {"forces.floor.rolling", "true"}});
  const double d = s.diameter_m, R = 0.5 * d, L = s.width_diameters * d, g = s.gravity_m_s2;
  const double m = testing::sphere_mass(s), mu_r = s.material.rolling_friction;
  const HertzDashpot hertz{s.material.contact_modulus_pa(), 0.0, false};
  const double xi = hertz.overlap_under_load(m * g, R);  // start at the static overlap
  const double v0 = 0.01;
  Particles p;
  p.add(Vec3(0.5 * L, 0.5 * L, R - xi), R, 2500.0, Vec3(v0, 0, 0), Vec3(0, v0 / R, 0));
  Simulation sim(s, p);
  const double a = -5.0 / 7.0 * mu_r * g;
  const double dt = sim.time_step_s();
  const auto steps_for = [&](double t) { return static_cast<long>(std::llround(t / dt)); };
  const double t1 = 0.05, t2 = 0.45;
  double v1 = 0.0, w_min = 1e300;
  for (long k = 1; k <= steps_for(t2); ++k) {
    sim.step();
    w_min = std::min(w_min, sim.particles().angular_velocity[0].y());
    if (k == steps_for(t1)) v1 = sim.particles().velocity[0].x();
  }
  const double v2 = sim.particles().velocity[0].x();
  // The tangential spring (undamped in Eq. 6) rings about its load with velocity amplitude
  // F/√(k_t m_t) ≈ 1.3e-6 m/s after the rolling torque switches on: at most 2.6e-6 m/s of
  // the 5.6e-3 m/s change measured here, 5e-4 relative; 2e-3 allows 4×.
  EXPECT_NEAR((v2 - v1) / (t2 - t1) / a, 1.0, 2e-3);
  EXPECT_GE(w_min, 0.0);
  // Run on until it stops: the brake may bring ω to zero but never past it.
  const long stop = steps_for(1.2 * v0 / -a);
  for (long k = 0; k < stop - steps_for(t2); ++k) {
    sim.step();
    ASSERT_GE(sim.particles().angular_velocity[0].y(), 0.0) << "ω reversed at t = " << sim.time_s();
  }
  EXPECT_EQ(sim.particles().angular_velocity[0].y(), 0.0) << "stopped rolling";
  EXPECT_LT(std::abs(sim.particles().velocity[0].x()), 1e-4 * v0);
}

}  // namespace
}  // namespace packsim

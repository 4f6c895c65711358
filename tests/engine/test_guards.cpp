// Conservation through the periodic wrap, and the instability guard.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "initial_state.hpp"
#include "random.hpp"
#include "stability.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

// 40 spheres in a 4 d × 4 d periodic box, no floor, no gravity, every pair law on, random
// velocities of up to 0.5 m/s: many collisions, many of them across the periodic boundaries.
TEST(Guards, PeriodicWrapConservesMomentum) {
  const Scene s = testing::resolved_scene(
      "particles: {count: 40}\nbox: {width_diameters: 4.0, floor: false}\ninitial: {porosity: 0.7}\n"
      "forces: {gravity: false}\n");
  Particles p = initial_column(s);
  std::mt19937_64 rng(7);
  for (auto& v : p.velocity) v = 1.0 * Vec3(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
  Simulation sim(s, p);
  auto momentum = [&] {
    Vec3 P = Vec3::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i) {
      P += sim.particles().mass[i] * sim.particles().velocity[i];
      scale += sim.particles().mass[i] * sim.particles().velocity[i].norm();
    }
    return std::make_pair(P, scale);
  };
  const auto [P0, scale] = momentum();
  std::int64_t contacts = 0;
  for (int k = 0; k < 40000; ++k) {
    sim.step();
    contacts += sim.last_stats().contacts;
  }
  int wraps = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    wraps += std::abs(sim.particles().image_x[i]) + std::abs(sim.particles().image_y[i]);
  ASSERT_GT(wraps, 10);
  ASSERT_GT(contacts, 1000);
  // Pair forces are exactly antisymmetric; only the summation order per particle differs, so
  // each step loses ≈ 1e-16 of the contact impulses: 1e-12 of the momentum scale is ample.
  // Rolling friction is a per-particle torque and does not touch linear momentum.
  const auto [P1, unused] = momentum();
  EXPECT_LT((P1 - P0).norm(), 1e-12 * scale);
}

// Head-on pair with a step 20 times the elastic limit: caught, and the message names the remedy.
TEST(Guards, TooLargeTimeStepIsCaught) {
  Scene s = testing::resolved_scene(testing::isolated_yaml(1e-3), {{"forces.particle.normal", "true"}});
  const double limit = *s.time_step_s / s.safety_factor;  // the elastic limit itself
  s.time_step_s = 20.0 * limit;
  const double d = s.diameter_m, R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  p.add(Vec3(0.5 * L - 0.6 * d, 0.5 * L, 0.5 * L), R, 2500.0, Vec3(1.0, 0, 0));
  p.add(Vec3(0.5 * L + 0.6 * d, 0.5 * L, 0.5 * L), R, 2500.0, Vec3(-1.0, 0, 0));
  Simulation sim(s, p);
  try {
    for (int k = 0; k < 100000; ++k) sim.step();
    FAIL() << "the unstable step was not caught";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("time_step.value_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("time_step.safety_factor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace packsim

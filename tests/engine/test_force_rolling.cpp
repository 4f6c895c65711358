// Tests of the rolling-friction magnitude of Eq. 7 (engine/forces/rolling_friction.hpp):
// |T_r| = μ_r R_i |F_n|, the arm μ_r R_i with R_i the particle's own radius (not R̄; docs/model.md, "Lessons from other DEM codes"
// names the factor-2 confusion this avoids). The direction (−ω̂_i) and the no-reversal brake
// belong to the integrator and are tested with it (a sphere rolling on the floor).
#include <gtest/gtest.h>

#include "forces/material.hpp"
#include "forces/rolling_friction.hpp"

namespace packsim {
namespace {

// One product of three doubles: two roundings, ≤ 2.2e-16 relative; 1e-15.
constexpr double kProductRelTol = 1e-15;

TEST(ForceRolling, MagnitudeIsMuRTimesOwnRadiusTimesNormalForce) {
  const Material mat;
  const RollingFriction law{mat.rolling_friction};
  // Table I: μ_r = 0.002; a 1 mm sphere under a 1e-5 N normal force: 0.002·5e-4·1e-5 = 1e-11.
  EXPECT_NEAR(law.torque_magnitude(5e-4, 1e-5) / 1e-11, 1.0, kProductRelTol);
  for (double r : {5e-7, 5e-5, 5e-4}) {
    for (double fn : {1e-12, 3.3e-7, 2.0}) {
      EXPECT_NEAR(law.torque_magnitude(r, fn) / (0.002 * r * fn), 1.0, kProductRelTol);
    }
  }
}

TEST(ForceRolling, UsesOwnRadiusNotEffectiveRadius) {
  // Two unequal spheres in contact feel different torques from the same |F_n|, in the
  // ratio of their own radii; with R̄ they would be equal.
  const RollingFriction law{0.002};
  const double ri = 5e-4, rj = 1e-4, fn = 1e-4;
  EXPECT_NEAR(law.torque_magnitude(ri, fn) / law.torque_magnitude(rj, fn), ri / rj, 1e-14);
  // A particle on the floor: R_i (the floor's R̄ is also R_i, so nothing differs there), and
  // for equal spheres the arm is R, twice R̄ = R/2.
  EXPECT_NEAR(law.torque_magnitude(ri, fn) / (0.002 * (0.5 * ri) * fn), 2.0, 1e-14);
}

TEST(ForceRolling, ZeroWithoutLoadOrCoefficient) {
  EXPECT_EQ(RollingFriction{0.002}.torque_magnitude(5e-4, 0.0), 0.0);
  EXPECT_EQ(RollingFriction{0.0}.torque_magnitude(5e-4, 1.0), 0.0);
}

TEST(ForceRolling, LinearInNormalForce) {
  // The torque is set by |F_n|: the caller passes a magnitude (a tensile dashpot F_n is
  // passed as |F_n|), so it is never negative, and it doubles with the load.
  const RollingFriction law{0.002};
  EXPECT_NEAR(law.torque_magnitude(5e-4, 2e-5), 2.0 * law.torque_magnitude(5e-4, 1e-5), 1e-27);
  EXPECT_GT(law.torque_magnitude(5e-4, 1e-5), 0.0);
}

}  // namespace
}  // namespace packsim

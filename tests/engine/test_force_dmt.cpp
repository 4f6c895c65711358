// Tests of the DMT-type adhesive normal law (engine/forces/dmt_normal.hpp, forces.normal_law:
// dmt) against its closed forms, through the scalar path (pair_forces) the engine uses for
// the floor and the diagnostics; the lanes against it bit for bit are in test_pair_kernel.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kernels/interactions.hpp"
#include "test_support.hpp"
#include "scene/time_step.hpp"

namespace packsim {
namespace {

constexpr double kDiameter = 1e-6;

Scene dmt_scene(std::vector<Override> extra = {}) {
  extra.push_back({"forces.normal_law", "dmt"});
  return testing::resolved_scene(testing::isolated_yaml(kDiameter), extra);
}

// Two equal spheres along z, overlap ξ (negative: a gap), at rest.
ContactGeometry at_rest(const Scene& s, double overlap_m) {
  const double R = 0.5 * s.diameter_m;
  ContactGeometry g;
  g.normal = Vec3::UnitZ();
  g.overlap_m = overlap_m;
  g.gap_m = -overlap_m;
  g.radius_i_m = g.radius_j_m = R;
  g.effective_radius_m = 0.5 * R;
  g.effective_mass_kg = 0.5 * testing::sphere_mass(s);
  g.relative_velocity = Vec3::Zero();
  g.normal_velocity = 0.0;
  g.tangential_velocity = Vec3::Zero();
  return g;
}

// The normal force on i along n̂ (> 0 pushes apart), N.
double normal_force(const Scene& s, double overlap_m, unsigned flags = kNormal) {
  Vec3 xi = Vec3::Zero();
  const PairForces f = pair_forces(flags, false, make_laws(s), at_rest(s, overlap_m), xi, 0.0);
  return (f.normal + f.tangential + f.vdw).z();
}

double pull_off(const Scene& s) {  // H_a R̄ / (6 h_min²), R̄ = R/2
  const double h = s.material.min_separation_m;
  return s.material.hamaker_j * (0.25 * s.diameter_m) / (6.0 * h * h);
}

double equilibrium_overlap(const Scene& s) {  // Hertz = F_pull
  const double E = s.material.contact_modulus_pa(), rbar = 0.25 * s.diameter_m;
  return std::pow(1.5 * pull_off(s) / (E * std::sqrt(rbar)), 2.0 / 3.0);
}

TEST(ForceDmt, PullOffAtTouchIsEq8AtContact) {
  const Scene s = dmt_scene();
  const double f_pull = pull_off(s);
  ASSERT_GT(f_pull, 0.0);
  // At first touch Hertz is nothing yet: the force is the pull-off alone.
  const double xi = 1e-6 * equilibrium_overlap(s);
  EXPECT_NEAR(normal_force(s, xi), -f_pull, 1e-8 * f_pull);
  // Eq. 8 at h_min: the same force up to its small-gap limit, O(h_min / R).
  const VanDerWaals vdw{s.material.hamaker_j, s.material.min_separation_m, kInfinity};
  const double r = 0.5 * s.diameter_m;
  EXPECT_NEAR(f_pull / vdw.pair_magnitude(r, r, s.material.min_separation_m), 1.0,
              4.0 * s.material.min_separation_m / r);
}

TEST(ForceDmt, NoForceApart) {
  const Scene s = dmt_scene();
  EXPECT_EQ(normal_force(s, -1e-12), 0.0);
  EXPECT_EQ(normal_force(s, -1e-9, kNormal | kTangential | kRolling), 0.0);
}

TEST(ForceDmt, EquilibriumOverlapIsTheClosedForm) {
  const Scene s = dmt_scene();
  const double xi = equilibrium_overlap(s), f_pull = pull_off(s);
  EXPECT_NEAR(normal_force(s, xi), 0.0, 1e-12 * f_pull);
  EXPECT_LT(normal_force(s, 0.99 * xi), 0.0);  // held together below it
  EXPECT_GT(normal_force(s, 1.01 * xi), 0.0);  // pushed apart above it
}

// The energy to pull a contact at rest apart from ξ_eq, ∫₀^ξeq (F_pull − F_Hertz) dξ =
// (3/5) F_pull ξ_eq, by Simpson's rule on the law's force.
TEST(ForceDmt, SeparationEnergyIsThreeFifthsOfPullTimesOverlap) {
  const Scene s = dmt_scene();
  const double xi = equilibrium_overlap(s), f_pull = pull_off(s);
  const int n = 2000;
  const double h = xi / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    const double at = k == 0 ? 1e-30 : k * h;  // ξ = 0 itself is apart: the limit from inside
    sum += w * -normal_force(s, at);
  }
  EXPECT_NEAR(sum * h / 3.0, 0.6 * f_pull * xi, 1e-6 * f_pull * xi);
}

// The friction load reads the pull-off as it reads |F_v| in contact.
TEST(ForceDmt, FrictionLoadTakesThePullOffAsTheContactsAttraction) {
  const unsigned flags = kNormal | kTangential | kRolling;
  for (const char* mode : {"eq5", "elastic_plus_vdw", "net"}) {
    SCOPED_TRACE(mode);
    const Scene s = dmt_scene({{"forces.friction_load", mode}});
    const double xi = equilibrium_overlap(s), f_pull = pull_off(s);
    Vec3 h = Vec3::Zero();
    const double load = pair_forces(flags, false, make_laws(s), at_rest(s, xi), h, 0.0).normal_abs;
    const double expected = std::string(mode) == "eq5" ? f_pull : std::string(mode) == "net" ? 0.0 : 2.0 * f_pull;
    EXPECT_NEAR(load, expected, 1e-9 * f_pull);
  }
}

TEST(ForceDmt, TimeStepDesignOverlapHoldsTheEquilibriumOverlap) {
  const Scene s = dmt_scene({{"forces.particle.normal", "true"}});
  const TimeStepLimits l = time_step_limits(s);
  EXPECT_NEAR(l.vdw_overlap_m / equilibrium_overlap(s), 1.0, 1e-12);
  EXPECT_GE(l.design_overlap_m, l.vdw_overlap_m);
  EXPECT_TRUE(std::isfinite(l.normal_elastic_s));
}

TEST(ForceDmt, SceneRefusesVanDerWaalsAndTheImplicitScheme) {
  const auto message = [](std::vector<Override> sets) -> std::string {
    try {
      dmt_scene(std::move(sets));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  };
  const std::string both = message({{"forces.particle.van_der_waals", "true"}});
  EXPECT_NE(both.find("forces.particle.van_der_waals"), std::string::npos) << both;
  EXPECT_NE(both.find("forces.floor.van_der_waals"), std::string::npos) << both;
  EXPECT_NE(message({{"forces.floor.van_der_waals", "true"}}), "");
  EXPECT_NE(message({{"integrator.scheme", "implicit_dashpot"}}).find("explicit only"), std::string::npos);
  EXPECT_EQ(message({}), "");
}

}  // namespace
}  // namespace packsim

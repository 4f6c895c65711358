// Tests of the linear spring–dashpot normal law (engine/forces/linear_normal.hpp); its
// collision through the engine against the closed form is in test_collision.cpp.
#include <gtest/gtest.h>

#include "forces/linear_normal.hpp"
#include "test_support.hpp"
#include "scene/time_step.hpp"

namespace packsim {
namespace {

TEST(ForceLinear, TermsAreTheSpringAndTheDashpot) {
  const LinearSpringDashpot law{2.0e3, 0.5};
  const NormalTerms<double> t = law.terms(1e-6, -0.1);
  EXPECT_EQ(t.stiffness, 2.0e3);
  EXPECT_EQ(t.elastic, 2.0e3 * 1e-6);
  EXPECT_EQ(t.damping, 0.5 * 0.1);  // approaching (v·n̂ < 0): pushes apart
  EXPECT_EQ(t.dashpot, 0.5);
  EXPECT_EQ(law.overlap_under_load(4.0), 2e-3);
}

// The time step follows the law's stiffness: the normal elastic limit is √(m*/k_n), and the
// design overlap the linear impact's v √(m*/k_n).
TEST(ForceLinear, TimeStepLimitsUseTheLinearStiffness) {
  const double d = 1e-3, k = 5e3;
  Scene s = testing::resolved_scene(testing::isolated_yaml(d),
                                    {{"forces.particle.normal", "true"}, {"forces.normal_law", "linear"},
                                     {"forces.linear_normal.stiffness_n_m", "5000"}});
  const TimeStepLimits l = time_step_limits(s);
  const double mstar = 0.5 * testing::sphere_mass(s);
  EXPECT_NEAR(l.normal_elastic_s / std::sqrt(mstar / k), 1.0, 1e-12);
  EXPECT_NEAR(l.impact_overlap_m / (l.impact_speed_m_s * std::sqrt(mstar / k)), 1.0, 1e-12);
}

}  // namespace
}  // namespace packsim

// The at-rest window's length (end.window_sqrt_d_over_g) decides only when a run stops, never
// its trajectory: a shorter window ends the same run at an earlier step, in the state the
// longer window's run passes through at that step.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scene/initial_state.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

TEST(RestWindow, AutoWindowIsTheFactorTimesSqrtDOverG) {
  const double d = 2e-4;
  const Scene five = testing::resolved_scene("particles: {count: 1, diameter_m: 2e-4}\n");
  const double g = five.gravity_m_s2;
  EXPECT_DOUBLE_EQ(*five.window_s, 5.0 * std::sqrt(d / g));
  const Scene one = testing::resolved_scene("particles: {count: 1, diameter_m: 2e-4}\n"
                                            "end: {window_sqrt_d_over_g: 1.0}\n");
  EXPECT_DOUBLE_EQ(*one.window_s, std::sqrt(d / g));
  // An explicit window_s wins over the factor.
  const Scene given = testing::resolved_scene("particles: {count: 1, diameter_m: 2e-4}\n"
                                              "end: {window_s: 0.01, window_sqrt_d_over_g: 1.0}\n");
  EXPECT_EQ(*given.window_s, 0.01);
}

// A small coarse bed (16 spheres of 1 mm in a 3 d box: a sixth of the paper's particles per
// floor area), cheap to settle.
Scene small_bed(const std::vector<Override>& extra) {
  std::vector<Override> sets{{"particles.count", "16"}, {"box.width_diameters", "3"}};
  sets.insert(sets.end(), extra.begin(), extra.end());
  Scene s = load_scene(std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml", sets);
  resolve_scene(s);
  return s;
}

TEST(RestWindow, AShorterWindowStopsTheSameTrajectorySooner) {
  const Scene base = small_bed({});  // the default window
  // One √(d/g) at the default window's creep speed (1e-3 d per 5 √(d/g)).
  Simulation short_run(small_bed({{"end.window_sqrt_d_over_g", "1"},
                                  {"end.displacement_tolerance_diameters", "2e-4"}}),
                       initial_column(base));
  const RunSummary s = short_run.run();
  ASSERT_EQ(s.stop_reason, "settled");

  Simulation long_run(base, initial_column(base));
  const RunSummary l = long_run.run();
  ASSERT_EQ(l.stop_reason, "settled");
  EXPECT_LT(s.steps, l.steps);

  // The default window's run capped at the short run's step count ends in the short run's
  // state, bit for bit: the window only reads positions.
  Scene capped_at = base;
  capped_at.max_time_s = static_cast<double>(s.steps) * *base.time_step_s;
  Simulation capped(capped_at, initial_column(base));
  const RunSummary c = capped.run();
  ASSERT_EQ(c.steps, s.steps);
  const Particles &a = short_run.particles(), &b = capped.particles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.position[i], b.position[i]) << "particle " << i;
    EXPECT_EQ(a.velocity[i], b.velocity[i]) << "particle " << i;
    EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << "particle " << i;
  }
}

}  // namespace
}  // namespace packsim

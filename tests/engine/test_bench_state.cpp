// The starting state of `packsim bench --from` for scenes with a size distribution: a bed of
// the scene's own distribution is accepted and keeps its sizes relative to d when scaled to
// another d; a one-size bed for a polydisperse scene, or a polydisperse bed for a monosized
// one, is refused naming the file; a monosized bed scales as d_scene / d_packing, as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "io/bench_state.hpp"
#include "scene/initial_state.hpp"
#include "scene/size_distribution.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

Scene sized(const std::string& distribution, double diameter_m) {
  return testing::resolved_scene("particles: {count: 200}\nbox: {width_diameters: 8}\n",
                                 {{"particles.size_distribution", distribution},
                                  {"particles.diameter_m", format_double(diameter_m)}});
}

std::string refusal(const Particles& from, const Scene& s) {
  try {
    check_bench_source(from, s, "bed.h5");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(BenchState, ALognormalBedOfTheScenesOwnDistributionKeepsItsSizesAtAnotherDiameter) {
  const Scene made = sized("lognormal", 1e-3);
  const Particles bed = initial_column(made);  // the diameters this scene draws
  EXPECT_EQ(refusal(bed, made), "accepted");
  const Particles same = bench_state(bed, made, 1);
  EXPECT_EQ(same.radius, bed.radius) << "the same scene: the bed as stored";

  const Scene fine = sized("lognormal", 1e-5);
  EXPECT_EQ(refusal(bed, fine), "accepted");
  const Particles scaled = bench_state(bed, fine, 1);
  ASSERT_EQ(scaled.size(), bed.size());
  for (std::size_t i = 0; i < bed.size(); ++i) EXPECT_NEAR(scaled.radius[i] / bed.radius[i], 1e-2, 1e-14) << i;
  // Its sizes are the scene's: the same spread about the median, not the median alone.
  const auto [lo, hi] = std::minmax_element(scaled.radius.begin(), scaled.radius.end());
  EXPECT_GT(*hi / *lo, 2.0);
  EXPECT_GE(2.0 * *lo, smallest_diameter_m(fine) * (1.0 - 1e-12));
  EXPECT_LE(2.0 * *hi, largest_diameter_m(fine) * (1.0 + 1e-12));
}

TEST(BenchState, ABinaryBedMapsEachClassOntoTheScenesDiameters) {
  const std::vector<Override> binary = {{"particles.size_distribution", "discrete"},
                                        {"particles.discrete.diameter_ratios", "[1.0, 3.0]"},
                                        {"particles.discrete.number_fractions", "[0.7, 0.3]"}};
  std::vector<Override> coarse = binary, fine = binary;
  coarse.push_back({"particles.diameter_m", "0.001"});
  fine.push_back({"particles.diameter_m", "2e-5"});
  const std::string yaml = "particles: {count: 200}\nbox: {width_diameters: 12}\n";
  const Scene made = testing::resolved_scene(yaml, coarse), to = testing::resolved_scene(yaml, fine);
  const Particles scaled = bench_state(initial_column(made), to, 1);
  for (double r : scaled.radius) {
    const double ratio = 2.0 * r / 2e-5;
    EXPECT_TRUE(std::abs(ratio - 1.0) < 1e-12 || std::abs(ratio - 3.0) < 3e-12) << ratio;
  }
}

TEST(BenchState, ABedOfOneSizeServesOnlyAMonosizedScene) {
  const Particles mono = initial_column(sized("monosized", 1e-3));
  const std::string m = refusal(mono, sized("lognormal", 1e-3));
  EXPECT_NE(m.find("bed.h5: --from: the packing's spheres are all of one size"), std::string::npos) << m;
  EXPECT_NE(m.find("particles.size_distribution"), std::string::npos) << m;

  const Particles poly = initial_column(sized("lognormal", 1e-3));
  const std::string p = refusal(poly, sized("monosized", 1e-3));
  EXPECT_NE(p.find("bed.h5: --from: particle 0 has radius"), std::string::npos) << p;
  EXPECT_NE(p.find("lies outside the scene's d = 0.001 m"), std::string::npos) << p;
}

TEST(BenchState, AMonosizedBedScalesByTheRatioOfTheDiameters) {
  const Particles bed = initial_column(sized("monosized", 1e-3));
  const Scene fine = sized("monosized", 1e-6);
  EXPECT_EQ(refusal(bed, fine), "accepted");
  // d_scene over the packing's mean diameter (a sum: equal to 1e-3 up to its rounding).
  const double scale = bench_scale(bed, fine);
  EXPECT_NEAR(scale / 1e-3, 1.0, 1e-14);
  const Particles scaled = bench_state(bed, fine, 2);
  ASSERT_EQ(scaled.size(), 2 * bed.size());
  for (double r : scaled.radius) EXPECT_EQ(r, scale * bed.radius[0]);
}

}  // namespace
}  // namespace packsim

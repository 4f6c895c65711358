// Unequal spheres in the analysis: the porosity of a known bidisperse crystal, the per-pair
// contact criterion, N̄ per size class, quantile classes, the size tables, and g(r) of a
// bidisperse ideal gas normalised by the mean sphere volume.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "packstat/analyse.hpp"
#include "packstat/coordination.hpp"
#include "packstat/porosity.hpp"
#include "packstat/size_classes.hpp"

using namespace packstat;

namespace {

constexpr double kPi = 3.14159265358979323846;

// CsCl-like crystal: large spheres of radius R on a simple cubic lattice of side a = 2R
// (touching along the axes) and a small sphere of radius (√3 − 1) R at each cube's centre,
// touching its eight corners. cells × cells × layers cubes, the first layer's large centres
// at z = R.
Packing bidisperse_crystal(int cells, int layers, double R) {
  const double a = 2.0 * R, r = (std::sqrt(3.0) - 1.0) * R;
  Packing p;
  p.lx = p.ly = cells * a;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < cells; ++j)
      for (int i = 0; i < cells; ++i) {
        p.position.emplace_back(i * a, j * a, R + k * a);
        p.radius.push_back(R);
        if (k + 1 < layers) {
          p.position.emplace_back((i + 0.5) * a, (j + 0.5) * a, R + (k + 0.5) * a);
          p.radius.push_back(r);
        }
      }
  return p;
}

TEST(SizeClasses, BidisperseCrystalPorosityIsExactOverWholePeriods) {
  const double R = 0.5, a = 2.0 * R, r = (std::sqrt(3.0) - 1.0) * R;
  const Packing p = bidisperse_crystal(4, 10, R);
  const double expected = 1.0 - 4.0 / 3.0 * kPi * (R * R * R + r * r * r) / (a * a * a);
  for (const double z0 : {2.0 * R, 2.0 * R + 0.37 * a})
    for (const int periods : {1, 3, 5}) {
      EXPECT_NEAR(porosity(p, slab_region(z0, z0 + periods * a)), expected, 1e-12) << z0 << " " << periods;
    }
  // The monosized formula (every sphere of the mean diameter) would be off by far more.
  const double mean_d = mean_diameter(p);
  const double as_if_equal = 1.0 - static_cast<double>(p.size()) * kPi / 6.0 * mean_d * mean_d * mean_d /
                                       (p.lx * p.ly * 10.0 * a);
  EXPECT_GT(std::fabs(as_if_equal - expected), 0.02);
}

TEST(SizeClasses, ContactsUseEachPairsOwnRadii) {
  // A large (R = 1) and a small (r = 0.25) sphere: in contact at c = 1.005 when their centre
  // distance is just within c (R + r), not by any single diameter.
  for (const double f : {1.0 - 1e-9, 1.0 + 1e-9}) {
    Packing p;
    p.lx = p.ly = 20.0;
    p.position = {Vec3(5, 5, 5), Vec3(5 + f * 1.005 * 1.25, 5, 5)};
    p.radius = {1.0, 0.25};
    const auto counts = coordination_numbers(p, {1.005});
    EXPECT_EQ(counts[0][0], f < 1.0 ? 1 : 0);
    EXPECT_EQ(counts[0][1], f < 1.0 ? 1 : 0);
  }
}

TEST(SizeClasses, CoordinationPerClassOfTheBidisperseCrystal) {
  // Large spheres: 6 large (axes) + 8 small (body centres); small: 8 large.
  const Packing p = bidisperse_crystal(4, 12, 0.5);
  Options o;
  o.floor_margin_d = 2.0;
  o.surface_margin_d = 2.0;
  const Analysis an = analyse(p, o);
  ASSERT_EQ(an.size_classes.size(), 2u);
  const SizeClass& small = an.size_classes[0];
  const SizeClass& large = an.size_classes[1];
  EXPECT_LT(small.diameter_hi, large.diameter_lo);
  EXPECT_EQ(small.n_packing + large.n_packing, p.size());
  EXPECT_EQ(small.n_sample + large.n_sample, an.sample.size());
  EXPECT_GT(small.n_sample, 0u);
  EXPECT_DOUBLE_EQ(small.coordination_mean, 8.0);
  EXPECT_DOUBLE_EQ(large.coordination_mean, 14.0);
  EXPECT_NEAR(large.diameter_mean / small.diameter_mean, 1.0 / (std::sqrt(3.0) - 1.0), 1e-12);
  // The size table: packing and sample (a text-like packing: no scene row).
  ASSERT_EQ(an.sizes.size(), 2u);
  EXPECT_EQ(an.sizes[0].population, "packing");
  EXPECT_NEAR(an.sizes[0].number_mean, 1.0, 1e-12);  // in units of the number-mean diameter
  EXPECT_EQ(an.sizes[1].population, "sample");
  EXPECT_EQ(an.sizes[1].n, an.sample.size());
}

TEST(SizeClasses, ManySizesGiveQuintilesByNumber) {
  Packing p;
  p.lx = p.ly = 10.0;
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> size(0.0, 0.3);
  for (int i = 0; i < 1003; ++i) {
    p.position.emplace_back(0, 0, 0);
    p.radius.push_back(0.5 * size(rng));
  }
  std::vector<int> sample(p.size()), counts(p.size(), 3), class_of;
  for (std::size_t i = 0; i < p.size(); ++i) sample[i] = static_cast<int>(i);
  const auto classes = size_classes(p, sample, counts, &class_of);
  ASSERT_EQ(classes.size(), kQuantileClasses);
  for (std::size_t k = 0; k < classes.size(); ++k) {
    EXPECT_NEAR(static_cast<double>(classes[k].n_packing), 1003.0 / 5.0, 1.0);
    EXPECT_EQ(classes[k].coordination_mean, 3.0);
    if (k > 0) EXPECT_LT(classes[k - 1].diameter_hi, classes[k].diameter_lo);
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const SizeClass& c = classes[class_of[i]];
    EXPECT_GE(2.0 * p.radius[i], c.diameter_lo);
    EXPECT_LE(2.0 * p.radius[i], c.diameter_hi);
  }
}

TEST(SizeClasses, SizeStatsQuantilesAndMoments) {
  const SizeStats s = size_stats("sample", {5, 1, 4, 2, 3, 6, 7, 8, 9, 10});
  EXPECT_EQ(s.n, 10u);
  EXPECT_EQ(s.d_min, 1);
  EXPECT_EQ(s.d10, 1);
  EXPECT_EQ(s.d50, 5);
  EXPECT_EQ(s.d90, 9);
  EXPECT_EQ(s.d_max, 10);
  EXPECT_DOUBLE_EQ(s.number_mean, 5.5);
  EXPECT_DOUBLE_EQ(s.sauter_mean, 3025.0 / 385.0);
  double l1 = 0, l2 = 0;
  for (int k = 1; k <= 10; ++k) l1 += std::log(k) / 10, l2 += std::log(k) * std::log(k) / 10;
  EXPECT_NEAR(s.geometric_std, std::exp(std::sqrt(l2 - l1 * l1)), 1e-12);
  EXPECT_EQ(size_stats("packing", {2, 2, 2}).geometric_std, 1.0);
}

TEST(SizeClasses, SceneRowFromPacksimsYaml) {
  const std::string yaml =
      "size_distribution:\n  kind: lognormal\n  size_ratio: 5.0625\n  requested:\n    min_m: 0.0004\n"
      "    max_m: 0.002\n    number_mean_m: 0.00105\n    median_m: 0.001\n    sauter_mean_m: 0.0013\n"
      "    geometric_std: 1.43\n  drawn:\n    min_m: 0.0005\n  rest_criterion_diameter_m: 0.0004\n";
  const auto s = requested_size_stats(yaml, 0.001);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->population, "scene");
  EXPECT_NEAR(s->d_min, 0.4, 1e-12);
  EXPECT_NEAR(s->d_max, 2.0, 1e-12);
  EXPECT_NEAR(s->d50, 1.0, 1e-12);
  EXPECT_NEAR(s->number_mean, 1.05, 1e-12);
  EXPECT_NEAR(s->sauter_mean, 1.3, 1e-12);
  EXPECT_EQ(s->geometric_std, 1.43);
  EXPECT_TRUE(std::isnan(s->d10));
  EXPECT_FALSE(requested_size_stats("", 0.001).has_value());
}

// A bidisperse ideal gas (radii 0.25 and 0.75 d, half each: ⟨D³⟩ = 1.75 d³): g(r) → 1 only
// if the number density is taken from the mean sphere volume (π/6) ⟨D³⟩.
TEST(SizeClasses, BidisperseIdealGasGofRTendsToOne) {
  const int n_conf = 8;
  double s = 0, s2 = 0;
  for (int c = 0; c < n_conf; ++c) {
    Packing p;
    p.lx = p.ly = 16.0;
    std::mt19937_64 rng(300 + c);
    std::uniform_real_distribution<double> ux(0, 16.0), uz(0.75, 24.5);
    for (int i = 0; i < 16 * 16 * 24; ++i) {
      p.position.emplace_back(ux(rng), ux(rng), uz(rng));
      p.radius.push_back(i % 2 ? 0.25 : 0.75);
    }
    Options o;
    o.floor_margin_d = 5.5;
    o.surface_margin_d = 5.5;
    const Analysis a = analyse(p, o);
    EXPECT_NEAR(a.rdf_mean_cube, 1.75, 1e-9);
    double g = 0;
    int k = 0;
    for (std::size_t b = 0; b < a.rdf.r.size(); ++b)
      if (a.rdf.r[b] > 3.0 && a.rdf.r[b] < 5.0) g += a.rdf.g[b], ++k;
    g /= k;
    s += g;
    s2 += g * g;
  }
  const double mean = s / n_conf, sd = std::sqrt((s2 - n_conf * mean * mean) / (n_conf - 1));
  EXPECT_NEAR(mean, 1.0, 4 * sd / std::sqrt(n_conf) + 0.005) << "sd " << sd;
}

}  // namespace

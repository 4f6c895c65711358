// Exact intersection volumes against closed forms and Monte Carlo; the cell list against a
// brute-force search over periodic images; the lateral periodic wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "packstat/cell_list.hpp"
#include "packstat/geometry.hpp"
#include "packstat/packing.hpp"

using namespace packstat;

namespace {
// Round-off of a handful of cubic terms of O(1): 1e-12 relative is ~1e4 ulp, far below any
// formula error (a wrong cap term is O(1) off).
constexpr double kExact = 1e-12;

double cap(double r, double h) { return kPi * h * h * (3.0 * r - h) / 3.0; }
}  // namespace

TEST(SphereSlab, MatchesSphereMinusCaps) {
  const double r = 0.7, zc = 2.0;
  // Slabs cutting: nothing, one cap, both caps, the whole sphere, a thin interior slice.
  struct Case { double z1, z2; double expect; };
  const Case cases[] = {
      {3.0, 4.0, 0.0},
      {0.0, 1.0, 0.0},
      {0.0, 5.0, sphere_volume(r)},
      {zc + 0.3, 10.0, cap(r, r - 0.3)},
      {-1.0, zc - 0.2, cap(r, r - 0.2)},
      {zc - 0.5, zc + 0.1, sphere_volume(r) - cap(r, r - 0.5) - cap(r, r - 0.1)},
      {zc - 0.05, zc + 0.05, sphere_volume(r) - 2 * cap(r, r - 0.05)},
  };
  for (const auto& c : cases)
    EXPECT_NEAR(sphere_slab_volume(zc, r, c.z1, c.z2), c.expect, kExact) << c.z1 << " " << c.z2;
}

TEST(SphereSlab, SlicesAddUpToTheSphere) {
  const double r = 0.5, zc = 1.234;
  double sum = 0.0;
  for (int k = 0; k < 40; ++k) sum += sphere_slab_volume(zc, r, k * 0.1, (k + 1) * 0.1);
  EXPECT_NEAR(sum, sphere_volume(r), kExact);
}

TEST(SphereSphere, MatchesTwoCapsAndLimits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.05, 2.0);
  for (int t = 0; t < 1000; ++t) {
    const double r1 = u(rng), r2 = u(rng);
    const double D = std::fabs(r1 - r2) + (r1 + r2 - std::fabs(r1 - r2)) * (0.001 + 0.998 * (t / 1000.0));
    // Radical plane at x from centre 1; the lens is the cap of 1 beyond it plus the cap of 2.
    const double x = (D * D - r2 * r2 + r1 * r1) / (2 * D);
    const double expect = cap(r1, r1 - x) + cap(r2, r2 - (D - x));
    EXPECT_NEAR(sphere_sphere_volume(D, r1, r2), expect, kExact * std::max(1.0, expect));
  }
  EXPECT_EQ(sphere_sphere_volume(2.0, 0.5, 1.0), 0.0);
  EXPECT_NEAR(sphere_sphere_volume(0.2, 0.5, 1.0), sphere_volume(0.5), kExact);
  EXPECT_NEAR(sphere_sphere_volume(0.0, 1.0, 1.0), sphere_volume(1.0), kExact);
}

TEST(SphereSphere, MonteCarloSanity) {
  // Points uniform in the bounding cube of sphere 1; the hit fraction estimates the lens.
  const double r1 = 1.0, r2 = 0.6, D = 1.1;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-r1, r1);
  const int n = 2000000;
  int hits = 0;
  for (int k = 0; k < n; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z < r1 * r1 && (x - D) * (x - D) + y * y + z * z < r2 * r2) ++hits;
  }
  const double cube = 8.0 * r1 * r1 * r1, f = static_cast<double>(hits) / n;
  const double estimate = f * cube, sigma = cube * std::sqrt(f * (1 - f) / n);
  // 5 binomial standard errors: a false failure has probability < 1e-6.
  EXPECT_NEAR(sphere_sphere_volume(D, r1, r2), estimate, 5 * sigma);
}

TEST(CellList, FindsEveryImageLikeBruteForce) {
  std::mt19937_64 rng(3);
  // A box narrower than twice the cut-off in y: several images of one particle are in reach.
  const double lx = 7.3, ly = 2.9, cutoff = 2.1;
  std::uniform_real_distribution<double> ux(0, lx), uy(0, ly), uz(0, 6);
  std::vector<Vec3> pos;
  for (int i = 0; i < 300; ++i) pos.emplace_back(ux(rng), uy(rng), uz(rng));
  for (double cell : {0.5, 1.0, 2.1, 5.0}) {
    const CellList cl(pos, lx, ly, cell);
    for (int i = 0; i < 300; i += 7) {
      long fast = 0, brute = 0;
      double fast_sum = 0, brute_sum = 0;
      cl.for_each_within(pos[i], cutoff, [&](int, const Vec3&, double r2) {
        ++fast;
        fast_sum += r2;
      });
      for (int j = 0; j < 300; ++j)
        for (int a = -3; a <= 3; ++a)
          for (int b = -3; b <= 3; ++b) {
            const Vec3 d = pos[j] + Vec3(a * lx, b * ly, 0) - pos[i];
            if (d.squaredNorm() < cutoff * cutoff) {
              ++brute;
              brute_sum += d.squaredNorm();
            }
          }
      EXPECT_EQ(fast, brute) << "cell " << cell << " particle " << i;
      EXPECT_NEAR(fast_sum, brute_sum, 1e-9 * brute_sum);
    }
  }
}

// The lateral wrap must land every finite x in [0, L): far images (found by fuzzing: x - floor(x/L) L
// is 8.5e270 m off at x = 6.99e286 m, L = 4e-5 m), tiny negatives that round to L, exact multiples.
TEST(WrapLateral, EveryFiniteCoordinateLandsInTheBox) {
  Packing p;
  p.lx = 4e-5;
  p.ly = 1.0;
  const double xs[] = {6.9854410833715201e+286, -6.9854410833715201e+286, -1e-300, -1e-20,
                       4e-5, 8e-5, -4e-5, 1.5e-5, -1.5e-5, 3e300, 0.0, -0.0};
  for (double x : xs) p.position.emplace_back(x, -1e-17, 0.0);
  p.radius.assign(p.position.size(), 1e-6);
  wrap_lateral(p);
  for (std::size_t i = 0; i < p.position.size(); ++i) {
    const auto& x = p.position[i];
    EXPECT_TRUE(x.x() >= 0.0 && x.x() < p.lx) << "x = " << xs[i] << " wrapped to " << x.x();
    EXPECT_TRUE(x.y() >= 0.0 && x.y() < p.ly) << "y wrapped to " << x.y();
  }
  // In-box and one-image values keep their place to round-off.
  EXPECT_NEAR(p.position[7].x(), 1.5e-5, 1e-20);
  EXPECT_NEAR(p.position[8].x(), 2.5e-5, 1e-20);
}

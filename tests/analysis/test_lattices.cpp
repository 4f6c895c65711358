// Exact structures: FCC and simple cubic beds, unshifted and shifted so that spheres straddle
// the periodic boundary. Porosity, coordination, g(r) shells, contact angles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "packstat/analyse.hpp"
#include "packstat/generate.hpp"
#include "packstat/geometry.hpp"
#include "packstat/porosity.hpp"

using namespace packstat;

namespace {

// Sums of a few hundred O(1) volumes: 1e-12 is round-off, not physics.
constexpr double kExact = 1e-12;

const double kFccPorosity = 1.0 - kPi / (3.0 * std::sqrt(2.0));  // 0.2595
const double kScPorosity = 1.0 - kPi / 6.0;                       // 0.4764

struct Shift { double x, y; };
// Unshifted (centres on x = 0, y = 0) and shifted by a non-lattice amount (spheres cut by it).
const Shift kShifts[] = {{0.0, 0.0}, {0.23, 0.61}};

// Pair counts of g(r) summed over the bins within ±0.03 d of r (bins are 0.02 d wide, and a
// distance of exactly 1 may fall either side of the bin edge at 1.00 by round-off).
double shell_count(const Rdf& g, double r) {
  double s = 0;
  for (std::size_t b = 0; b < g.r.size(); ++b)
    if (std::fabs(g.r[b] - r) < 0.03) s += g.pair_count[b];
  return s;
}
double count_between(const Rdf& g, double lo, double hi) {
  double s = 0;
  for (std::size_t b = 0; b < g.r.size(); ++b)
    if (g.r[b] > lo && g.r[b] < hi) s += g.pair_count[b];
  return s;
}
// Probability mass of P(θ) within ±1.5° of theta (angles of a perfect lattice are exact up to
// round-off, but may land either side of a whole-degree bin edge).
double angle_mass(const AngleHistogram& h, double theta) {
  double s = 0;
  for (std::size_t b = 0; b < h.pdf.size(); ++b)
    if (std::fabs(h.theta_deg[b] - theta) < 1.5) s += h.pdf[b] * h.bin_deg;
  return s;
}

// E over a uniformly random placement of a region of its solid volume = φ V_region, for any
// region shape: average porosity of random interior spheres and its standard error.
void random_sphere_porosity(const Packing& p, double R, double z_from, double z_to, int n,
                            double* mean, double* se) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(0, p.lx), uy(0, p.ly), uz(z_from, z_to);
  double s = 0, s2 = 0;
  for (int k = 0; k < n; ++k) {
    SampleRegion r;
    r.shape = SampleShape::Sphere;
    r.centre = Vec3(ux(rng), uy(rng), uz(rng));
    r.radius = R;
    const double e = porosity(p, r);
    s += e;
    s2 += e * e;
  }
  *mean = s / n;
  *se = std::sqrt((s2 / n - *mean * *mean) / (n - 1));
}

}  // namespace

TEST(Fcc, SlabPorosityOverWholeLayerPeriods) {
  for (const Shift s : kShifts) {
    const Packing p = fcc_lattice(4, 4, 8, s.x, s.y);
    // (001) layers every a/2 = 1/√2; any slab 4 layer periods thick in the bulk is exact.
    const double period = std::sqrt(2.0) / 2.0;
    for (double z1 : {2.0, 2.37, 3.1})
      EXPECT_NEAR(porosity(p, slab_region(z1, z1 + 4 * period)), kFccPorosity, kExact);
  }
}

TEST(Fcc, RandomSpherePorosityAveragesToExact) {
  for (const Shift s : kShifts) {
    const Packing p = fcc_lattice(4, 4, 8, s.x, s.y);
    double mean, se;
    // Spheres of radius 1.7 centred in z ∈ [3, 3 + a]: inside the bulk (layers span
    // 0.5 … 10.4) and over one whole lattice period in z, uniformly in x, y (periodic).
    random_sphere_porosity(p, 1.7, 3.0, 3.0 + std::sqrt(2.0), 400, &mean, &se);
    // 4 standard errors of the mean of 400 samples (fixed seed; a false failure < 1e-4).
    EXPECT_NEAR(mean, kFccPorosity, 4 * se) << "se " << se;
    EXPECT_GT(se, 0.0);
  }
}

TEST(Fcc, CoordinationGofRAndAngles) {
  for (const Shift s : kShifts) {
    const Packing p = fcc_lattice(4, 4, 8, s.x, s.y);
    const Analysis a = analyse(p, Options{});
    ASSERT_GT(a.sample.size(), 100u);
    // Every reference particle has exactly 12 neighbours for every c of the sweep (next shell
    // at √2 d, beyond 1.05 d).
    for (const auto& d : a.coordination) {
      ASSERT_EQ(d.count.size(), 13u) << "c " << d.c;
      EXPECT_EQ(d.count[12], static_cast<double>(a.sample.size())) << "c " << d.c;
    }
    EXPECT_DOUBLE_EQ(a.coordination_mean, 12.0);
    // g(r) shells 1, √2, √3, 2 with 12, 6, 24, 12 neighbours each; nothing in between.
    const double n = a.sample.size();
    EXPECT_EQ(shell_count(a.rdf, 1.0), 12 * n);
    EXPECT_EQ(shell_count(a.rdf, std::sqrt(2.0)), 6 * n);
    EXPECT_EQ(shell_count(a.rdf, std::sqrt(3.0)), 24 * n);
    EXPECT_EQ(shell_count(a.rdf, 2.0), 12 * n);
    EXPECT_EQ(count_between(a.rdf, 0.0, 0.97), 0.0);
    EXPECT_EQ(count_between(a.rdf, 1.03, 1.38), 0.0);
    EXPECT_EQ(count_between(a.rdf, 1.45, 1.70), 0.0);
    EXPECT_EQ(count_between(a.rdf, 1.77, 1.97), 0.0);
    // N(r) just past the second shell counts 12 + 6 neighbours (edge correction is inactive
    // this close: no reference shell below 1.5 d reaches the floor domain).
    for (std::size_t b = 0; b < a.rdf.r.size(); ++b)
      if (std::fabs(a.rdf.r[b] - 1.6) < 0.005) {
        EXPECT_NEAR(a.rdf.n_within[b], 18.0, 1e-9);
      }
    // P(θ): of the 66 pairs of 12 contacts, 24 at 60°, 12 at 90°, 24 at 120°, 6 at 180°.
    EXPECT_NEAR(angle_mass(a.angles, 60), 24.0 / 66, kExact);
    EXPECT_NEAR(angle_mass(a.angles, 90), 12.0 / 66, kExact);
    EXPECT_NEAR(angle_mass(a.angles, 120), 24.0 / 66, kExact);
    EXPECT_NEAR(angle_mass(a.angles, 179.5), 6.0 / 66, kExact);
    EXPECT_DOUBLE_EQ(a.angles.n_angles, 66 * n);
  }
}

TEST(SimpleCubic, SlabPorosity) {
  for (const Shift s : kShifts) {
    const Packing p = simple_cubic_lattice(6, 6, 10, s.x, s.y);
    for (double z1 : {2.0, 2.41, 3.77})
      EXPECT_NEAR(porosity(p, slab_region(z1, z1 + 3.0)), kScPorosity, kExact);
    double mean, se;
    random_sphere_porosity(p, 2.2, 4.0, 5.0, 400, &mean, &se);
    EXPECT_NEAR(mean, kScPorosity, 4 * se) << "se " << se;  // 4 SE, as for FCC
  }
}

TEST(SimpleCubic, CoordinationGofRAndAngles) {
  for (const Shift s : kShifts) {
    const Packing p = simple_cubic_lattice(6, 6, 10, s.x, s.y);
    const Analysis a = analyse(p, Options{});
    ASSERT_GT(a.sample.size(), 100u);
    for (const auto& d : a.coordination) {
      ASSERT_EQ(d.count.size(), 7u) << "c " << d.c;
      EXPECT_EQ(d.count[6], static_cast<double>(a.sample.size())) << "c " << d.c;
    }
    const double n = a.sample.size();
    EXPECT_EQ(shell_count(a.rdf, 1.0), 6 * n);
    EXPECT_EQ(shell_count(a.rdf, std::sqrt(2.0)), 12 * n);
    EXPECT_EQ(shell_count(a.rdf, std::sqrt(3.0)), 8 * n);
    EXPECT_EQ(shell_count(a.rdf, 2.0), 6 * n);
    EXPECT_EQ(count_between(a.rdf, 1.03, 1.38), 0.0);
    // 15 pairs of 6 contacts: 12 at 90°, 3 at 180°.
    EXPECT_NEAR(angle_mass(a.angles, 90), 12.0 / 15, kExact);
    EXPECT_NEAR(angle_mass(a.angles, 179.5), 3.0 / 15, kExact);
  }
}

TEST(Lattice, SphereSampleAndNetworkStayInside) {
  const Packing p = fcc_lattice(6, 6, 10, 0.23, 0.61);
  Options o;
  o.sample = SampleShape::Sphere;
  const Analysis a = analyse(p, o);
  ASSERT_FALSE(a.sample.empty());
  EXPECT_EQ(a.region.radius, std::min(0.5 * (a.surface.z - 4.0), 0.5 * p.lx));
  // Every network edge is a touching pair (within c) with both ends in the sphere.
  ASSERT_FALSE(a.network.empty());
  for (const auto& e : a.network) {
    EXPECT_LT((e.xj - e.xi).norm(), 1.005);
    EXPECT_TRUE(a.network_region.contains(e.xi, p.lx, p.ly));
    EXPECT_TRUE(a.network_region.contains(e.xj, p.lx, p.ly));
    EXPECT_LT(e.i, e.j);
  }
}

TEST(Surface, DenseBedSurfaceAtTheEquivalentStep) {
  // A box-smoothed step profile crosses half its height at the step. A bed of n whole layers
  // p apart holds the solid of a uniform bed n·p thick, from half a spacing below the first
  // layer's centres to half a spacing above the last's: the crossing should sit there, at
  // top-layer centres + p/2, up to the layering ripple the 1 d window leaves. A quarter layer
  // (p/4) tells this apart from the other candidate (the top-layer centres, p/2 lower).
  const Packing p = fcc_lattice(4, 4, 8);
  const Analysis a = analyse(p, Options{});
  const double spacing = std::sqrt(2.0) / 2;
  const double top_centres = 0.5 + 15 * spacing;
  EXPECT_NEAR(a.surface.z, top_centres + spacing / 2, spacing / 4);
  EXPECT_TRUE(a.surface.converged);
  // φ_b is the mean over [2, z_s − 2], not whole layer periods: the partial period left over
  // shifts it by at most period · max|φ(z) − φ̄| / T <= period / T.
  const double period = std::sqrt(2.0) / 2, T = a.surface.z - 4.0;
  EXPECT_NEAR(a.surface.bulk_solid_fraction, 1 - kFccPorosity, period / T);
}

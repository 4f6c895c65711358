// An ideal gas (uniform random centres): g(r) → 1 at large r within statistical error.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "packstat/analyse.hpp"
#include "packstat/rdf.hpp"

using namespace packstat;

namespace {
Packing ideal_gas(std::size_t n, double l, double h, std::uint64_t seed) {
  Packing p;
  p.lx = p.ly = l;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, l), uz(0.5, h);
  for (std::size_t i = 0; i < n; ++i) {
    p.position.emplace_back(ux(rng), ux(rng), uz(rng));
    p.radius.push_back(0.5);  // overlaps allowed: only the number density matters
  }
  return p;
}

double mean_g(const Rdf& g, double lo, double hi) {
  double s = 0;
  int k = 0;
  for (std::size_t b = 0; b < g.r.size(); ++b)
    if (g.r[b] > lo && g.r[b] < hi) {
      s += g.g[b];
      ++k;
    }
  return s / k;
}
}  // namespace

TEST(IdealGas, GofRTendsToOne) {
  // Independent configurations: number density 1 per d³ in 16 × 16 × 24 d. The reference
  // particles are at least 5.5 d from the floor and the surface so that no shell to 5 d
  // leaves the gas (the edge correction is then only the floor's exact half-space term).
  const int n_conf = 16;
  std::vector<double> g_far, g_near;
  for (int c = 0; c < n_conf; ++c) {
    const Packing p = ideal_gas(16 * 16 * 24, 16.0, 24.5, 100 + c);
    Options o;
    o.floor_margin_d = 5.5;
    o.surface_margin_d = 5.5;
    const Analysis a = analyse(p, o);
    g_far.push_back(mean_g(a.rdf, 3.0, 5.0));
    g_near.push_back(mean_g(a.rdf, 1.0, 3.0));
  }
  for (const auto* v : {&g_far, &g_near}) {
    double s = 0, s2 = 0;
    for (double x : *v) {
      s += x;
      s2 += x * x;
    }
    const double mean = s / n_conf, sd = std::sqrt((s2 - n_conf * mean * mean) / (n_conf - 1));
    const double se = sd / std::sqrt(n_conf);
    // 4 standard errors of the mean of 16 independent configurations (t with 15 dof: a false
    // failure has probability ~1e-3); the spread itself is a few percent (density of the
    // sample fluctuates like 1/√N_sample), so a bias of 1 % would show.
    EXPECT_NEAR(mean, 1.0, 4 * se) << "mean " << mean << " se " << se;
    EXPECT_LT(se, 0.01);
  }
}

TEST(IdealGas, EdgeCorrectionKeepsGofRFlatNearFloorAndSurface) {
  // With the default 2 d margins, shells of reference particles near the floor and the
  // surface leave the gas; the edge-corrected g(r) stays 1 while the uncorrected one falls.
  const Packing p = ideal_gas(24 * 24 * 20, 24.0, 20.5, 42);
  Options o;
  const Analysis a = analyse(p, o);
  o.rdf_edge_correction = false;
  const Analysis b = analyse(p, o);
  const double corrected = mean_g(a.rdf, 4.0, 5.0), raw = mean_g(b.rdf, 4.0, 5.0);
  // The sample holds ~9500 centres: its density, hence ρ0, fluctuates by 1/√9500 = 1.0 %;
  // pair-count noise (~1e6 pairs) is 0.1 %. 3.5 sigma: 0.036.
  EXPECT_NEAR(corrected, 1.0, 0.036);
  // Uncorrected: reference particles within 5 d of either boundary (2 × 3.5 of the 16.5 d of
  // sample) miss on average 14 % of a 4.5 d shell, so g falls by ≈ 0.06; ask for half that.
  // (Both use the same counts: the difference carries no sampling noise of its own.)
  EXPECT_LT(raw, corrected - 0.03);
}

TEST(BallSlab, IsTheBallWhenInsideAndHalfAtAPlane) {
  const double kPi = std::acos(-1.0);
  EXPECT_NEAR(ball_slab_volume(5.0, 1.0, 0.0, 10.0), 4.0 / 3 * kPi, 1e-12);
  EXPECT_NEAR(ball_slab_volume(0.0, 1.0, 0.0, 10.0), 2.0 / 3 * kPi, 1e-12);
}

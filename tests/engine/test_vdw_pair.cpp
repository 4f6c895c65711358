// Van der Waals pairs through the engine: attraction beyond touching survives list rebuilds,
// and a vdW-held pair rests at the analytic equilibrium overlap.
#include <gtest/gtest.h>

#include <cmath>

#include "forces/hertz_normal.hpp"
#include "forces/van_der_waals.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

Particles pair_at_gap(const Scene& s, double gap) {
  const double d = s.diameter_m, R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  p.add(Vec3(0.5 * L - R - 0.5 * gap, 0.5 * L, 0.5 * L), R, 2500.0);
  p.add(Vec3(0.5 * L + R + 0.5 * gap, 0.5 * L, 0.5 * L), R, 2500.0);
  return p;
}

// docs/model.md, "Lessons from other DEM codes": codes whose list reach was the radius sum dropped attracted pairs at rebuilds.
TEST(VanDerWaalsPair, AttractionBeyondTouchingSurvivesRebuilds) {
  // A fixed 2e-8 s step: the approach from half the cut-off takes ≈ 3e-3 s, and the test
  // stops at first touch (the contact itself would need the 6e-10 s dashpot step). A skin of
  // 0.01 d makes the approach cross several automatic rebuilds.
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-5),
                                          {{"forces.particle.normal", "true"},
                                           {"forces.particle.van_der_waals", "true"},
                                           {"time_step.value_s", "2e-8"},
                                           {"neighbour.skin_diameters", "0.01"}});
  const double cutoff = *s.vdw_cutoff_gap_m, R = 0.5 * s.diameter_m;
  ASSERT_GT(cutoff, 0.0);
  const VanDerWaals vdw{s.material.hamaker_j, s.material.min_separation_m, cutoff};
  for (const double gap : {0.5 * cutoff, 0.999 * cutoff}) {
    Simulation sim(s, pair_at_gap(s, gap));
    for (int k = 0; k < 5; ++k) {
      sim.rebuild();
      ASSERT_TRUE(sim.pair_listed(0, 1)) << "pair dropped from the list, gap " << gap;
      // Beyond the skin it is a far pair (van der Waals only), within it a near one.
      EXPECT_EQ(sim.pair_history(0, 1) != nullptr, gap < s.skin_diameters * s.diameter_m) << gap;
    }
    // The force at construction is F_v(gap) along +x on particle 0, −x on 1. The gap is
    // formed as (2R − |r|) from positions of order 1e-4 m: a few ulp of 1e-4 m (≈1e-20 m)
    // against gaps ≥ 1e-9 m and |dF/dh|/F ≈ 2/h: relative error < 1e-9.
    const double expected = vdw.pair(R, R, gap);
    EXPECT_NEAR(sim.particles().force[0].x() / expected, 1.0, 1e-9) << gap;
    EXPECT_NEAR(sim.particles().force[1].x() / -expected, 1.0, 1e-9) << gap;
  }
  // And the attraction keeps acting across automatic rebuilds until the pair touches.
  Simulation sim(s, pair_at_gap(s, 0.5 * cutoff));
  bool touched = false;
  for (int k = 0; k < 2000000 && !touched; ++k) {
    sim.step();
    touched = (sim.particles().position[1] - sim.particles().position[0]).norm() < s.diameter_m;
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(sim.pairs().builds, 1);
}

// Gravity off: the pair settles where Hertz balances the h_min van der Waals force,
// (2/3) E √R̄ ξ^{3/2} = F_v(h_min), R̄ = R/2. 10 µm: overdamped, relaxation time ≈ γ_n.
TEST(VanDerWaalsPair, HeldPairRestsAtTheEquilibriumOverlap) {
  const Scene s = testing::resolved_scene(
      testing::isolated_yaml(1e-5),
      {{"forces.particle.normal", "true"}, {"forces.particle.tangential", "true"},
       {"forces.particle.rolling", "true"}, {"forces.particle.van_der_waals", "true"}});
  const double R = 0.5 * s.diameter_m;
  const VanDerWaals vdw{s.material.hamaker_j, s.material.min_separation_m, *s.vdw_cutoff_gap_m};
  const HertzDashpot hertz{s.material.contact_modulus_pa(), s.material.normal_damping_s, false};
  const double xi_eq = hertz.overlap_under_load(vdw.pair(R, R, 0.0), 0.5 * R);
  Simulation sim(s, pair_at_gap(s, 2.0 * s.material.min_separation_m));
  const long steps = std::lround(50.0 * s.material.normal_damping_s / sim.time_step_s());  // 50 γ_n
  for (long k = 0; k < steps; ++k) sim.step();
  const double xi = s.diameter_m - (sim.particles().position[1] - sim.particles().position[0]).norm();
  // After 50 relaxation times the residual is e^-50; left is rounding of the overlap formed
  // from positions of 5e-5 m (ulp 7e-21 m) against ξ_eq ≈ 1.8e-8 m: 1e-6 relative is ample.
  EXPECT_NEAR(xi / xi_eq, 1.0, 1e-6) << "xi_eq = " << xi_eq;
  // The velocity does not decay to zero: once v dt is below half an ulp of the coordinate
  // (x ≈ 5e-5 m, ulp 6.8e-21 m) the drift x += v dt rounds to nothing, the overlap freezes
  // and the dashpot balances the last residual force with a "stalled" velocity of order
  // ulp(x)/dt (≈ 3e-12 m/s here), far below any at-rest tolerance (1e-3 √(g d) = 1e-5 m/s).
  const double x = sim.particles().position[1].x();
  const double ulp = std::nextafter(x, 2.0 * x) - x;
  EXPECT_LT(sim.particles().velocity[0].norm(), ulp / sim.time_step_s());
}

}  // namespace
}  // namespace packsim

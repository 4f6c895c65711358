// One particle resting on the floor stays at rest, at 1 µm (vdW 4e5 m g) and at 1000 µm.
#include <gtest/gtest.h>

#include <cmath>

#include "forces/hertz_normal.hpp"
#include "forces/van_der_waals.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

void expect_rest(double d) {
  const Scene s = testing::resolved_scene("particles: {count: 1, diameter_m: " + format_double(d) + "}\n");
  const double R = 0.5 * d, L = s.width_diameters * d, m = testing::sphere_mass(s);
  const VanDerWaals vdw{s.material.hamaker_j, s.material.min_separation_m, *s.vdw_cutoff_gap_m};
  const HertzDashpot hertz{s.material.contact_modulus_pa(), s.material.normal_damping_s, false};
  // Floor contact: R̄ = R; the elastic force carries the weight and the h_min floor vdW.
  const double load = m * s.gravity_m_s2 + vdw.floor(R, 0.0);
  const double xi = hertz.overlap_under_load(load, R);
  Particles p;
  const Vec3 x0(0.37 * L, 0.61 * L, R - xi);
  p.add(x0, R, s.material.density_kg_m3);
  Simulation sim(s, p);
  for (int k = 0; k < 100000; ++k) sim.step();
  const Vec3 x = sim.particles().position[0];
  // The start is the exact equilibrium up to rounding of z0 = R − ξ (1 ulp of R: 1e-16 R,
  // i.e. 1e-13…1e-12 of ξ), a force imbalance of that order of 4e5 m g (1 µm) or 1.2 m g
  // (1 mm). The damped contact then holds it: the drift must stay at that rounding level,
  // far below 1e-6 ξ, while any missing or wrong term (a vdW formula, a sign) would move
  // the sphere by O(ξ).
  EXPECT_LT(std::abs(x.z() - x0.z()), 1e-6 * xi) << "d = " << d << ", xi = " << xi;
  EXPECT_EQ(x.x(), x0.x());
  EXPECT_EQ(x.y(), x0.y());
  EXPECT_LT(sim.particles().velocity[0].norm(), 1e-9 * std::sqrt(s.gravity_m_s2 * d));
  EXPECT_EQ(sim.particles().angular_velocity[0].norm(), 0.0);
}

TEST(Rest, OneMicronParticleStaysOnTheFloor) { expect_rest(1e-6); }
TEST(Rest, OneMillimetreParticleStaysOnTheFloor) { expect_rest(1e-3); }

}  // namespace
}  // namespace packsim

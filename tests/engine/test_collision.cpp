// Two-particle head-on collisions through the real integrator, against Hertz theory and an
// independent high-resolution integration of the same contact law.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_support.hpp"

namespace packsim {
namespace {

// Two spheres of diameter d on the x axis, centres 1.01 d apart, approaching at v_rel.
struct Collision {
  double duration_s = 0.0;    // time with overlap > 0, ends interpolated linearly
  double max_overlap_m = 0.0;
  double ke_before = 0.0, ke_after = 0.0;
  double v_rel_after = 0.0;   // separation speed
};

Collision collide(const Scene& s, double v_rel) {
  const double d = s.diameter_m, R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  p.add(Vec3(0.5 * L - 0.505 * d, 0.5 * L, 0.5 * L), R, s.material.density_kg_m3, Vec3(0.5 * v_rel, 0, 0));
  p.add(Vec3(0.5 * L + 0.505 * d, 0.5 * L, 0.5 * L), R, s.material.density_kg_m3, Vec3(-0.5 * v_rel, 0, 0));
  Simulation sim(s, p);
  Collision c;
  c.ke_before = sim.kinetic_energy_j();
  auto overlap = [&] { return d - (sim.particles().position[1] - sim.particles().position[0]).norm(); };
  double prev = overlap(), t_in = -1.0;
  for (int k = 0; k < 10000000; ++k) {
    sim.step();
    const double ov = overlap();
    c.max_overlap_m = std::max(c.max_overlap_m, ov);
    const double t = sim.time_s(), dt = sim.time_step_s();
    if (prev <= 0.0 && ov > 0.0) t_in = t - dt * ov / (ov - prev);
    if (prev > 0.0 && ov <= 0.0) {
      c.duration_s = (t - dt * ov / (ov - prev)) - t_in;
      break;
    }
    prev = ov;
  }
  c.ke_after = sim.kinetic_energy_j();
  c.v_rel_after = sim.particles().velocity[1].x() - sim.particles().velocity[0].x();
  return c;
}

// Hertz with F = k ξ^{3/2}, k = (2/3) E √R̄: energy ½ m* v² = (2/5) k ξ_max^{5/2} and
// T = 2 ∫₀^ξmax dξ / √(v² − (4k/5m*) ξ^{5/2}) = 2.9432 ξ_max / v = 3.218 (m*²/(k² v))^{1/5}.
// (2 ∫₀¹ du/√(1 − u^{5/2}) = 0.8 B(2/5, 1/2) = 2.9432; the often-quoted 2.94 is this factor
// in front of ξ_max/v, and 2.87 the one with the E*, R* of F = (4/3) E* √R* ξ^{3/2}.)
TEST(Collision, UndampedHertzDurationAndEnergy) {
  const double d = 1e-3, v = 0.1;
  Scene s = testing::resolved_scene(testing::isolated_yaml(d),
                                    {{"forces.particle.normal", "true"}, {"material.normal_damping_s", "0"},
                                     {"time_step.value_s", "1e-8"}});
  const Material& m = s.material;
  const double E = m.contact_modulus_pa(), Rbar = d / 4, mstar = 0.5 * testing::sphere_mass(s);
  const double k = 2.0 / 3.0 * E * std::sqrt(Rbar);
  const double xi_max = std::pow(5.0 * mstar * v * v / (4.0 * k), 0.4);
  const double T = 2.9432 * xi_max / v;
  ASSERT_NEAR(T, 3.218 * std::pow(mstar * mstar / (k * k * v), 0.2), 1e-4 * T);
  const Collision c = collide(s, v);
  ASSERT_GT(c.duration_s, 0.0);
  // T ≈ 1.7e-4 s = 17000 steps: the interpolated ends are good to O(dt²/T²) and the
  // scheme to O((dt ω)²) ≈ 1e-8; the constant 2.9432 has 5 digits: 2e-4.
  EXPECT_NEAR(c.duration_s / T, 1.0, 2e-4) << "T = " << T;
  EXPECT_NEAR(c.max_overlap_m / xi_max, 1.0, 1e-4);
  // Velocity Verlet is symplectic: after the contact the energy returns to within the
  // shadow-Hamiltonian error O((dt ω)²) ≈ 1e-8; 1e-6 leaves margin for rounding.
  EXPECT_NEAR(c.ke_after / c.ke_before, 1.0, 1e-6);
}

TEST(Collision, DampedRestitutionMatchesDirectIntegration) {
  const double d = 1e-3;
  for (const double v : {0.01, 0.1, 1.0}) {
    Scene s = testing::resolved_scene(testing::isolated_yaml(d), {{"forces.particle.normal", "true"},
                                                                  {"time_step.value_s", "2e-8"}});
    const Material& m = s.material;
    const double e_ref = testing::restitution_rk4(m.contact_modulus_pa(), d / 4, 0.5 * testing::sphere_mass(s),
                                         m.normal_damping_s, v);
    const Collision c = collide(s, v);
    // dt = 2e-8 s against contacts of 3e-5 … 1.3e-4 s (> 1500 steps): the predicted-velocity
    // dashpot is first-order accurate, error ≈ c dt/m* ≈ 1e-4 … 1e-3 of the damping; 0.5 %.
    EXPECT_NEAR(c.v_rel_after / v / e_ref, 1.0, 5e-3) << "v = " << v << " e_ref = " << e_ref;
  }
}

// forces.normal_law: linear through the engine: a damped oscillator, ω₀ = √(k_n/m*),
// ζ = c_n/(2√(m* k_n)), contact time π/(ω₀√(1 − ζ²)) at any impact speed, restitution
// exp(−πζ/√(1 − ζ²)) (engine/forces/linear_normal.hpp).
TEST(Collision, LinearSpringDashpotContactTimeAndRestitutionMatchTheClosedForm) {
  const double d = 1e-3, k = 1e3, zeta = 0.2;
  for (const double v : {0.01, 0.1}) {
    Scene probe = testing::resolved_scene(testing::isolated_yaml(d));
    const double mstar = 0.5 * testing::sphere_mass(probe), c = 2.0 * zeta * std::sqrt(mstar * k);
    Scene s = testing::resolved_scene(testing::isolated_yaml(d),
                                      {{"forces.particle.normal", "true"}, {"forces.normal_law", "linear"},
                                       {"forces.linear_normal.stiffness_n_m", std::to_string(k)},
                                       {"forces.linear_normal.damping_n_s_m", format_double(c)},
                                       {"time_step.value_s", "1e-8"}});
    ASSERT_EQ(s.normal_law, NormalLaw::linear);
    const double w0 = std::sqrt(k / mstar), wd = w0 * std::sqrt(1.0 - zeta * zeta), tc = M_PI / wd;
    const double e = std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
    const Collision col = collide(s, v);
    // dt = 1e-8 s against t_c = 8.4e-5 s (8400 steps): interpolated ends O((dt/t_c)²), the
    // predicted-velocity dashpot first order in c dt/m* = 1.6e-4.
    EXPECT_NEAR(col.duration_s / tc, 1.0, 1e-4) << "v = " << v;
    EXPECT_NEAR(col.v_rel_after / v / e, 1.0, 1e-3) << "v = " << v;
    // The peak of (v/ω_d) e^{−ζω₀t} sin(ω_d t), at tan(ω_d t) = ω_d/(ζω₀).
    const double tp = std::atan(wd / (zeta * w0)) / wd;
    EXPECT_NEAR(col.max_overlap_m / (v / wd * std::exp(-zeta * w0 * tp) * std::sin(wd * tp)), 1.0, 1e-4);
  }
}

TEST(Collision, LinearNormalLawRefusesTheImplicitDashpot) {
  try {
    testing::resolved_scene(testing::isolated_yaml(1e-3), {{"forces.normal_law", "linear"},
                                                           {"integrator.scheme", "implicit_dashpot"}});
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("forces.normal_law: linear"), std::string::npos) << e.what();
  }
}

// docs/model.md, "Lessons from other DEM codes": a sticky collision (van der Waals on, overdamped 10 µm contact) must stay finite:
// the pair either sticks or separates, without NaN, and the dashpot is derived from Hertz alone.
TEST(Collision, StickyFineCollisionStaysFinite) {
  const double d = 1e-5;
  Scene s = testing::resolved_scene(testing::isolated_yaml(d), {{"forces.particle.normal", "true"},
                                                                {"forces.particle.tangential", "true"},
                                                                {"forces.particle.rolling", "true"},
                                                                {"forces.particle.van_der_waals", "true"}});
  const double R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  p.add(Vec3(0.5 * L - 0.51 * d, 0.5 * L, 0.5 * L), R, 2500.0, Vec3(0.05, 0.01, 0));
  p.add(Vec3(0.5 * L + 0.51 * d, 0.5 * L, 0.5 * L), R, 2500.0, Vec3(-0.05, 0, 0));
  Simulation sim(s, p);
  for (int k = 0; k < 200000; ++k) sim.step();  // 1.2e-4 s: many contact times
  const double gap = (sim.particles().position[1] - sim.particles().position[0]).norm() - d;
  EXPECT_TRUE(std::isfinite(gap));
  EXPECT_LT(gap, 0.0) << "vdW at 2e3 m g and an overdamped contact: the pair sticks";
}

}  // namespace
}  // namespace packsim

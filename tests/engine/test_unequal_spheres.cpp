// Unequal spheres through the engine (the pair kernel, the far kernel, the floor law and the
// integrator): Hertz contact time and restitution with the pair's own R̄ and m*, Eq. 8 for
// R_i ≠ R_j against a direct evaluation, a small sphere on the floor (R_j → ∞), and the
// automatic time step from the most restrictive pair.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene/size_distribution.hpp"
#include "test_support.hpp"
#include "scene/time_step.hpp"

namespace packsim {
namespace {

constexpr double kD = 1e-3;               // particles.diameter_m, the unit of the list
constexpr double kBig = 1e-3, kSmall = 2.5e-4;  // the two diameters, m (ratio 4)

// A binary scene of the two diameters with the given laws (isolated_yaml's others off).
std::string binary_yaml() {
  std::string y = testing::isolated_yaml(kD);
  const std::string mono = "particles: {diameter_m: " + format_double(kD) + ", count: 2}";
  y.replace(y.find(mono), mono.size(),
            "particles: {diameter_m: " + format_double(kD) + ", count: 2, size_distribution: discrete, "
            "discrete: {diameter_ratios: [1.0, 0.25], number_fractions: [0.5, 0.5]}}");
  return y;
}

double mass_of(const Scene& s, double diameter) {
  const double r = 0.5 * diameter;
  return 4.0 / 3.0 * M_PI * r * r * r * s.material.density_kg_m3;
}

// |F_v| of Eq. 8 as printed, in long double.
long double eq8(long double H, long double ri, long double rj, long double h) {
  const long double a = h * h + 2 * ri * h + 2 * rj * h;
  return H / 6 * 64 * ri * ri * ri * rj * rj * rj * (h + ri + rj) / (a * a * (a + 4 * ri * rj) * (a + 4 * ri * rj));
}

struct Contact {
  double duration_s = 0.0, max_overlap_m = 0.0, restitution = 0.0, momentum_ratio = 0.0;
};

// The big and the small sphere on the x axis, surfaces 0.01 d_small apart, approaching at v
// with zero total momentum.
Contact collide(const Scene& s, double v) {
  const double L = s.width_diameters * s.diameter_m, Ra = 0.5 * kBig, Rb = 0.5 * kSmall;
  const double ma = mass_of(s, kBig), mb = mass_of(s, kSmall);
  const double gap0 = 0.01 * kSmall;
  Particles p;
  p.add(Vec3(0.5 * L - Ra - 0.5 * gap0, 0.5 * L, 0.5 * L), Ra, s.material.density_kg_m3,
        Vec3(v * mb / (ma + mb), 0, 0));
  p.add(Vec3(0.5 * L + Rb + 0.5 * gap0, 0.5 * L, 0.5 * L), Rb, s.material.density_kg_m3,
        Vec3(-v * ma / (ma + mb), 0, 0));
  Simulation sim(s, p);
  auto overlap = [&] { return Ra + Rb - (sim.particles().position[1] - sim.particles().position[0]).norm(); };
  Contact c;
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
  const Particles& q = sim.particles();
  c.restitution = (q.velocity[1].x() - q.velocity[0].x()) / v;
  c.momentum_ratio = (ma * q.velocity[0].x() + mb * q.velocity[1].x()) / (ma * v);
  return c;
}

TEST(UnequalSpheres, UndampedHertzDurationUsesTheirRbarAndMstar) {
  const double v = 0.1;
  const Scene s = testing::resolved_scene(binary_yaml(), {{"forces.particle.normal", "true"},
                                                          {"material.normal_damping_s", "0"},
                                                          {"time_step.value_s", "5e-9"}});
  const double E = s.material.contact_modulus_pa();
  const double Rbar = (0.5 * kBig) * (0.5 * kSmall) / (0.5 * kBig + 0.5 * kSmall);
  const double ma = mass_of(s, kBig), mb = mass_of(s, kSmall), mstar = ma * mb / (ma + mb);
  // As in test_collision: ½ m* v² = (2/5) k ξ^{5/2}, T = 2.9432 ξ_max / v, k = (2/3) E √R̄.
  const double k = 2.0 / 3.0 * E * std::sqrt(Rbar);
  const double xi_max = std::pow(5.0 * mstar * v * v / (4.0 * k), 0.4);
  const double T = 2.9432 * xi_max / v;
  const Contact c = collide(s, v);
  EXPECT_NEAR(c.duration_s / T, 1.0, 2e-4) << "T = " << T;
  EXPECT_NEAR(c.max_overlap_m / xi_max, 1.0, 1e-4);
  EXPECT_NEAR(c.restitution, 1.0, 1e-6);
  EXPECT_NEAR(c.momentum_ratio, 0.0, 1e-12);
  // The equal-sphere values of either diameter are far off: the test tells them apart.
  const double T_small = 2.9432 * std::pow(5.0 * 0.5 * mb * v * v / (4.0 * k * std::sqrt(0.5)), 0.4) / v;
  EXPECT_GT(std::fabs(T_small / T - 1.0), 0.1);
}

TEST(UnequalSpheres, DampedRestitutionMatchesDirectIntegrationWithTheirRbarAndMstar) {
  const Scene s = testing::resolved_scene(binary_yaml(), {{"forces.particle.normal", "true"},
                                                          {"time_step.value_s", "1e-8"}});
  const double E = s.material.contact_modulus_pa(), gamma = s.material.normal_damping_s;
  const double Rbar = (0.5 * kBig) * (0.5 * kSmall) / (0.5 * kBig + 0.5 * kSmall);
  const double ma = mass_of(s, kBig), mb = mass_of(s, kSmall), mstar = ma * mb / (ma + mb);
  for (const double v : {0.01, 0.1, 1.0}) {
    const double e_ref = testing::restitution_rk4(E, Rbar, mstar, gamma, v);
    const Contact c = collide(s, v);
    ASSERT_GT(e_ref, 0.0);
    EXPECT_NEAR(c.restitution / e_ref, 1.0, 2e-3) << "v = " << v << ", e_ref = " << e_ref;
    EXPECT_NEAR(c.momentum_ratio, 0.0, 1e-12);
  }
}

// Eq. 8 on each of an unequal pair, near (within the skin) and far (beyond it), from the
// forces the engine evaluates at construction, against the printed formula.
TEST(UnequalSpheres, VanDerWaalsNearAndFarPairsMatchEq8) {
  const Scene s = testing::resolved_scene(binary_yaml(), {{"forces.particle.van_der_waals", "true"},
                                                          {"van_der_waals.cutoff_gap_m", "5e-4"}});
  const double L = s.width_diameters * s.diameter_m, Ra = 0.5 * kBig, Rb = 0.5 * kSmall;
  const double skin = s.skin_diameters * s.diameter_m;
  for (const double gap : {3e-9, 0.3 * skin, 2.0 * skin, 4.0 * skin}) {
    Particles p;
    p.add(Vec3(0.5 * L - Ra - 0.5 * gap, 0.5 * L, 0.5 * L), Ra, s.material.density_kg_m3);
    p.add(Vec3(0.5 * L + Rb + 0.5 * gap, 0.5 * L, 0.5 * L), Rb, s.material.density_kg_m3);
    const Simulation sim(s, p);
    const double h = (sim.particles().position[1] - sim.particles().position[0]).norm() - Ra - Rb;
    const double expected = static_cast<double>(eq8(s.material.hamaker_j, Ra, Rb, h));
    EXPECT_NEAR(sim.particles().force[0].x() / expected, 1.0, 1e-12) << "gap " << gap;  // +x: towards b
    EXPECT_NEAR(sim.particles().force[1].x() / -expected, 1.0, 1e-12) << "gap " << gap;
    EXPECT_EQ(sim.pairs().size() == 1, gap < skin) << "near pair expected within the skin";
    // The equal-sphere force of either radius differs by far more than the tolerance.
    EXPECT_GT(std::fabs(eq8(s.material.hamaker_j, Rb, Rb, h) / expected - 1.0), 0.1);
  }
}

// The small sphere dropped onto the floor: contact time of Hertz with R̄ = R, m* = m, and the
// floor's van der Waals limit (2 H_a/3) R³/(h² (h + 2R)²).
TEST(UnequalSpheres, SmallSphereOnTheFloorIsTheInfiniteRadiusLimit) {
  const double v = 0.1;
  const Scene s = testing::resolved_scene(binary_yaml(), {{"box.floor", "true"},
                                                          {"forces.floor.normal", "true"},
                                                          {"material.normal_damping_s", "0"},
                                                          {"time_step.value_s", "2e-9"}});
  const double R = 0.5 * kSmall, m = mass_of(s, kSmall), E = s.material.contact_modulus_pa();
  Particles p;
  p.add(Vec3(0.5e-3, 0.5e-3, R + 1e-7), R, s.material.density_kg_m3, Vec3(0, 0, -v));
  Simulation sim(s, p);
  const double k = 2.0 / 3.0 * E * std::sqrt(R);
  const double xi_max = std::pow(5.0 * m * v * v / (4.0 * k), 0.4), T = 2.9432 * xi_max / v;
  double prev = R - sim.particles().position[0].z(), t_in = -1.0, duration = 0.0;
  for (int n = 0; n < 10000000 && duration == 0.0; ++n) {
    sim.step();
    const double ov = R - sim.particles().position[0].z(), t = sim.time_s(), dt = sim.time_step_s();
    if (prev <= 0.0 && ov > 0.0) t_in = t - dt * ov / (ov - prev);
    if (prev > 0.0 && ov <= 0.0) duration = (t - dt * ov / (ov - prev)) - t_in;
    prev = ov;
  }
  EXPECT_NEAR(duration / T, 1.0, 2e-4);
  EXPECT_NEAR(sim.particles().velocity[0].z() / v, 1.0, 1e-6);

  const Scene w = testing::resolved_scene(binary_yaml(), {{"box.floor", "true"},
                                                          {"forces.floor.van_der_waals", "true"},
                                                          {"van_der_waals.cutoff_gap_m", "1e-4"}});
  for (const double gap : {2e-9, 1e-6, 5e-5}) {
    Particles q;
    q.add(Vec3(0.5e-3, 0.5e-3, R + gap), R, w.material.density_kg_m3);
    const Simulation at(w, q);
    const long double H = w.material.hamaker_j, h = at.particles().position[0].z() - R;
    const long double expected = 2 * H / 3 * R * R * R / (h * h * (h + 2 * R) * (h + 2 * R));
    EXPECT_NEAR(at.particles().force[0].z() / -static_cast<double>(expected), 1.0, 1e-12) << "gap " << gap;
  }
}

// The automatic step of a binary scene: each elastic limit is the least of the smallest
// spheres' pair, the smallest against the largest, and the smallest on the floor (computed
// here from the formulas of engine/README.md).
TEST(UnequalSpheres, TimeStepComesFromTheMostRestrictivePair) {
  const Scene s = testing::resolved_scene(binary_yaml(), {{"forces.particle.normal", "true"},
                                                          {"box.floor", "true"},
                                                          {"forces.floor.normal", "true"}});
  const TimeStepLimits l = time_step_limits(s);
  const double E = s.material.contact_modulus_pa(), v2 = s.gravity_m_s2 * s.diameter_m;  // no drive: √(g d)
  const auto limit = [&](double Ri, double Rj, bool floor) {
    const double mi = mass_of(s, 2 * Ri), mj = floor ? INFINITY : mass_of(s, 2 * Rj);
    const double Rbar = floor ? Ri : Ri * Rj / (Ri + Rj), mstar = floor ? mi : mi * mj / (mi + mj);
    const double xi = std::pow(15.0 * mstar * v2 / (8.0 * E * std::sqrt(Rbar)), 0.4);
    return std::sqrt(mstar / (E * std::sqrt(Rbar * xi)));
  };
  const double Rs = 0.5 * kSmall, Rl = 0.5 * kBig;
  const double expected = std::min({limit(Rs, Rs, false), limit(Rs, Rl, false), limit(Rs, 0, true)});
  EXPECT_NEAR(l.normal_elastic_s / expected, 1.0, 1e-12);
  EXPECT_LT(l.normal_elastic_s, 0.5 * limit(Rl, Rl, false));  // not the large spheres' step
  EXPECT_EQ(rest_diameter_m(s), kSmall);
  EXPECT_NEAR(*s.window_s, s.window_sqrt_d_over_g * std::sqrt(kSmall / s.gravity_m_s2), 1e-15);
}

}  // namespace
}  // namespace packsim

// The implicit dashpot (integrator.scheme: implicit_dashpot) against exact and independent
// results, and both schemes at the size extremes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"
#include "scene/stability.hpp"
#include "scene/time_step.hpp"

namespace packsim {
namespace {

// Two equal spheres on the x axis, centres `gap_d` diameters apart, approaching at v_rel.
Particles head_on(const Scene& s, double v_rel, double centre_distance_d) {
  const double d = s.diameter_m, L = s.width_diameters * d, h = 0.5 * centre_distance_d * d;
  Particles p;
  p.add(Vec3(0.5 * L - h, 0.5 * L, 0.5 * L), 0.5 * d, s.material.density_kg_m3, Vec3(0.5 * v_rel, 0, 0));
  p.add(Vec3(0.5 * L + h, 0.5 * L, 0.5 * L), 0.5 * d, s.material.density_kg_m3, Vec3(-0.5 * v_rel, 0, 0));
  return p;
}

double overlap(const Simulation& sim, double d) {
  return d - (sim.particles().position[1] - sim.particles().position[0]).norm();
}

// The relative coordinate of the pair, m* ξ'' = −(2/3) E √R̄ ξ^{3/2} − γ_n E √R̄ √ξ ξ',
// by RK4 at a step far inside its own stability (h = 1e-3 m*/c_max): ξ at the times asked.
std::vector<double> overlap_rk4(double E, double Rbar, double mstar, double gamma, double v0,
                                double xi0, const std::vector<double>& times) {
  const double ke = E * std::sqrt(Rbar);
  auto acc = [&](double x, double u) {
    const double xp = std::max(x, 0.0);
    return (-(2.0 / 3.0) * ke * xp * std::sqrt(xp) - gamma * ke * std::sqrt(xp) * u) / mstar;
  };
  // The largest damping rate: at the largest overlap, bounded by the elastic energy of v0.
  const double xi_bound = std::pow(15.0 * mstar * v0 * v0 / (8.0 * ke), 0.4) + std::abs(xi0);
  const double h = 1e-3 * mstar / (gamma * ke * std::sqrt(xi_bound));
  std::vector<double> out;
  double x = xi0, u = v0, t = 0.0;
  for (const double target : times) {
    while (t < target) {
      const double step = std::min(h, target - t);
      const double k1x = u, k1u = acc(x, u);
      const double k2x = u + 0.5 * step * k1u, k2u = acc(x + 0.5 * step * k1x, u + 0.5 * step * k1u);
      const double k3x = u + 0.5 * step * k2u, k3u = acc(x + 0.5 * step * k2x, u + 0.5 * step * k2u);
      const double k4x = u + step * k3u, k4u = acc(x + step * k3x, u + step * k3u);
      x += step / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      u += step / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
      t += step;
    }
    out.push_back(x);
  }
  return out;
}

// A compressed 10 µm contact released from rest: overdamped (c dt/m* ≈ 5 per step at the
// step used, dt = 2e-7 s), it creeps apart, ξ' ≈ −(2/3) ξ/γ_n (force balance of Eq. 5 with
// inertia negligible), i.e. ξ decays with the time constant 1.5 γ_n = 3e-5 s. The implicit
// scheme at about 5× the explicit dashpot limit must follow the exact solution of the ODE.
// (Released rather than struck: an impact at v0 moves v0 dt into the contact in its first
// step whatever the dashpot scheme, which is an impact-resolution error, not the dashpot's.)
TEST(ImplicitDashpot, OverdampedContactFollowsExactSolution) {
  const double d = 1e-5, xi0 = 2e-8, dt = 2e-7;
  const Scene s = testing::resolved_scene(
      testing::isolated_yaml(d), {{"forces.particle.normal", "true"},
                                  {"integrator.scheme", "implicit_dashpot"},
                                  {"time_step.value_s", format_double(dt)}});
  const Material& m = s.material;
  const double E = m.contact_modulus_pa(), Rbar = d / 4, mstar = 0.5 * testing::sphere_mass(s);
  Simulation sim(s, head_on(s, 0.0, 1.0 - xi0 / d));
  const std::vector<double> times{1e-5, 2e-5, 4e-5, 8e-5};
  const std::vector<double> ref = overlap_rk4(E, Rbar, mstar, m.normal_damping_s, 0.0, xi0, times);
  double xi_max = 0.0;
  std::size_t next = 0;
  std::vector<double> got;
  while (next < times.size()) {
    sim.step();
    xi_max = std::max(xi_max, overlap(sim, d));
    if (sim.time_s() >= times[next] - 0.5 * dt) {
      got.push_back(overlap(sim, d));
      ++next;
    }
  }
  // The step really is far beyond the explicit limit: λ = c dt/m* at the deepest overlap.
  const double lambda = m.normal_damping_s * E * std::sqrt(Rbar * xi_max) * dt / mstar;
  ASSERT_GT(lambda, 4.0) << "explicit limit is λ < 1";
  for (std::size_t k = 0; k < times.size(); ++k) {
    // The splitting is first order in dt over the creep time 1.5 γ_n: dt/(1.5 γ_n) = 0.7 %
    // per unit of the solution; 2 % allows a factor ~3 on that estimate. (At 4e-7 s the
    // impact itself is no longer resolved: the first contact step moves v0 dt = 4e-9 m, 5x the
    // exact maximum overlap, and the creep starts from the wrong depth.)
    EXPECT_NEAR(got[k] / ref[k], 1.0, 0.02) << "t = " << times[k] << " s, exact " << ref[k];
    std::printf("overdamped creep: t = %.0e s, implicit/exact overlap = %.5f\n", times[k], got[k] / ref[k]);
  }
  // The same step in the explicit scheme is unstable and must be refused, not run.
  Scene e = s;
  e.scheme = IntegratorScheme::explicit_dashpot;
  Simulation ex(e, head_on(e, 0.0, 1.0 - xi0 / d));
  EXPECT_THROW(
      {
        for (int k = 0; k < 2000; ++k) ex.step();
        ex.run();
      },
      InstabilityError);
}

// The velocity the contacts see in a creeping contact (the one above): the contact moves at
// the force-balance speed f/c, but a(t) without the dashpot (its impulses are not a force)
// adds (dt/2) f/m* = (λ/2) f/c to the "predicted" v*, λ = c dt/m*: several times the creep
// itself (8× here). With predicted_with_dashpot, v* = 2 v(t+dt/2) − v(t) (the impulses
// included, as the explicit a(t) includes its dashpot) must match the relative velocity the
// step then produces.
TEST(ImplicitDashpot, ContactVelocityWithTheDashpotFollowsTheCreep) {
  const double d = 1e-5, xi0 = 2e-8, dt = 2e-7;
  double error[2];
  for (const bool with_dashpot : {false, true}) {
    const Scene s = testing::resolved_scene(
        testing::isolated_yaml(d), {{"forces.particle.normal", "true"},
                                    {"integrator.scheme", "implicit_dashpot"},
                                    {"integrator.contact_velocity", with_dashpot ? "predicted_with_dashpot" : "predicted"},
                                    {"time_step.value_s", format_double(dt)}});
    Simulation sim(s, head_on(s, 0.0, 1.0 - xi0 / d));
    for (int k = 0; k < 20; ++k) sim.step();  // past the release transient, into the creep
    const auto relative = [](const std::vector<Vec3>& v) { return (v[1] - v[0]).x(); };
    sim.step();
    const double predicted = relative(sim.contact_velocity());  // seen at t+dt by this step's forces
    const double actual = relative(sim.particles().velocity);   // v(t+dt) after the step
    ASSERT_GT(actual, 0.0) << "the contact creeps apart";
    error[with_dashpot] = std::abs(predicted / actual - 1.0);
    std::printf("creeping contact: %s v* / v(t+dt) = %.4f\n", with_dashpot ? "predicted_with_dashpot" : "predicted",
                predicted / actual);
  }
  EXPECT_GT(error[0], 1.0) << "the plain prediction overshoots by about λ/2";
  EXPECT_LT(error[1], 0.05);
}

// An underdamped 1000 µm collision: restitution of the implicit scheme against the direct
// integration of Eq. 5 at the automatic step, as for the explicit scheme.
TEST(ImplicitDashpot, UnderdampedRestitutionUnchanged) {
  const double d = 1e-3;
  for (const double v : {0.01, 0.1, 1.0}) {
    const Scene s = testing::resolved_scene(
        testing::isolated_yaml(d), {{"forces.particle.normal", "true"},
                                    {"integrator.scheme", "implicit_dashpot"},
                                    {"time_step.value_s", "2e-8"}});
    const Material& m = s.material;
    const double e_ref = testing::restitution_rk4(m.contact_modulus_pa(), d / 4, 0.5 * testing::sphere_mass(s),
                                                  m.normal_damping_s, v);
    Simulation sim(s, head_on(s, v, 1.001));
    double prev = overlap(sim, d);
    bool touched = false;
    for (int k = 0; k < 10000000; ++k) {
      sim.step();
      const double ov = overlap(sim, d);
      touched |= ov > 0.0;
      if (touched && prev > 0.0 && ov <= 0.0) break;
      prev = ov;
    }
    const double e = (sim.particles().velocity[1].x() - sim.particles().velocity[0].x()) / v;
    // Contacts of 3e-5 … 1.3e-4 s at dt = 2e-8 s; backward Euler on the dashpot differs from
    // the exact damping at O(c dt/m*) ≈ 1e-4 … 1e-3: the same 0.5 % as the explicit test.
    EXPECT_NEAR(e / e_ref, 1.0, 5e-3) << "v = " << v << " e_ref = " << e_ref;
  }
}

// Both schemes at the extremes: a k×k×k cluster with every law on, dropped onto the floor,
// at the automatic step: no NaN, the kinetic energy never exceeds what gravity and van der
// Waals supply (the guard in Simulation throws otherwise), and the cluster comes to rest.
RunSummary settle_cluster(double d, const std::string& scheme, double max_time_s, int k = 3,
                          const std::string& window = "auto", double safety = 0.05,
                          const std::string& contact_velocity = "predicted") {
  const Scene s = testing::resolved_scene(
      "particles: {count: " + std::to_string(k * k * k) + ", diameter_m: " + format_double(d) + "}\n"
      "box: {width_diameters: 6}\n"
      "integrator: {scheme: " + scheme + ", contact_velocity: " + contact_velocity + "}\n"
      "time_step: {safety_factor: " + format_double(safety) + "}\n"
      "end: {max_time_s: " + format_double(max_time_s) + ", window_s: " + window + "}\n");
  const double R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      for (int c = 0; c < k; ++c)  // a loose block, centres 1.2 d apart, 2 d above the floor
        p.add(Vec3(0.3 * L + 1.2 * d * a, 0.3 * L + 1.2 * d * b, 2.0 * d + 1.2 * d * c), R,
              s.material.density_kg_m3);
  Simulation sim(s, p);
  const RunSummary r = sim.run();
  EXPECT_EQ(r.stop_reason, "settled") << "d = " << d << " " << scheme;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    EXPECT_TRUE(sim.particles().position[i].allFinite());
    EXPECT_GT(sim.particles().position[i].z(), 0.0);
  }
  return r;
}

TEST(ImplicitDashpot, OneMillimetreClusterSettlesInBothSchemes) {
  EXPECT_EQ(settle_cluster(1e-3, "explicit", 1.0).dashpot_max_sweeps, 0);  // no dashpot stage
  const RunSummary r = settle_cluster(1e-3, "implicit_dashpot", 1.0);
  EXPECT_GE(r.dashpot_max_sweeps, 1);
  EXPECT_EQ(r.dashpot_capped, 0);
}

TEST(ImplicitDashpot, OneMicronClusterSettlesImplicitly) {
  // The explicit scheme needs 5.5e-12 s steps at 1 µm (1e8 steps here): only the implicit one
  // is run to rest; the explicit one is checked at its step for a short while below.
  // 2×2×2: at 1 µm the van der Waals reach (2.8 d) lists every pair of a small cluster.
  // The at-rest window is shortened from 5 √(d/g) = 1.6 ms (3e6 steps) to 0.2 ms: the
  // cluster's contacts relax in ~1.5 γ_n = 3e-5 s, so 0.2 ms still spans several of them.
  const RunSummary r = settle_cluster(1e-6, "implicit_dashpot", 0.01, 2, "2.0e-4");
  EXPECT_EQ(r.dashpot_capped, 0);  // every application converged within the cap
  std::printf("1 µm cluster, factor 0.05: at most %lld sweeps per application\n",
              static_cast<long long>(r.dashpot_max_sweeps));
}

TEST(ImplicitDashpot, OneMicronClusterSettlesAtFactorsPointTwoAndPointFour) {
  // Factor 0.2 at 1 µm (c dt/m* ≈ 30 per contact): with a single sweep contact loops ratcheted
  // there (engine/README.md); converged sweeps settle, with either contact velocity; and at
  // factor 0.4 with predicted_with_dashpot, the setting of studies/table2_recommended.yaml.
  struct Case { double factor; const char* velocity; };
  for (const Case c : {Case{0.2, "predicted"}, Case{0.2, "predicted_with_dashpot"}, Case{0.4, "predicted_with_dashpot"}}) {
    const RunSummary r = settle_cluster(1e-6, "implicit_dashpot", 0.01, 2, "2.0e-4", c.factor, c.velocity);
    std::printf("1 µm cluster, factor %.1f, %s: at most %lld sweeps per application, %lld capped\n", c.factor,
                c.velocity, static_cast<long long>(r.dashpot_max_sweeps), static_cast<long long>(r.dashpot_capped));
  }
}

TEST(ImplicitDashpot, AutomaticStepIsLimitedByElasticScalesOnly) {
  for (const double d : {1e-6, 1e-3}) {
    const std::string base = "particles: {diameter_m: " + format_double(d) + "}\n";
    const TimeStepLimits ex = time_step_limits(testing::resolved_scene(base));
    const TimeStepLimits im = time_step_limits(testing::resolved_scene(base + "integrator: {scheme: implicit_dashpot}\n"));
    EXPECT_FALSE(im.dashpot_binds);
    EXPECT_NE(im.binding, "dashpot");
    EXPECT_GE(im.chosen_s, ex.chosen_s);
    if (d == 1e-6) {
      EXPECT_GT(im.chosen_s / ex.chosen_s, 20.0) << "the implicit step must be at least 20x the explicit one at 1 µm (docs/measurements.md §2)";
    }
  }
}

// A step past stability in the implicit scheme (past the elastic limit) is caught too.
TEST(ImplicitDashpot, StepPastElasticStabilityIsCaught) {
  const double d = 1e-3;
  const Scene s = testing::resolved_scene(
      "particles: {count: 27, diameter_m: 1.0e-3}\nbox: {width_diameters: 4}\n"
      "integrator: {scheme: implicit_dashpot}\ntime_step: {value_s: 1.0e-4}\nend: {max_time_s: 0.5}\n");
  const double R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  for (int a = 0; a < 27; ++a) p.add(Vec3(0.2 * L + 0.9 * d * (a % 3), 0.2 * L + 0.9 * d * ((a / 3) % 3), R + 1.01 * d * (a / 9)), R, 2500.0);
  Simulation sim(s, p);
  EXPECT_THROW(sim.run(), InstabilityError);
}

}  // namespace
}  // namespace packsim

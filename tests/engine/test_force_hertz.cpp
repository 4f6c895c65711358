// Tests of the normal contact law of Eq. 5 (engine/forces/hertz_normal.hpp, HertzDashpot).
//
// Two kinds of reference:
// - undamped: Hertz theory. For m* ξ'' = −k ξ^{3/2}, k = (2/3) E √R̄, energy conservation
//   ½ m* v0² = (2/5) k ξ_max^{5/2} gives ξ_max = (5 m* v0² / (4k))^{2/5} and the duration
//     T = 2 ∫₀^ξmax dξ / ξ'(ξ) = 2 (ξ_max/v0) ∫₀¹ dx/√(1 − x^{5/2})
//       = 2 (ξ_max/v0) (2/5) B(2/5, 1/2) = 2.94328 ξ_max/v0
//       = 2.94328 (5/4)^{2/5} (m*²/(k² v0))^{1/5} = 3.21807 (m*²/(k² v0))^{1/5}.
//   (The familiar 2.87 (m*²/(E*² R* v0))^{1/5} is the same number for k = (4/3)E*√R*.)
// - damped: an independent integration of the scalar ODE of Eq. 5, written here from the
//   material constants in long double, not through the header.
//
// The header path integrates the two-body problem in 3D relative coordinates (r = r_i − r_j
// along an oblique direction), forming the overlap, normal and normal velocity from r and v
// as the engine does, and calling HertzDashpot::force at every RK4 stage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "forces/contact_geometry.hpp"
#include "forces/hertz_normal.hpp"
#include "forces/material.hpp"

namespace packsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ∫₀¹ dx/√(1 − x^{5/2}) = (2/5) B(2/5, 1/2) = 1.4716...
double hertz_duration_integral() {
  return 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
}

double sphere_mass(const Material& mat, double radius) {
  return 4.0 / 3.0 * kPi * radius * radius * radius * mat.density_kg_m3;
}

struct Pair {
  double ri, rj;  // radii, m
  double mi, mj;  // masses, kg
  double reduced_radius() const { return ri * rj / (ri + rj); }
  double reduced_mass() const { return mi * mj / (mi + mj); }
};

Pair equal_spheres(const Material& mat, double diameter) {
  const double r = 0.5 * diameter;
  return {r, r, sphere_mass(mat, r), sphere_mass(mat, r)};
}

// Hertz theory for F = k ξ^{3/2}.
struct HertzTheory {
  double k, m, v0;
  double max_overlap() const { return std::pow(5.0 * m * v0 * v0 / (4.0 * k), 0.4); }
  double duration() const { return 2.0 * hertz_duration_integral() * max_overlap() / v0; }
};

struct Collision {
  double duration_s = 0.0;
  double exit_normal_speed = 0.0;   // v_ij·n̂ at separation (> 0: separating)
  double max_overlap_m = 0.0;
  double max_energy_error = 0.0;    // max |E(t)/E0 − 1| with E = ½m*v² + (2/5)kξ^{5/2}
  double min_total_force_n = 0.0;   // most negative F_n seen (tension)
  bool separated = false;
};

// Header path: the relative motion m* dv/dt = F_n(r, v) n̂ in 3D, RK4 with a fixed step,
// from first touch at speed v0 until the surfaces part (overlap back to ≤ 0).
Collision collide_with_header(const HertzDashpot& law, const Pair& p, double v0, double dt,
                              long max_steps) {
  const Vec3 n0 = Vec3(1.0, 2.0, 2.0) / 3.0;  // oblique, so all three components carry it
  const double rsum = p.ri + p.rj;
  const double mstar = p.reduced_mass();
  const double k = (2.0 / 3.0) * law.contact_modulus_pa * std::sqrt(p.reduced_radius());
  Collision out;

  auto overlap_of = [&](const Vec3& r) { return rsum - r.norm(); };
  auto accel = [&](const Vec3& r, const Vec3& v, double* total) -> Vec3 {
    const double d = r.norm();
    ContactGeometry g;
    g.overlap_m = rsum - d;
    if (g.overlap_m <= 0.0) { if (total) *total = 0.0; return Vec3::Zero(); }
    g.normal = r / d;
    g.gap_m = -g.overlap_m;
    g.radius_i_m = p.ri;
    g.radius_j_m = p.rj;
    g.effective_radius_m = p.reduced_radius();
    g.effective_mass_kg = mstar;
    g.relative_velocity = v;
    g.normal_velocity = v.dot(g.normal);
    g.tangential_velocity = Vec3::Zero();
    const double f = law.force(g).total_n;
    if (total) *total = f;
    return (f / mstar) * g.normal;
  };

  Vec3 r = rsum * n0, v = -v0 * n0;
  const double e0 = 0.5 * mstar * v0 * v0;
  double t = 0.0, xi_prev = 0.0;
  for (long step = 0; step < max_steps; ++step) {
    const Vec3 k1v = accel(r, v, nullptr), k1r = v;
    const Vec3 k2v = accel(r + 0.5 * dt * k1r, v + 0.5 * dt * k1v, nullptr), k2r = v + 0.5 * dt * k1v;
    const Vec3 k3v = accel(r + 0.5 * dt * k2r, v + 0.5 * dt * k2v, nullptr), k3r = v + 0.5 * dt * k2v;
    const Vec3 k4v = accel(r + dt * k3r, v + dt * k3v, nullptr), k4r = v + dt * k3v;
    r += dt / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
    v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    const double xi = overlap_of(r);
    if (xi <= 0.0 && step > 0) {
      // Linear interpolation of the crossing: ξ is ≈ linear in t near ξ = 0.
      out.duration_s = t + dt * xi_prev / (xi_prev - xi);
      out.exit_normal_speed = v.dot(r.normalized());
      out.separated = true;
      return out;
    }
    t += dt;
    xi_prev = xi;
    out.max_overlap_m = std::max(out.max_overlap_m, xi);
    const double e = 0.5 * mstar * v.squaredNorm() + 0.4 * k * std::pow(std::max(xi, 0.0), 2.5);
    out.max_energy_error = std::max(out.max_energy_error, std::abs(e / e0 - 1.0));
    double f = 0.0;
    accel(r, v, &f);
    out.min_total_force_n = std::min(out.min_total_force_n, f);
  }
  return out;
}

// Independent path: Eq. 5 typed from the material constants, as a scalar ODE in the overlap,
//   m* ξ'' = −(2/3) E √R̄ ξ^{3/2} − γ_n E √R̄ √ξ ξ'     (v_ij·n̂ = −ξ'),
// optionally clipped at zero tension, long double RK4. Returns the exit speed (−ξ' at the
// ξ = 0 crossing) and the duration.
struct Scalar { long double duration, exit_speed; bool separated; };

Scalar collide_direct(double youngs, double poisson, double gamma_n, double ri, double rj,
                      double density, double v0, bool clip, long steps_per_unit, double t_unit,
                      long max_steps) {
  const long double pi = 3.14159265358979323846264338327950288L;
  const long double E = (long double)youngs / (1.0L - (long double)poisson * poisson);
  const long double Rb = (long double)ri * rj / ((long double)ri + rj);
  const long double mi = 4.0L / 3.0L * pi * (long double)ri * ri * ri * density;
  const long double mj = 4.0L / 3.0L * pi * (long double)rj * rj * rj * density;
  const long double m = mi * mj / (mi + mj);
  const long double a = E * std::sqrt(Rb);
  auto acc = [&](long double x, long double w) -> long double {  // x = ξ, w = ξ'
    if (x <= 0.0L) return 0.0L;
    long double f = (2.0L / 3.0L) * a * x * std::sqrt(x) + gamma_n * a * std::sqrt(x) * w;
    if (clip && f < 0.0L) f = 0.0L;  // f is the repulsive force magnitude
    return -f / m;
  };
  const long double h = (long double)t_unit / steps_per_unit;
  long double x = 0.0L, w = v0, t = 0.0L, x_prev = 0.0L;
  for (long s = 0; s < max_steps; ++s) {
    const long double k1x = w, k1w = acc(x, w);
    const long double k2x = w + 0.5L * h * k1w, k2w = acc(x + 0.5L * h * k1x, w + 0.5L * h * k1w);
    const long double k3x = w + 0.5L * h * k2w, k3w = acc(x + 0.5L * h * k2x, w + 0.5L * h * k2w);
    const long double k4x = w + h * k3w, k4w = acc(x + h * k3x, w + h * k3w);
    x += h / 6.0L * (k1x + 2.0L * k2x + 2.0L * k3x + k4x);
    w += h / 6.0L * (k1w + 2.0L * k2w + 2.0L * k3w + k4w);
    if (x <= 0.0L && s > 0) return {t + h * x_prev / (x_prev - x), -w, true};
    t += h;
    x_prev = x;
  }
  return {t, -w, false};
}

HertzDashpot law_of(const Material& mat, bool damped, bool clip = false) {
  HertzDashpot law;
  law.contact_modulus_pa = mat.contact_modulus_pa();
  law.damping_s = damped ? mat.normal_damping_s : 0.0;
  law.clip_tension = clip;
  return law;
}

// ---------------------------------------------------------------------------------------
// Undamped: duration against Hertz theory, energy conserved.

// RK4 at 1e5 steps per contact. Truncation is negligible there; what is left is rounding:
// the overlap is R_i + R_j − |r| with |r| ~ d and ξ_max down to 1.4e-7 m at 1 mm and
// 1 mm/s, i.e. ~1e-12 relative per evaluation, accumulated over 1e5 steps. Measured
// worst cases: duration 6e-11, exit speed 6e-12, energy 2e-10 (all at v0 = 1 mm/s).
// The tolerances leave ≥ 10× margin and are far below the ≥ 1e-2 shift a wrong k, E or R̄
// would cause (the duration goes as k^{-2/5}).
constexpr long kStepsPerContact = 100000;
constexpr double kDurationRelTol = 1e-9;
constexpr double kExitSpeedRelTol = 1e-9;  // elastic: |v_out| = v0
constexpr double kEnergyRelTol = 2e-9;     // max drift of ½m*v² + (2/5)kξ^{5/2} in contact
constexpr double kMaxOverlapRelTol = 1e-6; // sampled at steps: (dt/T)² ~ 1e-10 plus rounding

TEST(ForceHertz, ConstantInHertzDurationFormula) {
  // 2 ∫₀¹ (1 − x^{5/2})^{-1/2} dx = 2.94328 (ξ_max/v0); with ξ_max written out the
  // prefactor of (m*²/(k²v0))^{1/5} is 2.94328·(5/4)^{2/5} = 3.21807.
  EXPECT_NEAR(2.0 * hertz_duration_integral(), 2.94328, 5e-6);  // 6 digits as quoted
  EXPECT_NEAR(2.0 * hertz_duration_integral() * std::pow(1.25, 0.4), 3.21807, 5e-6);
}

void check_undamped(double diameter, double v0) {
  const Material mat;
  const Pair p = equal_spheres(mat, diameter);
  const HertzDashpot law = law_of(mat, false);
  const double k = (2.0 / 3.0) * mat.contact_modulus_pa() * std::sqrt(p.reduced_radius());
  const HertzTheory th{k, p.reduced_mass(), v0};
  const double T_formula = 3.21807 * std::pow(th.m * th.m / (k * k * v0), 0.2);
  ASSERT_NEAR(th.duration() / T_formula, 1.0, 2e-6);  // the two theory forms agree

  const double dt = th.duration() / kStepsPerContact;
  const Collision c = collide_with_header(law, p, v0, dt, 3 * kStepsPerContact);
  ASSERT_TRUE(c.separated);
  EXPECT_NEAR(c.duration_s / th.duration(), 1.0, kDurationRelTol)
      << "d = " << diameter << " m, v0 = " << v0 << " m/s";
  EXPECT_NEAR(c.exit_normal_speed / v0, 1.0, kExitSpeedRelTol);
  EXPECT_NEAR(c.max_overlap_m / th.max_overlap(), 1.0, kMaxOverlapRelTol);
  EXPECT_LT(c.max_energy_error, kEnergyRelTol);
  EXPECT_GE(c.min_total_force_n, 0.0);  // no dashpot, no tension
  std::printf("  undamped d=%g um v0=%g m/s: T/T_hertz-1 = %.2e, |v_out|/v0-1 = %.2e, "
              "max energy error %.2e\n", diameter * 1e6, v0, c.duration_s / th.duration() - 1.0,
              c.exit_normal_speed / v0 - 1.0, c.max_energy_error);
}

TEST(ForceHertz, UndampedHeadOnMatchesHertzTheory1um) {
  for (double v0 : {1e-3, 1e-1, 1.0}) check_undamped(1e-6, v0);
}

TEST(ForceHertz, UndampedHeadOnMatchesHertzTheory1000um) {
  for (double v0 : {1e-3, 1e-1, 1.0}) check_undamped(1e-3, v0);
}

TEST(ForceHertz, ElasticPartIsHertzAndStiffnessIsItsDerivative) {
  const Material mat;
  const HertzDashpot law = law_of(mat, true);
  const double rb = 2.5e-4, xi = 3e-7;
  ContactGeometry g{};
  g.normal = Vec3::UnitZ();
  g.overlap_m = xi;
  g.effective_radius_m = rb;
  g.normal_velocity = 0.0;
  const auto r = law.force(g);
  const double E = 1.0e7 / (1.0 - 0.29 * 0.29);
  // A few roundings of double arithmetic: 1e-14.
  EXPECT_NEAR(r.elastic_n / ((2.0 / 3.0) * E * std::sqrt(rb) * std::pow(xi, 1.5)), 1.0, 1e-14);
  EXPECT_EQ(r.damping_n, 0.0);
  // Central difference of the elastic force, step 1e-4 ξ: truncation (δ/ξ)² ~ 1e-8.
  const double d = 1e-4 * xi;
  g.overlap_m = xi + d;
  const double fp = law.force(g).elastic_n;
  g.overlap_m = xi - d;
  const double fm = law.force(g).elastic_n;
  EXPECT_NEAR((fp - fm) / (2 * d) / law.stiffness(xi, rb), 1.0, 1e-7);
  EXPECT_NEAR(law.damping_coefficient(xi, rb) / (mat.normal_damping_s * law.stiffness(xi, rb)),
              1.0, 1e-15);
  // overlap_under_load inverts the elastic force.
  EXPECT_NEAR(law.overlap_under_load(r.elastic_n, rb) / xi, 1.0, 1e-13);
}

TEST(ForceHertz, DashpotSignFollowsNormalVelocity) {
  const Material mat;
  const HertzDashpot law = law_of(mat, true);
  ContactGeometry g{};
  g.normal = Vec3::UnitZ();
  g.overlap_m = 1e-7;
  g.effective_radius_m = 2.5e-4;
  g.normal_velocity = -0.01;  // approaching: dashpot pushes apart
  EXPECT_GT(law.force(g).damping_n, 0.0);
  g.normal_velocity = +0.01;  // separating: dashpot pulls
  EXPECT_LT(law.force(g).damping_n, 0.0);
  const double c = law.damping_coefficient(g.overlap_m, g.effective_radius_m);
  EXPECT_NEAR(law.force(g).damping_n / (-c * 0.01), 1.0, 1e-14);
}

// ---------------------------------------------------------------------------------------
// Damped: restitution from the header against the independent integration.

struct Restitution { double header, direct, direct_half_step; };

Restitution restitution(double diameter, double v0, bool clip) {
  const Material mat;
  const Pair p = equal_spheres(mat, diameter);
  const HertzDashpot law = law_of(mat, true, clip);
  const double k = (2.0 / 3.0) * mat.contact_modulus_pa() * std::sqrt(p.reduced_radius());
  const double t_unit = HertzTheory{k, p.reduced_mass(), v0}.duration();
  // Overdamped contacts last many Hertz times; allow 1e3 of them.
  const long max_steps = 1000 * kStepsPerContact;
  const Collision c =
      collide_with_header(law, p, v0, t_unit / kStepsPerContact, max_steps);
  const Scalar s1 = collide_direct(mat.youngs_modulus_pa, mat.poisson_ratio, mat.normal_damping_s,
                                   p.ri, p.rj, mat.density_kg_m3, v0, clip, 2 * kStepsPerContact,
                                   t_unit, 2 * max_steps);
  const Scalar s2 = collide_direct(mat.youngs_modulus_pa, mat.poisson_ratio, mat.normal_damping_s,
                                   p.ri, p.rj, mat.density_kg_m3, v0, clip, 4 * kStepsPerContact,
                                   t_unit, 4 * max_steps);
  EXPECT_TRUE(c.separated && s1.separated && s2.separated) << "d " << diameter << " v0 " << v0;
  return {c.exit_normal_speed / v0, double(s1.exit_speed / v0), double(s2.exit_speed / v0)};
}

// The header path (double, 1e5 steps per Hertz time) and the independent path (long
// double, 2e5 steps) differ by their discretisation and rounding errors; measured
// |e_header/e_direct − 1| ≤ 8e-9 over every case below (the largest at 1 mm, 1 m/s).
// 1e-7 leaves a decade of margin and is four decades below the ≥ 1e-3 change that a wrong
// γ_n, E, R̄ or m* would cause. The reference is checked to be converged: halving its step
// must move it by less than a tenth of the tolerance (measured ≤ 2.2e-9).
constexpr double kRestitutionRelTol = 1e-7;

double check_restitution(double diameter, double v0, bool clip, double lo, double hi) {
  const Restitution e = restitution(diameter, v0, clip);
  EXPECT_NEAR(e.header / e.direct, 1.0, kRestitutionRelTol)
      << "d " << diameter << " v0 " << v0 << " clip " << clip;
  EXPECT_LT(std::abs(e.direct_half_step / e.direct - 1.0), 0.1 * kRestitutionRelTol);
  EXPECT_GT(e.header, lo) << "d " << diameter << " v0 " << v0;
  EXPECT_LT(e.header, hi) << "d " << diameter << " v0 " << v0;
  ::testing::Test::RecordProperty(
      "e_d" + std::to_string(std::lround(diameter * 1e6)) + "um_v" + std::to_string(v0) +
          (clip ? "_clip" : ""),
      std::to_string(e.header));
  std::printf("  restitution d=%g um v0=%g m/s clip=%d: header %.9f direct %.9f "
              "(header-direct %.1e, direct half-step change %.1e)\n",
              diameter * 1e6, v0, int(clip), e.header, e.direct, e.header - e.direct,
              e.direct_half_step - e.direct);
  return e.header;
}

TEST(ForceHertz, RestitutionMatchesDirectIntegration1000um) {
  // docs/model.md, "The same scene in LIGGGHTS and LAMMPS": implied restitution at 1 mm 0.77 (0.001 m/s) … 0.35 (1 m/s); the bands are
  // ±0.02 around those two, monotone between.
  check_restitution(1e-3, 1e-3, false, 0.75, 0.79);
  check_restitution(1e-3, 1e-2, false, 0.35, 0.79);
  check_restitution(1e-3, 1e-1, false, 0.35, 0.79);
  check_restitution(1e-3, 1.0, false, 0.33, 0.37);
}

TEST(ForceHertz, RestitutionFallsWithImpactSpeed1000um) {
  double prev = 1.0;
  for (double v0 : {1e-3, 1e-2, 1e-1, 1.0}) {
    const double e = restitution(1e-3, v0, false).header;
    EXPECT_LT(e, prev) << v0;
    prev = e;
  }
}

TEST(ForceHertz, OverdampedRestitution100um) {
  // docs/model.md, "The same scene in LIGGGHTS and LAMMPS": at 100 µm the contact is overdamped, e ≈ 0.06 … 0.0001, and the dashpot pulls
  // at separation.
  check_restitution(1e-4, 1e-3, false, 1e-5, 0.1);
  check_restitution(1e-4, 1.0, false, 1e-5, 0.1);
  const Material mat;
  const Pair p = equal_spheres(mat, 1e-4);
  const HertzDashpot law = law_of(mat, true);
  const double k = (2.0 / 3.0) * mat.contact_modulus_pa() * std::sqrt(p.reduced_radius());
  const double t_unit = HertzTheory{k, p.reduced_mass(), 0.1}.duration();
  const Collision c = collide_with_header(law, p, 0.1, t_unit / kStepsPerContact,
                                          1000 * kStepsPerContact);
  ASSERT_TRUE(c.separated);
  EXPECT_LT(c.min_total_force_n, 0.0);  // tension: the dashpot pulls while separating
}

TEST(ForceHertz, ClipTensionNeverPullsAndRaisesRestitution) {
  const Material mat;
  ContactGeometry g{};
  g.normal = Vec3::UnitZ();
  g.overlap_m = 1e-8;
  g.effective_radius_m = 2.5e-5;
  g.normal_velocity = 0.5;  // separating fast: elastic + dashpot < 0
  const HertzDashpot free_law = law_of(mat, true, false);
  const HertzDashpot clip_law = law_of(mat, true, true);
  ASSERT_LT(free_law.force(g).total_n, 0.0);
  EXPECT_EQ(clip_law.force(g).total_n, 0.0);
  // Components are reported unclipped; only the total is clipped.
  EXPECT_EQ(clip_law.force(g).elastic_n, free_law.force(g).elastic_n);
  EXPECT_EQ(clip_law.force(g).damping_n, free_law.force(g).damping_n);
  g.normal_velocity = -0.5;  // approaching: identical
  EXPECT_EQ(clip_law.force(g).total_n, free_law.force(g).total_n);

  // Whole collisions, clipped, against the clipped independent integration; clipping
  // cannot lower the restitution (the removed force only ever decelerated separation).
  for (double d : {1e-3, 1e-4}) {
    for (double v0 : {1e-3, 1.0}) {
      const double e_clip = check_restitution(d, v0, true, 0.0, 1.0);
      EXPECT_GE(e_clip, restitution(d, v0, false).header);
    }
  }
}

}  // namespace
}  // namespace packsim

// Tests of the tangential law of Eq. 6 (engine/forces/tangential_partial_slip.hpp,
// PartialSlipTangential), against the formula typed here in long double:
//   |F_s| = μ |F_n| [1 − (1 − min(s, s_max)/s_max)^{3/2}],  s_max = μ (2 − σ)/(2(1 − σ)) ξ_n,
// directed along −ξ̂_s, with the history kept in the tangent plane (magnitude preserved) as
// the normal rotates and held at s_max while sliding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "forces/contact_geometry.hpp"
#include "forces/material.hpp"
#include "forces/tangential_partial_slip.hpp"

namespace packsim {
namespace {

// Pure double arithmetic on O(1) ratios (a square root, a few products): a handful of
// roundings, 1e-13 relative leaves ~500 ulps.
constexpr double kFormulaRelTol = 1e-13;

constexpr double kNormalOverlap = 1e-7;  // m, a 1 mm contact under ~ its weight
constexpr double kNormalForce = 1e-3;    // N, |F_n|

PartialSlipTangential law_of(const Material& mat) {
  return {mat.sliding_friction, mat.poisson_ratio};
}

// Independent s_max and force magnitude.
long double s_max_ref(const Material& mat, double overlap) {
  const long double mu = mat.sliding_friction, nu = mat.poisson_ratio;
  return mu * (2.0L - nu) / (2.0L * (1.0L - nu)) * overlap;
}
long double magnitude_ref(const Material& mat, double fn, long double s, long double smax) {
  const long double x = std::min(s, smax) / smax;
  return (long double)mat.sliding_friction * fn * (1.0L - std::pow(1.0L - x, 1.5L));
}

ContactGeometry contact(const Vec3& normal, double overlap, const Vec3& vt) {
  ContactGeometry g{};
  g.normal = normal.normalized();
  g.overlap_m = overlap;
  g.gap_m = -overlap;
  g.radius_i_m = g.radius_j_m = 5e-4;
  g.effective_radius_m = 2.5e-4;
  g.tangential_velocity = vt;
  return g;
}

TEST(ForceTangential, SlipDisplacementIsMindlinsLimit) {
  const Material mat;
  const auto law = law_of(mat);
  // μ(2 − σ)/(2(1 − σ)) = 0.3 · 1.71 / 1.42 = 0.36126760563...
  EXPECT_NEAR(law.slip_displacement(1.0), 0.3 * 1.71 / 1.42, 1e-15);
  EXPECT_NEAR(law.slip_displacement(kNormalOverlap) / double(s_max_ref(mat, kNormalOverlap)), 1.0,
              kFormulaRelTol);
}

// Load at constant tangential speed in 1000 steps to s_max and beyond: every step the force
// has the Eq. 6 shape, lies in the tangent plane, opposes the displacement; it saturates at
// μ|F_n| exactly at s = s_max and stays there with the history held at s_max.
TEST(ForceTangential, LoadingCurveShapeAndSaturation) {
  const Material mat;
  const auto law = law_of(mat);
  const Vec3 n = Vec3(0.0, 0.6, 0.8);           // a tilted contact plane
  const Vec3 t_dir = Vec3(1.0, 0.8, -0.6).normalized();  // in-plane: t·n = 0
  ASSERT_NEAR(t_dir.dot(n), 0.0, 1e-15);
  const long double smax = s_max_ref(mat, kNormalOverlap);
  constexpr int kSteps = 1000;
  const double dt = 1e-6;
  const double speed = double(smax) / kSteps / dt;  // s_max reached at step kSteps
  const ContactGeometry g = contact(n, kNormalOverlap, speed * t_dir);
  Vec3 xi = Vec3::Zero();
  const double limit = mat.sliding_friction * kNormalForce;
  int first_saturated = -1;
  for (int k = 1; k <= 2 * kSteps; ++k) {
    const Vec3 f = law.force(g, kNormalForce, dt, xi);
    const long double s = std::min<long double>((long double)k * speed * dt, smax);
    const double expect = double(magnitude_ref(mat, kNormalForce, s, smax));
    ASSERT_NEAR(f.norm(), expect, kFormulaRelTol * limit) << "step " << k;
    ASSERT_NEAR(f.dot(n), 0.0, 1e-15 * limit);                 // in the tangent plane
    ASSERT_NEAR(f.normalized().dot(t_dir), -1.0, 1e-14);       // opposes the slip
    ASSERT_LE(f.norm(), limit * (1.0 + 1e-15));                // never beyond Coulomb
    ASSERT_LE(xi.norm(), double(smax) * (1.0 + 1e-13));        // history held at s_max
    if (first_saturated < 0 && f.norm() >= limit * (1.0 - 1e-15)) first_saturated = k;
  }
  // Stick-to-slip point: the first step at full μ|F_n| is the one that reaches s_max.
  // The per-step increment is s_max/1000 and the accumulated ξ_s carries ~k ulps of
  // rounding, so the onset is step 1000 or, if rounding lands a hair short, 1001.
  EXPECT_GE(first_saturated, kSteps);
  EXPECT_LE(first_saturated, kSteps + 1);
  // Just before: still short of saturation by (1/1000)^{3/2} = 3.2e-5 of μ|F_n|.
  Vec3 xi2 = Vec3::Zero();
  const ContactGeometry g2 = contact(n, kNormalOverlap, speed * t_dir);
  Vec3 f;
  for (int k = 1; k <= kSteps - 1; ++k) f = law.force(g2, kNormalForce, dt, xi2);
  EXPECT_NEAR(1.0 - f.norm() / limit, std::pow(1e-3, 1.5), 1e-9);
}

TEST(ForceTangential, InitialStiffnessIsThreeHalvesMuFnOverSmax) {
  // d|F_s|/ds at s = 0 is (3/2) μ|F_n|/s_max (the header's note: ≈ 0.83 of the normal
  // stiffness of the elastic force). A step of 1e-7 s_max: the secant differs from the
  // tangent by (3/8)(s/s_max) ~ 4e-8 relative.
  const Material mat;
  const auto law = law_of(mat);
  const double smax = law.slip_displacement(kNormalOverlap);
  const double ds = 1e-7 * smax;
  Vec3 xi = Vec3::Zero();
  const Vec3 f = law.force(contact(Vec3::UnitZ(), kNormalOverlap, Vec3(ds, 0, 0)), kNormalForce,
                           1.0, xi);
  const double k_t = 1.5 * mat.sliding_friction * kNormalForce / smax;
  EXPECT_NEAR(f.norm() / ds / k_t, 1.0, 1e-7);
  // Against the elastic normal stiffness when |F_n| is Hertz: k_t/k_n = 2(1−σ)/(2−σ).
  const double E = mat.contact_modulus_pa();
  const double fn_hertz = (2.0 / 3.0) * E * std::sqrt(2.5e-4) * std::pow(kNormalOverlap, 1.5);
  const double k_n = E * std::sqrt(2.5e-4 * kNormalOverlap);
  EXPECT_NEAR((1.5 * mat.sliding_friction * fn_hertz / smax) / k_n, 2.0 * 0.71 / 1.71, 1e-12);
}

// Drive into sliding (s = 2 s_max, held at s_max), then reverse. Unloading starts from the
// saturated spring: after a reversal δ the spring is s_max − δ, so the force keeps its sign
// with magnitude μ|F_n|[1 − (δ/s_max)^{3/2}], crosses zero at δ = s_max and saturates in the
// opposite direction at δ = 2 s_max.
TEST(ForceTangential, UnloadingFromSaturation) {
  const Material mat;
  const auto law = law_of(mat);
  const double smax = law.slip_displacement(kNormalOverlap);
  const double limit = mat.sliding_friction * kNormalForce;
  constexpr int kSteps = 1000;
  const double dt = 1.0, ds = smax / kSteps;
  Vec3 xi = Vec3::Zero();
  const ContactGeometry fwd = contact(Vec3::UnitZ(), kNormalOverlap, Vec3(ds, 0, 0));
  const ContactGeometry back = contact(Vec3::UnitZ(), kNormalOverlap, Vec3(-ds, 0, 0));
  for (int k = 0; k < 2 * kSteps; ++k) law.force(fwd, kNormalForce, dt, xi);
  ASSERT_NEAR(xi.x() / smax, 1.0, 1e-15);
  for (int k = 1; k <= 3 * kSteps; ++k) {
    const Vec3 f = law.force(back, kNormalForce, dt, xi);
    const double delta = std::min(k, 2 * kSteps) * ds;  // reversal so far
    const double spring = smax - delta;                 // signed, along +x
    const long double mag =
        magnitude_ref(mat, kNormalForce, std::abs(spring), (long double)smax);
    const double expect = spring > 0 ? -double(mag) : double(mag);
    // 1e-12 of μ|F_n|: the ξ_s sum has ~3000 additions of s_max/1000 (≈ 3000 ulps of
    // s_max), amplified near s = s_max at most by the 3/2 (1 − s/s_max)^{1/2} slope ≤ 1.5.
    ASSERT_NEAR(f.x(), expect, 1e-12 * limit) << "reversal step " << k;
    ASSERT_EQ(f.y(), 0.0);
    ASSERT_EQ(f.z(), 0.0);
  }
  EXPECT_NEAR(xi.x() / smax, -1.0, 1e-12);  // saturated the other way
}

// The contact plane turns: the stored spring is projected into the new plane and rescaled
// to its old length, so with no new slip the force magnitude is unchanged and it lies in
// the new plane.
TEST(ForceTangential, HistoryRotatedIntoTangentPlaneWithMagnitudeKept) {
  const Material mat;
  const auto law = law_of(mat);
  const double smax = law.slip_displacement(kNormalOverlap);
  const double s0 = 0.4 * smax;
  for (double theta : {1e-6, 0.01, 0.3, 1.2}) {
    Vec3 xi(s0, 0.0, 0.0);  // in the plane of n = z
    const Vec3 n(std::sin(theta), 0.0, std::cos(theta));
    const Vec3 f = law.force(contact(n, kNormalOverlap, Vec3::Zero()), kNormalForce, 1e-6, xi);
    const Vec3 expect_dir(std::cos(theta), 0.0, -std::sin(theta));  // x̂ turned with n
    EXPECT_NEAR(xi.norm() / s0, 1.0, 1e-15) << theta;
    EXPECT_NEAR(xi.dot(n), 0.0, 1e-15 * s0) << theta;
    EXPECT_NEAR(xi.normalized().dot(expect_dir), 1.0, 1e-15) << theta;
    EXPECT_NEAR(f.norm(), double(magnitude_ref(mat, kNormalForce, s0, smax)),
                kFormulaRelTol * f.norm());
    EXPECT_NEAR(f.dot(n), 0.0, 1e-15 * f.norm());
  }
  // A rotation about the spring's own direction leaves it untouched.
  Vec3 xi(s0, 0.0, 0.0);
  law.force(contact(Vec3(0.0, std::sin(0.5), std::cos(0.5)), kNormalOverlap, Vec3::Zero()),
            kNormalForce, 1e-6, xi);
  EXPECT_EQ(xi, Vec3(s0, 0.0, 0.0));
}

TEST(ForceTangential, SlowlyRotatingContactKeepsSpringLength) {
  // A rolling pair: the normal turns by 90° in 10⁴ steps (a trap of docs/model.md, "Numerical traps"). The spring's
  // length must not drift (each step rescales it exactly; drift is rounding, ~1 ulp/step:
  // 1e4 steps · 1.1e-16 ≈ 1e-12), and it must end in the final plane.
  const Material mat;
  const auto law = law_of(mat);
  const double s0 = 0.7 * law.slip_displacement(kNormalOverlap);
  Vec3 xi(0.0, s0, 0.0);
  constexpr int kSteps = 10000;
  const double kPi = 3.14159265358979323846;
  for (int k = 1; k <= kSteps; ++k) {
    const double a = 0.5 * kPi * k / kSteps;  // normal turns about x from z to −y
    const Vec3 n(0.0, -std::sin(a), std::cos(a));
    law.force(contact(n, kNormalOverlap, Vec3::Zero()), kNormalForce, 1e-6, xi);
  }
  EXPECT_NEAR(xi.norm() / s0, 1.0, 1e-12);
  EXPECT_NEAR(xi.normalized().dot(Vec3::UnitZ()), 1.0, 1e-12);  // y turned into z
}

TEST(ForceTangential, ShrinkingOverlapClipsHistoryToNewSlipLimit) {
  // A contact unloading in the normal direction: s_max ∝ ξ_n shrinks below the stored
  // spring, which is then sliding: |F_s| = μ|F_n| and |ξ_s| = new s_max.
  const Material mat;
  const auto law = law_of(mat);
  Vec3 xi(0.9 * law.slip_displacement(kNormalOverlap), 0.0, 0.0);
  const double xi_n = 0.5 * kNormalOverlap, fn = 0.35 * kNormalForce;
  const Vec3 f = law.force(contact(Vec3::UnitZ(), xi_n, Vec3::Zero()), fn, 1e-6, xi);
  EXPECT_NEAR(xi.norm() / law.slip_displacement(xi_n), 1.0, 1e-15);
  EXPECT_NEAR(f.norm() / (mat.sliding_friction * fn), 1.0, 1e-15);
  EXPECT_LT(f.x(), 0.0);
}

TEST(ForceTangential, NoSlipNoForce) {
  const Material mat;
  const auto law = law_of(mat);
  Vec3 xi = Vec3::Zero();
  const Vec3 f = law.force(contact(Vec3::UnitZ(), kNormalOverlap, Vec3::Zero()), kNormalForce,
                           1e-6, xi);
  EXPECT_EQ(f, Vec3::Zero());
  EXPECT_EQ(xi, Vec3::Zero());
}

TEST(ForceTangential, SaturatedForceScalesWithNormalForce) {
  // Coulomb: in sliding the force is exactly μ|F_n| for any |F_n| (including a tensile F_n
  // passed as its magnitude, the choice of docs/model.md, "Tangential contact force, Eq. 6").
  const Material mat;
  const auto law = law_of(mat);
  for (double fn : {1e-12, 1e-6, 1.0, 1e3}) {
    Vec3 xi(3.0 * law.slip_displacement(kNormalOverlap), 0.0, 0.0);
    const Vec3 f = law.force(contact(Vec3::UnitZ(), kNormalOverlap, Vec3::Zero()), fn, 1e-6, xi);
    EXPECT_NEAR(f.norm() / (mat.sliding_friction * fn), 1.0, 1e-15) << fn;
  }
}

// forces.tangential_law: linear_spring. At constant tangential speed v the force is
// −k_t v t along the displacement, k_t = 2(1−σ)/(2−σ) E √(R̄ξ_n) (typed here), until
// k_t s = μ|F_n|; then μ|F_n| with the spring held at μ|F_n|/k_t. Its initial stiffness equals
// Eq. 6's, (3/2) μ|F_n|/s_max, when |F_n| is the Hertz force of the overlap.
TEST(ForceTangential, LinearSpringLoadsLinearlyThenSlidesAtCoulomb) {
  const Material mat;
  PartialSlipTangential law{mat.sliding_friction, mat.poisson_ratio, true, mat.contact_modulus_pa()};
  const long double nu = mat.poisson_ratio;
  const long double kt = 2.0L * (1.0L - nu) / (2.0L - nu) * mat.contact_modulus_pa() *
                         std::sqrt(2.5e-4L * kNormalOverlap);
  const long double fn_hertz = 2.0L / 3.0L * mat.contact_modulus_pa() * std::sqrt(2.5e-4L) *
                               std::pow((long double)kNormalOverlap, 1.5L);
  EXPECT_NEAR(double(kt / (1.5L * mat.sliding_friction * fn_hertz / s_max_ref(mat, kNormalOverlap))), 1.0, 1e-12);
  const double limit = mat.sliding_friction * kNormalForce;
  const long double s_slide = limit / kt;
  constexpr int kSteps = 1000;
  const double dt = 1e-6, speed = double(s_slide) / (kSteps + 0.5) / dt;  // slides after step 1000
  const Vec3 t_dir(1.0, 0.0, 0.0);
  const ContactGeometry g = contact(Vec3::UnitZ(), kNormalOverlap, speed * t_dir);
  Vec3 xi = Vec3::Zero();
  for (int k = 1; k <= 2 * kSteps; ++k) {
    const Vec3 f = law.force(g, kNormalForce, dt, xi);
    const long double s = (long double)k * speed * dt;
    const double expect = k <= kSteps ? double(kt * s) : limit;
    ASSERT_NEAR(f.norm(), expect, 1e-12 * limit) << "step " << k;
    ASSERT_LT(f.dot(t_dir), 0.0);  // opposes the displacement
    if (k > kSteps) {
      ASSERT_NEAR(xi.norm(), double(s_slide), 1e-12 * double(s_slide));
    }
  }
}

}  // namespace
}  // namespace packsim

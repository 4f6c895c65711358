// Tests of the van der Waals law of Eq. 8 (engine/forces/van_der_waals.hpp, VanDerWaals).
//
// Independent references:
// - Eq. 8 typed again here in long double;
// - the Hamaker sphere–sphere interaction energy (Hamaker 1937), written in the gap h so
//   that nothing cancels at h ≪ R (r² − (R_i ± R_j)² = A, A + 4R_iR_j with A = h(h + 2R_i + 2R_j)):
//     U(h) = −(H_a/6) [2R_iR_j/A + 2R_iR_j/(A + 4R_iR_j) + ln(A/(A + 4R_iR_j))],
//   whose derivative dU/dh is the attractive force magnitude; differentiated numerically;
// - the sphere–plane energy U(h) = −(H_a/6)[R/h + R/(h + 2R) + ln(h/(h + 2R))] for the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "forces/contact_geometry.hpp"  // kInfinity
#include "forces/material.hpp"
#include "forces/van_der_waals.hpp"

namespace packsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Header (double) against the same formula in long double: the header does ~15 roundings
// with no cancellation (all terms positive), so ≲ 1e-15; 1e-13 leaves a wide margin and
// would catch any factor or exponent error.
constexpr double kFormulaRelTol = 1e-13;
// Header against the numerically differentiated Hamaker energy: Richardson-extrapolated
// central differences with δ = 1e-3 h have truncation ~(δ/h)⁴ ~ 1e-12 and long double
// rounding ~1e-19/(δ/h) ~ 1e-16 (worse where U cancels at h ~ 10R: ~1e-12); 1e-9.
constexpr double kEnergyDerivativeRelTol = 1e-9;

VanDerWaals law_of(const Material& mat, double cutoff = kInfinity) {
  return {mat.hamaker_j, mat.min_separation_m, cutoff};
}

long double eq8_ref(long double H, long double ri, long double rj, long double h) {
  const long double a = h * h + 2 * ri * h + 2 * rj * h;
  const long double b = a + 4 * ri * rj;
  return (H / 6) * 64 * ri * ri * ri * rj * rj * rj * (h + ri + rj) / (a * a * b * b);
}

long double hamaker_pair_energy(long double H, long double ri, long double rj, long double h) {
  const long double A = h * (h + 2 * ri + 2 * rj);
  const long double B = A + 4 * ri * rj;
  return -(H / 6) * (2 * ri * rj / A + 2 * ri * rj / B + std::log(A / B));
}

long double hamaker_plane_energy(long double H, long double r, long double h) {
  return -(H / 6) * (r / h + r / (h + 2 * r) + std::log(h / (h + 2 * r)));
}

// dU/dh by Richardson-extrapolated central differences.
template <class U>
long double derivative(U u, long double h) {
  auto central = [&](long double d) { return (u(h + d) - u(h - d)) / (2 * d); };
  const long double d = 1e-3L * h;
  return (4 * central(0.5L * d) - central(d)) / 3;
}

struct Size { const char* name; double diameter; };
const Size kSizes[] = {{"1um", 1e-6}, {"1000um", 1e-3}};

std::vector<double> gaps_for(double radius) {
  // From h_min up to 10 R (past that the force is ~1e-7 of its contact value).
  std::vector<double> gaps;
  for (double h = 1e-9; h <= 10.0 * radius; h *= 3.7) gaps.push_back(h);
  return gaps;
}

TEST(ForceVdW, Eq8AgainstLongDoubleFormula) {
  const Material mat;
  const auto law = law_of(mat);
  for (const Size& s : kSizes) {
    const double r = 0.5 * s.diameter;
    for (double rj_over_ri : {1.0, 0.37, 2.9}) {
      const double rj = rj_over_ri * r;
      for (double h : gaps_for(r)) {
        const double ref = double(eq8_ref(mat.hamaker_j, r, rj, h));
        EXPECT_NEAR(law.pair_magnitude(r, rj, h) / ref, 1.0, kFormulaRelTol)
            << s.name << " Rj/Ri " << rj_over_ri << " h " << h;
        EXPECT_NEAR(law.pair_magnitude(rj, r, h) / ref, 1.0, kFormulaRelTol)  // symmetric
            << s.name << " h " << h;
      }
    }
  }
}

// The far kernel's form, (64 H_a/6) Ri³Rj³ / [(r² − S²)² (r² − (Ri − Rj)²)²], is Eq. 8 over
// |r| with h = |r| − S, without a square root. Its rounding: r² − S² carries ≈ 3 ε r² of
// absolute error from r² and S², so ≈ 6 ε r²/(h (h + 2S)) relative once squared, on top of
// ~12 roundings with no cancellation. The bound below is that, ε = 2⁻⁵³, doubled; it is
// ≈ 1e-15 at the far pairs' gaps (≥ the skin, 0.1 d) and grows only where the pair kernel,
// not this form, is used (h → 0).
TEST(ForceVdW, SquaredDistanceFormIsEq8OverTheDistance) {
  const Material mat;
  const auto law = law_of(mat);
  constexpr double eps = 1.1102230246251565e-16;
  for (const Size& s : kSizes) {
    const double r = 0.5 * s.diameter;
    for (double rj_over_ri : {1.0, 0.37, 2.9}) {
      const double rj = rj_over_ri * r, r1 = std::min(r, rj), r2 = std::max(r, rj), S = r1 + r2;
      const auto form = law.squared_distance_form(r1, r2);
      for (double h = 1e-4 * r; h <= 10.0 * r; h *= 1.9) {
        const double dist = S + h;  // the exact centre distance of this test (a double)
        const long double gap = static_cast<long double>(dist) - static_cast<long double>(S);
        const double ref = double(eq8_ref(mat.hamaker_j, r1, r2, gap) / static_cast<long double>(dist));
        const double amplification = dist * dist / (h * (h + 2.0 * S));
        const double bound = 2.0 * eps * (12.0 + 6.0 * amplification);
        EXPECT_NEAR(form.over(dist * dist) / ref, 1.0, bound)
            << s.name << " Rj/Ri " << rj_over_ri << " h/R " << h / r << " (bound " << bound << ")";
      }
    }
  }
}

TEST(ForceVdW, Eq8IsTheDerivativeOfTheHamakerEnergy) {
  const Material mat;
  const auto law = law_of(mat);
  const long double H = mat.hamaker_j;
  for (const Size& s : kSizes) {
    const double r = 0.5 * s.diameter;
    for (double rj_over_ri : {1.0, 0.37}) {
      const long double ri = r, rj = rj_over_ri * r;
      for (double h : gaps_for(r)) {
        const long double f = derivative(
            [&](long double x) { return hamaker_pair_energy(H, ri, rj, x); }, h);
        EXPECT_NEAR(law.pair_magnitude(ri, rj, h) / double(f), 1.0, kEnergyDerivativeRelTol)
            << s.name << " Rj/Ri " << rj_over_ri << " h " << h;
      }
    }
  }
}

TEST(ForceVdW, SmallGapLimitIsHamakerRbarOverSixHSquared) {
  // Equal spheres: Eq. 8 = (H_a/6) 64R⁶ / [h²(h + 4R)²(h + 2R)³], so the ratio to the
  // limit H_a R̄/(6h²), R̄ = R/2, is exactly 1/[(1 + h/4R)²(1 + h/2R)³] ≈ 1 − 2h/R.
  const Material mat;
  const auto law = law_of(mat);
  for (const Size& s : kSizes) {
    const double r = 0.5 * s.diameter;
    for (double h : gaps_for(r)) {
      const double limit = mat.hamaker_j * (0.5 * r) / (6.0 * h * h);
      const double ratio = law.pair_magnitude(r, r, h) / limit;
      const double exact = 1.0 / (std::pow(1.0 + h / (4 * r), 2) * std::pow(1.0 + h / (2 * r), 3));
      EXPECT_NEAR(ratio / exact, 1.0, kFormulaRelTol) << s.name << " h " << h;
    }
    // At h_min the limit is already the force to 2 h/R: 4e-6 at 1 mm, 4e-3 at 1 µm.
    const double h = mat.min_separation_m;
    const double ratio = law.pair_magnitude(r, r, h) / (mat.hamaker_j * 0.5 * r / (6 * h * h));
    EXPECT_NEAR(ratio, 1.0, 2.0 * h / r * 1.01) << s.name;
    EXPECT_GT(std::abs(ratio - 1.0), 2.0 * h / r * 0.99) << s.name;  // and it is that term
  }
  // Unequal spheres, R̄ = R_iR_j/(R_i + R_j): at 1 mm and h_min the correction is O(h/R).
  const double ri = 5e-4, rj = 1.3e-4, rbar = ri * rj / (ri + rj), h = 1e-9;
  EXPECT_NEAR(law.pair_magnitude(ri, rj, h) / (mat.hamaker_j * rbar / (6 * h * h)), 1.0,
              5.0 * h / rj);
}

TEST(ForceVdW, NoCancellationAtOneNanometreAgainstHalfMillimetre) {
  // docs/model.md, "Numerical traps": h = 1e-9 m beside R = 5e-4 m. Every term of the header is a sum of positives,
  // so a one-ulp change of h moves F by ~2 ulps, not by 1e-6·(R/h).
  const Material mat;
  const auto law = law_of(mat);
  const double r = 5e-4, h = 1e-9;
  const double f0 = law.pair_magnitude(r, r, h);
  const double f1 = law.pair_magnitude(r, r, std::nextafter(h, 1.0));
  EXPECT_LT(f1, f0);
  EXPECT_LT((f0 - f1) / f0, 1e-14);
  EXPECT_NEAR(f0 / double(eq8_ref(mat.hamaker_j, r, r, h)), 1.0, kFormulaRelTol);
}

TEST(ForceVdW, FloorIsTheLargeSphereLimit) {
  const Material mat;
  const auto law = law_of(mat);
  const long double H = mat.hamaker_j;
  for (const Size& s : kSizes) {
    const double r = 0.5 * s.diameter;
    for (double h : gaps_for(r)) {
      // Floor formula (2H_a/3)R³/(h²(h + 2R)²) in long double.
      const long double ref = 2 * H / 3 * (long double)r * r * r /
                              ((long double)h * h * (h + 2.0L * r) * (h + 2.0L * r));
      EXPECT_NEAR(law.floor_magnitude(r, h) / double(ref), 1.0, kFormulaRelTol) << s.name << h;
      // It is the derivative of the sphere–plane Hamaker energy.
      const long double f =
          derivative([&](long double x) { return hamaker_plane_energy(H, r, x); }, h);
      EXPECT_NEAR(law.floor_magnitude(r, h) / double(f), 1.0, kEnergyDerivativeRelTol)
          << s.name << " h " << h;
      // Eq. 8 with R_j = 1e8 R_i tends to it; corrections O(R_i/R_j, h/R_j) ≤ ~1e-7.
      EXPECT_NEAR(law.pair_magnitude(r, 1e8 * r, h) / law.floor_magnitude(r, h), 1.0, 1e-7)
          << s.name << " h " << h;
    }
    // Small-gap floor limit H_a R/(6h²): R̄ → R_i.
    const double h = 1e-9;
    EXPECT_NEAR(law.floor_magnitude(r, h) / (mat.hamaker_j * r / (6 * h * h)), 1.0,
                1.01 * h / r);
  }
}

TEST(ForceVdW, ConstantBelowMinimumSeparation) {
  const Material mat;
  const auto law = law_of(mat);
  for (const Size& s : kSizes) {
    const double r = 0.5 * s.diameter, hmin = mat.min_separation_m;
    const double fp = law.pair_magnitude(r, r, hmin), ff = law.floor_magnitude(r, hmin);
    for (double h : {0.999 * hmin, 0.5 * hmin, 0.0, -1e-9, -1e-3 * r, -0.05 * r}) {
      EXPECT_EQ(law.pair_magnitude(r, r, h), fp) << s.name << " h " << h;  // exactly
      EXPECT_EQ(law.floor_magnitude(r, h), ff) << s.name << " h " << h;
      EXPECT_EQ(law.pair(r, r, h), fp);  // the cut-off never removes it in contact
      EXPECT_EQ(law.floor(r, h), ff);
    }
    EXPECT_LT(law.pair_magnitude(r, r, 1.001 * hmin), fp);  // and it falls above h_min
  }
}

TEST(ForceVdW, CutOff) {
  const Material mat;
  const double r = 5e-4, cutoff = 2e-6;
  const auto law = law_of(mat, cutoff);
  EXPECT_EQ(law.pair(r, r, 0.5 * cutoff), law.pair_magnitude(r, r, 0.5 * cutoff));
  EXPECT_EQ(law.pair(r, r, cutoff), law.pair_magnitude(r, r, cutoff));  // inclusive
  EXPECT_EQ(law.pair(r, r, std::nextafter(cutoff, 1.0)), 0.0);
  EXPECT_EQ(law.pair(r, r, 10 * cutoff), 0.0);
  EXPECT_EQ(law.floor(r, 0.5 * cutoff), law.floor_magnitude(r, 0.5 * cutoff));
  EXPECT_EQ(law.floor(r, std::nextafter(cutoff, 1.0)), 0.0);
  // No cut-off (infinite): never zero.
  const auto open = law_of(mat);
  EXPECT_GT(open.pair(r, r, 1.0), 0.0);
  EXPECT_GT(open.floor(r, 1.0), 0.0);
}

TEST(ForceVdW, GapWherePairForceIsInvertsEq8) {
  // The default cut-off comes from |F_v|(h_c) = tol · m g (docs/model.md, "Van der Waals force, Eq. 8"): check the inverse at
  // several tolerances for both sizes. Bisection to 1e-15 relative in h; |d ln F/d ln h|
  // ≤ 7 (far field ∝ h⁻⁷), so F(h_c) is within ~1e-14 of the target: 1e-12.
  const Material mat;
  const auto law = law_of(mat);
  for (const Size& s : kSizes) {
    const double r = 0.5 * s.diameter;
    const double weight = 4.0 / 3.0 * kPi * r * r * r * mat.density_kg_m3 * 9.81;
    for (double tol : {1e-1, 1e-3, 1e-6}) {
      const double target = tol * weight;
      if (law.pair_magnitude(r, r, mat.min_separation_m) <= target) continue;
      const double hc = law.gap_where_pair_force_is(r, target);
      EXPECT_NEAR(law.pair_magnitude(r, r, hc) / target, 1.0, 1e-12)
          << s.name << " tol " << tol;
      EXPECT_GT(law.pair_magnitude(r, r, hc * (1 - 1e-9)), target);
      EXPECT_LT(law.pair_magnitude(r, r, hc * (1 + 1e-9)), target);
    }
  }
  // A target above the contact value: h_min.
  const double r = 5e-4;
  EXPECT_EQ(law.gap_where_pair_force_is(r, 2.0 * law.pair_magnitude(r, r, 1e-9)),
            mat.min_separation_m);
}

TEST(ForceVdW, MagnitudeAtContactMatchesSpecScaleTable) {
  // docs/model.md, "Scales": F_v(h_min)/m g ≈ 2.1e5 at 1 µm and 0.21 at 1000 µm (two digits).
  const Material mat;
  const auto law = law_of(mat);
  const struct { double d, ratio; } rows[] = {{1e-6, 2.1e5}, {1e-5, 2.1e3}, {1e-4, 21}, {1e-3, 0.21}};
  for (const auto& row : rows) {
    const double r = 0.5 * row.d;
    const double mg = 4.0 / 3.0 * kPi * r * r * r * mat.density_kg_m3 * 9.81;
    EXPECT_NEAR(law.pair_magnitude(r, r, 1e-9) / mg / row.ratio, 1.0, 0.03) << row.d;
  }
}

}  // namespace
}  // namespace packsim

// Van der Waals attraction of Eq. 8 (Hamaker, two spheres) and its flat-floor limit.
//
//   |F_v| = (H_a/6) 64 R_i³R_j³ (h+R_i+R_j) / [(h²+2R_i h+2R_j h)² (h²+2R_i h+2R_j h+4R_iR_j)²]
//
// evaluated at max(h, h_min): in contact and below h_min it keeps its h_min value (the
// paper's minimum separation). Small-h limit H_a R̄/(6h²). Floor (R_j → ∞):
// |F_v| = (2H_a/3) R_i³ / (h² (h + 2R_i)²). The force acts along −n̂_ij on i.
// Validity: non-retarded Hamaker theory; h ≪ R for the small-h limit only.
// A cut-off gap drops the force beyond it (a named physical choice, docs/model.md, "Choices the paper leaves open"); the default
// is the gap where |F_v| falls to a tolerance times the particle weight.
#pragma once
#include <algorithm>

namespace packsim {

struct VanDerWaals {
  double hamaker_j = 0.0;         // H_a
  double min_separation_m = 0.0;  // h_min
  double cutoff_gap_m = 0.0;      // force is zero for h > cutoff

  // |F_v| between spheres of radii Ri, Rj (m) at surface gap h (m), N; no cut-off applied.
  double pair_magnitude(double ri, double rj, double gap_m) const {
    return pair_magnitude_over(ri, rj, gap_m, 1.0);
  }

  // |F_v| / divisor with a single division: the pair kernel passes the centre distance, so
  // that −(|F_v|/|r|) r is the force without a second division for n̂ = r/|r|.
  double pair_magnitude_over(double ri, double rj, double gap_m, double divisor) const {
    const double h = std::max(gap_m, min_separation_m);
    const double a = h * (h + 2.0 * ri + 2.0 * rj);
    const double b = a + 4.0 * ri * rj;
    const double r3 = ri * ri * ri * rj * rj * rj;
    // H_a/6 · 64 written as one constant factor: no division by 6 per pair.
    return (hamaker_j * (64.0 / 6.0)) * r3 * (h + ri + rj) / (a * a * b * b * divisor);
  }

  // |F_v| / |r| from the squared centre distance r² (m²), without a square root: with
  // S = Ri + Rj, h + S = |r|, h (h + 2S) = r² − S² and h (h + 2S) + 4 Ri Rj = r² − (Ri − Rj)²,
  // so Eq. 8 over |r| is (64 H_a/6) Ri³Rj³ / [(r² − S²)² (r² − (Ri − Rj)²)²]. The far pairs'
  // kernel (no square root, one division). Valid for h ≥ h_min only: the caller keeps the
  // clamped pairs for pair_magnitude_over. Rounding: r² − S² carries ≈ r²/(h (h + 2S)) ulp,
  // ≈ 6 at the skin's gap of 0.1 d, 1 at 1.7 d; the far pairs lie between (test_force_vdw).
  struct SquaredDistanceForm {
    double sum_sq_m2 = 0.0;         // (Ri + Rj)²
    double difference_sq_m2 = 0.0;  // (Ri − Rj)²
    double numerator = 0.0;         // (64 H_a/6) Ri³Rj³
    // `keep` scales the numerator: the far kernel passes 1 or 0 for the cut-off, so that the
    // test comes before the division (after it, GCC made it a branch around the division).
    // T: a double, or a vector of them (GCC's vector extension; the far kernel's lanes).
    template <class T = double>
    T over(T dist_sq_m2, T keep = T{} + 1.0) const {
      const T a = dist_sq_m2 - sum_sq_m2, b = dist_sq_m2 - difference_sq_m2;
      return (numerator * keep) / (a * a * b * b);
    }
  };
  // Its constants for radii r1 ≤ r2 (in that order, so both ends of a pair get the same bits).
  SquaredDistanceForm squared_distance_form(double r1, double r2) const {
    return {(r1 + r2) * (r1 + r2), (r2 - r1) * (r2 - r1), (hamaker_j * (64.0 / 6.0)) * (r1 * r1 * r1 * r2 * r2 * r2)};
  }

  // |F_v| between a sphere of radius Ri and the flat floor at gap h, N; no cut-off applied.
  double floor_magnitude(double ri, double gap_m) const {
    const double h = std::max(gap_m, min_separation_m);
    const double s = h * (h + 2.0 * ri);
    return (2.0 * hamaker_j / 3.0) * ri * ri * ri / (s * s);
  }

  // The same with the cut-off: zero beyond cutoff_gap_m.
  double pair(double ri, double rj, double gap_m) const { return pair_over(ri, rj, gap_m, 1.0); }
  double pair_over(double ri, double rj, double gap_m, double divisor) const {
    return gap_m > cutoff_gap_m ? 0.0 : pair_magnitude_over(ri, rj, gap_m, divisor);
  }
  double floor(double ri, double gap_m) const {
    return gap_m > cutoff_gap_m ? 0.0 : floor_magnitude(ri, gap_m);
  }

  // Gap (m) at which the equal-sphere force falls to `force_n`, by bisection on the
  // monotone Eq. 8; h_min if it is already below at h_min.
  double gap_where_pair_force_is(double radius_m, double force_n) const {
    double lo = min_separation_m, hi = min_separation_m;
    if (pair_magnitude(radius_m, radius_m, lo) <= force_n) return lo;
    while (pair_magnitude(radius_m, radius_m, hi) > force_n) hi *= 2.0;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (pair_magnitude(radius_m, radius_m, mid) > force_n ? lo : hi) = mid;
    }
    return hi;
  }
};

}  // namespace packsim

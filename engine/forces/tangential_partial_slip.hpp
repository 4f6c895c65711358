// Tangential contact force of Eq. 6: a partial-slip (Mindlin-type) spring on the accumulated
// tangential displacement ξ_s, saturating at Coulomb sliding μ|F_n| (or, as an option, a
// linear spring capped at μ|F_n|).
//
//   F_s = −μ |F_n| [1 − (1 − min(|ξ_s|, ξ_s,max)/ξ_s,max)^{3/2}] ξ̂_s,
//   ξ_s,max = μ (2 − σ)/(2(1 − σ)) ξ_n.
//
// Choices written down (SPEC §2, §7):
// - |F_n| is the normal contact force of Eq. 5 (Hertz + dashpot), not including van der
//   Waals cohesion, as the paper's Eq. 6 reads. A tensile F_n (dashpot pulling) gives |F_n|.
// - ξ_s is the time integral of the relative surface velocity at the contact point
//   (rotations included). Each step it is first rotated into the current tangent plane
//   (magnitude kept), then advanced by v_t dt.
// - Beyond ξ_s,max the spring is "detached": |ξ_s| is held at ξ_s,max, so the force is
//   μ|F_n| along −ξ̂_s and unloading on reversal starts from the saturated spring.
// - The initial stiffness is (3/2) μ|F_n|/ξ_s,max = E√R̄√ξ_n · 2(1−σ)/(2−σ): for the
//   elastic part of F_n it is ≈ 0.83 of the normal stiffness at σ = 0.29.
#pragma once
#include <cmath>

#include "contact_geometry.hpp"

namespace packsim {

struct PartialSlipTangential {
  double sliding_friction = 0.0;  // μ
  double poisson_ratio = 0.0;     // σ
  // forces.tangential_law: linear_spring. Instead of Eq. 6, a history spring of constant
  // stiffness k_t = 2(1−σ)/(2−σ) E √(R̄ξ_n) (Mindlin's no-slip stiffness 8G*√(R̄ξ_n), the same
  // as Eq. 6's initial stiffness) capped at μ|F_n|, the spring held at μ|F_n|/k_t while
  // sliding: the common DEM alternative (LIGGGHTS' tangential history), without Eq. 6's
  // softening towards the Coulomb limit.
  bool linear_spring = false;
  double contact_modulus_pa = 0.0;  // E (linear_spring only)

  // k_t / (E √(R̄ξ_n)) = 2(1−σ)/(2−σ).
  double stiffness_factor() const { return 2.0 * (1.0 - poisson_ratio) / (2.0 - poisson_ratio); }

  // ξ_s,max for an overlap ξ_n, m.
  double slip_displacement(double overlap_m) const {
    return sliding_friction * (2.0 - poisson_ratio) / (2.0 * (1.0 - poisson_ratio)) * overlap_m;
  }

  // Advances the history `xi_s` (m) over dt (s) and returns the force on i (N).
  // `normal_force_abs` is |F_n| of Eq. 5 at this step.
  Vec3 force(const ContactGeometry& g, double normal_force_abs, double dt_s, Vec3& xi_s) const {
    // Keep the spring in the tangent plane as the contact rotates, magnitude preserved.
    // (Squared norms: one square root and one division for the rescaling; a fresh
    // contact, ξ_s = 0, skips it.)
    const double before2 = xi_s.squaredNorm();
    if (before2 > 0.0) {
      xi_s -= xi_s.dot(g.normal) * g.normal;
      const double after2 = xi_s.squaredNorm();
      if (after2 > 0.0) xi_s *= std::sqrt(before2 / after2);
    }
    xi_s += g.tangential_velocity * dt_s;

    const double s2 = xi_s.squaredNorm();
    if (s2 == 0.0) return Vec3::Zero();
    const double s = std::sqrt(s2);
    const double s_max = slip_displacement(g.overlap_m);
    const double limit = sliding_friction * normal_force_abs;
    const Vec3 direction = xi_s * (1.0 / s);
    if (linear_spring) {
      const double kt = stiffness_factor() * (contact_modulus_pa * std::sqrt(g.effective_radius_m * g.overlap_m));
      if (kt * s >= limit) {
        xi_s = direction * (limit / kt);
        return -limit * direction;
      }
      return -kt * xi_s;
    }
    if (s >= s_max) {
      // Gross sliding: the spring is detached and held at its saturation length
      // (zero when ξ_n → 0), the force is Coulomb's along the accumulated slip.
      xi_s = direction * s_max;
      return -limit * direction;
    }
    const double u = 1.0 - s / s_max;
    return -limit * (1.0 - u * std::sqrt(u)) * direction;
  }
};

}  // namespace packsim

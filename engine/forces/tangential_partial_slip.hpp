// Tangential contact force of Eq. 6: a partial-slip (Mindlin-type) spring on the accumulated
// tangential displacement ξ_s, saturating at Coulomb sliding μ|F_n| (or, as an option, a
// linear spring capped at μ|F_n|).
//
//   F_s = −μ |F_n| [1 − (1 − min(|ξ_s|, ξ_s,max)/ξ_s,max)^{3/2}] ξ̂_s,
//   ξ_s,max = μ (2 − σ)/(2(1 − σ)) ξ_n.
//
// Choices written down (docs/model.md, "Tangential contact force, Eq. 6" and "Choices the paper leaves open"):
// - |F_n| is the normal contact force of Eq. 5 (Hertz + dashpot), not including van der
//   Waals cohesion, as the paper's Eq. 6 reads (other readings: forces.friction_load,
//   friction_load.hpp). A tensile F_n (dashpot pulling) gives |F_n|.
// - ξ_s is the time integral of the relative surface velocity at the contact point
//   (rotations included). Each step it is first rotated into the current tangent plane
//   (magnitude kept), then advanced by v_t dt.
// - Beyond ξ_s,max the spring is "detached": |ξ_s| is held at ξ_s,max, so the force is
//   μ|F_n| along −ξ̂_s and unloading on reversal starts from the saturated spring.
// - The initial stiffness is (3/2) μ|F_n|/ξ_s,max = E√R̄√ξ_n · 2(1−σ)/(2−σ): for the
//   elastic part of F_n it is ≈ 0.83 of the normal stiffness at σ = 0.29.
#pragma once
#include <cmath>

#include "forces/contact_geometry.hpp"
#include "forces/hertz_normal.hpp"

namespace packsim {

// What one step of the law needs besides the contact: per-run constants, by value.
struct TangentialConstants {
  double sliding_friction;  // μ
  double slip_factor;       // ξ_s,max / ξ_n = μ (2 − σ) / (2 (1 − σ))
  double stiffness_factor;  // k_t / (E √(R̄ξ_n)) = 2(1−σ)/(2−σ), linear_spring only
};

// k_t / (E √(R̄ξ_n)) = 2(1−σ)/(2−σ): Mindlin's no-slip stiffness over the normal one (also
// the time-step limit's tangential spring, time_step.cpp).
inline double tangential_stiffness_factor(double poisson_ratio) {
  return 2.0 * (1.0 - poisson_ratio) / (2.0 - poisson_ratio);
}

// One step of Eq. 6 (or, LinearSpring, the linear spring) on components: the one body, for
// PartialSlipTangential::force and the pair kernel's vector lanes. The law is a template
// argument, not a runtime flag: with the choice made at run time GCC no longer vectorised the
// kernel's loop (the contact lanes ran scalar, 2× the whole coarse run's time). Branch-free
// within a law: each case is computed and the right one selected; the cases a
// contact does not take may compute NaN (0/0 of a fresh spring, √ of a negative u while
// sliding), never read (no traps: -fno-trapping-math). n: the unit normal; v: the tangential
// velocity at the contact point, m/s; overlap ξ_n, m; stiffness E √(R̄ξ_n), N/m;
// normal_force_abs |F_n|, N. The history h (m) is advanced in place; returns F_s on i, N.
template <class T>
struct TangentialForce {
  T x, y, z;
};
template <bool LinearSpring, class T>
[[gnu::always_inline]] inline TangentialForce<T> tangential_step(const TangentialConstants& c, T nx, T ny, T nz,
                                                                 T vx, T vy, T vz, T overlap_m, T stiffness,
                                                                 T normal_force_abs, double dt_s, T& hx, T& hy,
                                                                 T& hz) {
  // Keep the spring in the tangent plane as the contact rotates, magnitude preserved
  // (squared norms: one square root and one division; a fresh spring, ξ_s = 0, is kept).
  const T before2 = (hx * hx + hy * hy) + hz * hz;
  const T along = (hx * nx + hy * ny) + hz * nz;
  const T px = hx - along * nx, py = hy - along * ny, pz = hz - along * nz;
  const T after2 = (px * px + py * py) + pz * pz;
  const T rescale = std::sqrt(before2 / after2);
  const bool rotate = before2 > 0.0, keep_length = after2 > 0.0;
  hx = rotate ? (keep_length ? px * rescale : px) : hx;
  hy = rotate ? (keep_length ? py * rescale : py) : hy;
  hz = rotate ? (keep_length ? pz * rescale : pz) : hz;
  hx += vx * dt_s;
  hy += vy * dt_s;
  hz += vz * dt_s;

  const T s2 = (hx * hx + hy * hy) + hz * hz;
  const T s = std::sqrt(s2);
  const T s_max = c.slip_factor * overlap_m;
  const T limit = c.sliding_friction * normal_force_abs;
  const T inv_s = 1.0 / s;
  const T dx = hx * inv_s, dy = hy * inv_s, dz = hz * inv_s;
  const bool moving = s2 != 0.0;
  const T slide = -limit;
  TangentialForce<T> f;
  if constexpr (!LinearSpring) {
    // Beyond ξ_s,max: gross sliding, the spring detached and held at its saturation length
    // (zero when ξ_n → 0), the force Coulomb's along the accumulated slip.
    const bool sliding = moving && s >= s_max;
    const T u = 1.0 - s / s_max;
    const T stick = -limit * (1.0 - u * std::sqrt(u));
    f.x = moving ? (sliding ? slide * dx : stick * dx) : T{};
    f.y = moving ? (sliding ? slide * dy : stick * dy) : T{};
    f.z = moving ? (sliding ? slide * dz : stick * dz) : T{};
    hx = sliding ? dx * s_max : hx;
    hy = sliding ? dy * s_max : hy;
    hz = sliding ? dz * s_max : hz;
  } else {
    const T kt = c.stiffness_factor * stiffness;
    const bool slides = moving && kt * s >= limit;
    const T held = limit / kt;
    f.x = moving ? (slides ? slide * dx : -kt * hx) : T{};
    f.y = moving ? (slides ? slide * dy : -kt * hy) : T{};
    f.z = moving ? (slides ? slide * dz : -kt * hz) : T{};
    hx = slides ? dx * held : hx;
    hy = slides ? dy * held : hy;
    hz = slides ? dz * held : hz;
  }
  return f;
}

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

  double stiffness_factor() const { return tangential_stiffness_factor(poisson_ratio); }
  double slip_factor() const { return sliding_friction * (2.0 - poisson_ratio) / (2.0 * (1.0 - poisson_ratio)); }
  TangentialConstants constants() const { return {sliding_friction, slip_factor(), stiffness_factor()}; }

  // ξ_s,max for an overlap ξ_n, m.
  double slip_displacement(double overlap_m) const { return slip_factor() * overlap_m; }

  // Advances the history `xi_s` (m) over dt (s) and returns the force on i (N).
  // `normal_force_abs` is |F_n| at this step; the normal stiffness (linear_spring's scale) is
  // Eq. 5's, E √(R̄ξ_n).
  Vec3 force(const ContactGeometry& g, double normal_force_abs, double dt_s, Vec3& xi_s) const {
    const double stiffness =
        hertz_dashpot_terms(contact_modulus_pa, 0.0, g.effective_radius_m, g.overlap_m, 0.0).stiffness;
    return force(g, normal_force_abs, stiffness, dt_s, xi_s);
  }
  // The same with the normal law's stiffness given (NormalTerms::stiffness), N/m.
  Vec3 force(const ContactGeometry& g, double normal_force_abs, double stiffness, double dt_s, Vec3& xi_s) const {
    const Vec3& n = g.normal;
    const Vec3& v = g.tangential_velocity;
    const TangentialConstants c = constants();
    const TangentialForce<double> f =
        linear_spring ? tangential_step<true>(c, n.x(), n.y(), n.z(), v.x(), v.y(), v.z(), g.overlap_m, stiffness,
                                              normal_force_abs, dt_s, xi_s.x(), xi_s.y(), xi_s.z())
                      : tangential_step<false>(c, n.x(), n.y(), n.z(), v.x(), v.y(), v.z(), g.overlap_m, stiffness,
                                               normal_force_abs, dt_s, xi_s.x(), xi_s.y(), xi_s.z());
    return {f.x, f.y, f.z};
  }
};

}  // namespace packsim

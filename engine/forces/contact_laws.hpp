// The laws of one contact combined: the normal law (explicit or implicit dashpot), the
// tension clip, the friction load, the tangential step; the one body that the scalar path
// (evaluate() in interactions.cpp) and the pair kernel's vector lanes (evaluate_block in
// pair_kernel.cpp) call, with the one struct of the laws' per-run constants.
//
// Every scene choice is a template argument (the flags F, the normal law type, the
// tangential law) or arithmetic (the friction load's weights), never a runtime branch: in the
// lanes a runtime choice, even a loop-invariant one, let GCC split the loop and stop
// vectorising it (the contact lanes ran one pair at a time: 2× a whole coarse run).
#pragma once
#include "forces/friction_load.hpp"
#include "forces/normal_law.hpp"
#include "forces/tangential_partial_slip.hpp"
#include "forces/van_der_waals.hpp"

namespace packsim {

// Compile-time switches of one kernel.
// kImplicitDashpot: the dashpot is not applied as a force in the kernels but as an implicit
// impulse after the kick (dashpot_implicit.hpp); the kernels only estimate its size for the
// |F_n| of Eqs. 6–7.
enum LawFlag : unsigned {
  kNormal = 1u, kTangential = 2u, kRolling = 4u, kVanDerWaals = 8u, kClipTension = 16u,
  kImplicitDashpot = 32u,
  kAllLaws = 64u  // number of combinations
};

// The per-run constants of every law, one struct (the flags and the law types decide which
// are read); by value in the kernels, so that no store of theirs can alias it.
struct Laws {
  NormalLaw normal_law = NormalLaw::hertz;  // forces.normal_law
  NormalConstants normal;
  bool clip_tension = false;                // forces.dashpot_tension: clip (also the flag kClipTension)
  bool linear_spring = false;               // forces.tangential_law: linear_spring
  TangentialConstants tangential{};
  double rolling_friction = 0.0;            // μ_r (Eq. 7)
  VanDerWaals vdw;
  FrictionLoad friction_load = FrictionLoad::eq5;  // the |F_n| of Eqs. 6–7
  FrictionLoadWeights friction_load_weights = friction_load_weights_of(FrictionLoad::eq5);

  // Eq. 5's constants as the implicit dashpot takes them.
  HertzDashpot hertz() const { return {normal.contact_modulus_pa, normal.damping_s, clip_tension}; }
};

// What the laws give one contact, along the unit normal n̂ (on i) and in the tangent plane.
template <class T>
struct ContactForces {
  T normal;      // F_n along n̂, N: Eq. 5's total (explicit) or its elastic part (implicit)
  T attraction;  // the attraction in contact along −n̂, N: |F_v| at h_min, or the DMT pull-off
  T load;        // |F_n| of Eqs. 6–7 (friction_load), N
  T dashpot;     // c, N s/m (the implicit dashpot's coefficient; 0 otherwise)
  T fsx, fsy, fsz;  // F_s, N
};

// The laws of F for one contact (ξ_n > 0; the lanes call it for every lane and keep the
// touching ones' results): R̄ rbar, overlap ξ_n, normal speed vn = v_ij·n̂, reduced mass
// (implicit dashpot only), |F_v| in contact (0 without van der Waals), n̂, the tangential
// velocity at the contact point, dt; the spring history h (m) is advanced in place.
template <unsigned F, class Normal, bool LinearSpring, class T>
[[gnu::always_inline]] inline ContactForces<T> contact_forces(const Laws& c, T rbar, T overlap, T vn,
                                                              T mstar, T vdw_pull, T nx, T ny, T nz, T tvx,
                                                              T tvy, T tvz, double dt_s, T& hx, T& hy, T& hz) {
  constexpr bool kNorm = (F & kNormal) != 0u, kTan = kNorm && (F & kTangential) != 0u;
  constexpr bool kImp = (F & kImplicitDashpot) != 0u, kClip = (F & kClipTension) != 0u;
  ContactForces<T> r{T{}, vdw_pull, T{}, T{}, T{}, T{}, T{}};
  if constexpr (kNorm) {
    const NormalTerms<T> n = Normal::terms(c.normal, rbar, overlap, vn);
    T total;
    if constexpr (kImp) {
      total = implicit_dashpot_total(n, dt_s, mstar);
      if constexpr (kClip) total = clip_tension(total);
      r.normal = n.elastic;
      r.dashpot = n.dashpot;
    } else {
      total = n.elastic + n.damping;
      if constexpr (kClip) total = clip_tension(total);
      r.normal = total;
    }
    if constexpr (Normal::adhesive) r.attraction = Normal::pull_off(c.normal, rbar);
    r.load = friction_load(c.friction_load_weights, total, n.elastic, r.attraction);
    if constexpr (kTan) {
      const TangentialForce<T> fs = tangential_step<LinearSpring>(c.tangential, nx, ny, nz, tvx, tvy, tvz, overlap,
                                                                  n.stiffness, r.load, dt_s, hx, hy, hz);
      r.fsx = fs.x;
      r.fsy = fs.y;
      r.fsz = fs.z;
    }
  }
  return r;
}

}  // namespace packsim

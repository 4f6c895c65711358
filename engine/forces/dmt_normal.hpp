// Normal contact force, DMT-type adhesive contact: Eq. 5 (Hertz elasticity and its dashpot)
// plus a constant pull-off force while in contact, F_n = (2/3) E √R̄ ξ^{3/2} − γ_n E √(R̄ξ)
// (v·n̂) − F_pull, with no force apart. forces.normal_law: dmt.
//
// The pull-off (Derjaguin, Muller and Toporov): F_pull = 2π w R̄ with the work of adhesion
// taken from the material's Hamaker constant and minimum separation, w = H_a / (12π h_min²),
// so F_pull = H_a R̄ / (6 h_min²): the small-gap limit of Eq. 8 at h_min, the van der Waals
// force the paper's model applies to a contact. With the same contact force, this law leaves
// out only van der Waals' long-range tail (the attraction across a gap), and so measures what
// that tail does. No new scene key: H_a and h_min are material.hamaker_j and
// material.min_separation_m.
//
// Closed forms (tests/engine/test_force_dmt.cpp): at first touch (ξ → 0, at rest) the force
// is −F_pull; at rest the contact's equilibrium overlap, where Hertz balances the pull, is
// ξ_eq = (3 F_pull / (2 E √R̄))^{2/3}; the energy to separate a contact at rest from ξ_eq
// is F_pull ξ_eq − (4/15) E √R̄ ξ_eq^{5/2} = (3/5) F_pull ξ_eq.
// Validity: DMT's regime (stiff, small, weakly adhesive spheres: Tabor's parameter
// μ_T = (R̄ w² / (E² h_min³))^{1/3} ≪ 1); the pull acts from ξ = 0 on, a step in the force
// at touch instead of Eq. 8's smooth approach. The van der Waals force of Eq. 8 would count
// the same attraction twice: a scene with forces.normal_law: dmt must switch
// forces.particle.van_der_waals and forces.floor.van_der_waals off (resolve.cpp refuses it
// otherwise). The explicit scheme only (integrator.scheme: implicit_dashpot is refused: the
// implicit dashpot's tension bound is written for Eq. 5 without adhesion). The friction load
// (forces.friction_load) treats F_pull as it treats |F_v| in contact: eq5 and elastic leave
// it out, elastic_plus_vdw adds it, net subtracts it.
#pragma once
#include "forces/hertz_normal.hpp"

namespace packsim {

// F_pull / R̄ = 2π w = H_a / (6 h_min²), N/m.
inline double dmt_pull_off_per_radius(double hamaker_j, double min_separation_m) {
  return hamaker_j / (6.0 * min_separation_m * min_separation_m);
}

// The pull-off force of a contact of effective radius R̄, N (≥ 0, acting against n̂ on i).
template <class T>
[[gnu::always_inline]] inline T dmt_pull_off(double pull_off_per_radius_n_m, T effective_radius_m) {
  return pull_off_per_radius_n_m * effective_radius_m;
}

}  // namespace packsim

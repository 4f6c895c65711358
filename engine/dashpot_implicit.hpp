// The implicit dashpot stage (integrator.scheme: implicit_dashpot): Eq. 5's viscous term as
// per-contact impulses after the kick, stable at any step.
//
// Why: with γ_n fixed in seconds the dashpot of a fine contact is stiff. For one contact,
// m* du/dt = −c u + f (u = relative normal velocity, f the other forces), λ = c dt/m*; an
// explicit step is stable only for λ < 1 (λ < 1/n_c with n_c contacts), which forced the
// paper's 1e-10 s at 1 µm (SPEC §5). Backward Euler on the damping term alone, with f frozen
// over the step, is unconditionally stable:
//
//     m* (u⁺ − u)/dt = f − c u⁺   ⇒   u⁺ = (u + dt f/m*)/(1 + λ) = û/(1 + λ),
//
// where û is the velocity after the ordinary (undamped) kick. Velocity Verlet kicks twice a
// step, so the stage runs after each half kick with dt/2 (λ/2): then the drift velocity is
// damped as well, and in the overdamped limit both half steps give u⁺ = (f/c + (dt/2) f/m*)/
// (1 + λ/2) = f/c exactly; for small λ the two halves compose to 1/(1 + λ) + O(λ²). Each
// application scales, contact by contact, the relative normal velocity by 1/(1 + λ):
//
//     J = m* (û/(1 + λ) − û) = −m* û λ/(1 + λ)   on i along n̂ (−J on j),
//
// i.e. a dashpot force J/dt = −c/(1 + λ) û. Limits: λ → 0 gives the explicit dashpot
// (−c û); λ ≫ 1 gives u⁺ → f/c, the overdamped creep velocity of force balance, which an
// exponential decay e^{−λ} of û would wrongly drive to zero. The step is then limited by the
// elastic, tangential and van der Waals time scales, not by the dashpot.
// Several contacts: the contacts are visited in the fixed pair order (then the floor), each
// seeing the velocities the previous ones left: one Gauss–Seidel sweep of the backward-Euler
// system (M + dt C) v⁺ = M v̂, exact for a single contact; for a particle with several
// contacts an approximation whose effect the trade-off study measures. Every update is a pair-wise contraction
// of a relative velocity, so the stage never adds kinetic energy, conserves momentum, and
// its result does not depend on the thread count (it is serial: a few ns per contact).
// clip_tension: the total F_n = F_el + J/dt is kept ≥ 0 (J ≥ −F_el dt).
#pragma once
#include "forces/hertz_normal.hpp"
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace packsim {

struct ImplicitDashpot {
  HertzDashpot hertz;        // E, γ_n, clip_tension
  bool pairs = true;         // particle–particle normal law on
  bool floor = true;         // particle–floor normal law on

  // Applies the dashpot impulses of one step of length dt to p.velocity. Pair coefficients
  // and normals come from the pair kernel (list.dashpot_coefficient, list.contact_normal);
  // floor contacts are found from the positions. Returns the energy removed, J.
  double apply(const PairList& list, Particles& p, double dt) const;
};

}  // namespace packsim

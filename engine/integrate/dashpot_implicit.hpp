// The implicit dashpot stage (integrator.scheme: implicit_dashpot): Eq. 5's viscous term as
// per-contact impulses after the kick, stable at any step.
//
// Why: with γ_n fixed in seconds the dashpot of a fine contact is stiff. For one contact,
// m* du/dt = −c u + f (u = relative normal velocity, f the other forces), λ = c dt/m*; an
// explicit step is stable only for λ < 1 (λ < 1/n_c with n_c contacts), which forced the
// paper's 1e-10 s at 1 µm (docs/model.md, "Scales"). Backward Euler on the damping term alone, with f frozen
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
// Several contacts: (M + dt C) v⁺ = M v̂ couples every contact of a cluster. It is solved by
// Gauss–Seidel sweeps over the contacts in the fixed pair order (then the floor), each
// contact k correcting its accumulated impulse J_k so that its own equation holds with the
// velocities the others left:
//
//     δ = −(dt c u + J_k)/(1 + λ),   J_k ← J_k + δ       (u: current relative normal velocity)
//
// (the first sweep, J = 0, is the single-contact formula above). One sweep is exact for an
// isolated contact, but not for a closed loop of contacts: there the impulse of one contact
// re-introduces a relative velocity of the order of the elastic kick in the others and, at
// c dt/m* ≫ 1 (1 µm at safety factor ≥ 0.1), the overlaps ratchet up (measured, engine/
// README.md). So sweeps repeat until the largest velocity correction of a sweep is below
// `tolerance` times the largest of the first sweep, at most `max_sweeps`. A is symmetric
// positive definite, so Gauss–Seidel converges; stiff (large-λ) errors, the ones that
// matter here, are those it removes fastest. Momentum is conserved by every update; the
// result does not depend on the thread count (serial, fixed order).
// clip_tension: the total F_n = F_el + J/dt is kept ≥ 0 (J ≥ −F_el dt).
#pragma once
#include "forces/hertz_normal.hpp"
#include "neighbour/neighbour_list.hpp"
#include "core/particles.hpp"

#include <cstdint>
#include <vector>

namespace packsim {

struct ImplicitDashpot {
  // How the coupled system is solved (integrator.dashpot_solver): Gauss–Seidel sweeps (above)
  // or preconditioned conjugate gradients (dashpot_cg.cpp; not with clip_tension, whose bound
  // makes it a complementarity problem).
  enum class Solver { kGaussSeidel, kConjugateGradient };

  HertzDashpot hertz;        // E, γ_n, clip_tension
  bool pairs = true;         // particle–particle normal law on
  bool floor = true;         // particle–floor normal law on
  double tolerance = 1e-6;   // stop when a sweep's largest velocity correction < this × the first's
  int max_sweeps = 50;       // cap on Gauss–Seidel sweeps (or CG iterations) per application
  Solver solver = Solver::kGaussSeidel;
  // Conjugate gradients only (integrator.dashpot_warm_start): start each application from
  // the impulses of the previous one instead of J = 0. In a formed bed the contacts are the
  // same from one half step to the next and their impulses (≈ the creep force × dt/2) change
  // little, so the solve starts near its answer; it stops by the same rule.
  bool warm_start = false;

  // Sweeps used by the last apply(), and whether they met the tolerance (diagnostics).
  mutable int last_sweeps = 0;
  mutable bool last_converged = true;

  // Applies the dashpot impulses of one step of length dt to p.velocity. Pair coefficients
  // and normals come from the pair kernel (list.dashpot_coefficient, list.contact_normal);
  // floor contacts are found from the positions. Returns the energy removed, J.
  // `forces` numbers the force evaluation that set those coefficients (Simulation counts
  // them). Two applications with the same number and dt and no drift between them (after the
  // second half kick of a step and after the first of the next) have the same contacts, so
  // the second reuses the system the first built (contacts, per-contact constants, the
  // solver's index): the same numbers, in the same order, hence the same bits. −1 (tests,
  // or positions changed between): build it always.
  double apply(const PairList& list, Particles& p, double dt, std::int64_t forces = -1) const;

  // Scratch of apply(), kept to avoid an allocation per step: touching pairs (index) and
  // floor contacts (particle), with λ, c dt, m*, the accumulated impulse of each and its
  // lower bound (−F_el dt with clip_tension, else −∞).
  struct Contact {
    std::int32_t a, b;  // b < 0: the floor
    std::int32_t k;     // pair index (floor: −1)
    double lambda, c_dt, mass, impulse, min_impulse;
    Vec3 normal;        // n̂ (floor: +z)

    // Relative normal velocity u = n̂·(v_a − v_b) (floor: v_a,z), m/s.
    double normal_velocity(const Vec3* v) const { return b < 0 ? v[a].z() : (v[a] - v[b]).dot(normal); }
  };
  mutable std::vector<Contact> contacts_{};

  // On contacts_; returns the energy removed. `reuse`: contacts_ and the scratch's index are
  // those of the last call.
  double solve_conjugate_gradient(const PairList& list, Particles& p, bool reuse) const;
  void build_cg_index(const double* particle_inv_mass, std::size_t n) const;  // cg_ from contacts_
  double gauss_seidel(Particles& p) const;  // on contacts_ (impulses 0); returns the energy removed

  // The force evaluation and dt contacts_ was built for (apply's reuse); -1: none.
  mutable std::int64_t built_for_forces_ = -1;
  mutable double built_for_dt_ = 0.0;

  // The last conjugate-gradient application's impulses (warm_start), N s: by pair index of
  // the list build numbered `warm_builds_` (PairList::builds) and by particle for the floor.
  // Part of the state a checkpoint carries.
  mutable std::vector<double> warm_pair_{};
  mutable std::vector<double> warm_floor_{};
  mutable std::int64_t warm_builds_ = -1;
  // The entries of warm_pair_/warm_floor_ the last application wrote (contact order), so the
  // next one clears only those; false until an application has cleared the whole arrays
  // (e.g. after a checkpoint restored them).
  mutable bool warm_written_known_ = false;
  struct WarmEntry {
    std::int32_t a, k;  // a contact's particle and pair index (floor: k = −1)
  };
  mutable std::vector<WarmEntry> warm_written_{};
  // A contact's warm-start impulse: by pair index, or by particle for the floor.
  double& warm_slot(std::int32_t a, std::int32_t k) const {
    return k >= 0 ? warm_pair_[static_cast<std::size_t>(k)] : warm_floor_[static_cast<std::size_t>(a)];
  }
  // Scratch of the conjugate-gradient solver: the contacts as arrays (a floor contact's b is
  // a phantom particle n), per-particle work space, the CG vectors, and each particle's
  // contacts (CSR: first[i] .. first[i + 1] into entry_*, the normal signed for that particle).
  struct CgScratch {
    std::vector<std::int32_t> a, b, first, cursor, entry_k;
    std::vector<double> nx, ny, nz, inv_cdt, inv_diag, inv_mass, j, r, z, d, q, w, im;
    std::vector<double> entry_nx, entry_ny, entry_nz;
  };
  mutable CgScratch cg_{};
};

}  // namespace packsim

// Normal contact force of Eq. 5: Hertz elasticity plus a viscous dashpot, both ∝ E √R̄.
//
// Validity: small overlaps (ξ_n ≪ R̄), quasi-static Hertz. The dashpot coefficient
// c = γ_n E √R̄ √ξ_n is derived from the Hertz contact alone, never from a force that
// includes cohesion (a known source of NaN in other codes, docs/model.md, "Lessons from other DEM codes").
// As printed, the dashpot may pull (F_n < 0) while the particles separate; that is the
// default. `clip_tension` keeps F_n ≥ 0 instead (an option whose effect is measured).
#pragma once
#include <cmath>

#include "forces/contact_geometry.hpp"
#include "forces/normal_terms.hpp"

namespace packsim {

// Eq. 5's terms for one contact: the one formula, for the scalar law below, the pair
// kernel's vector lanes (T = double in its vectorised loop) and the tests. One square root:
// both terms are multiples of the stiffness k = E √(R̄ ξ); the dashpot coefficient is γ_n k.
template <class T>
[[gnu::always_inline]] inline NormalTerms<T> hertz_dashpot_terms(double contact_modulus_pa, double damping_s,
                                                                 T effective_radius_m, T overlap_m,
                                                                 T normal_velocity) {
  const T k = contact_modulus_pa * std::sqrt(effective_radius_m * overlap_m);
  const T c = damping_s * k;
  return {k, (2.0 / 3.0) * k * overlap_m, -c * normal_velocity, c};
}

// dashpot_tension: clip: F_n ≥ 0 (a select, so the kernel's loop stays branch-free).
template <class T>
[[gnu::always_inline]] inline T clip_tension(T total_n) {
  return total_n < 0.0 ? T{} : total_n;
}

// The implicit dashpot's normal force for |F_n| in Eqs. 6–7: only the elastic part acts as
// a force, the dashpot comes as an impulse after the kick (dashpot_implicit.hpp); its size
// here is that impulse's for this contact alone, the backward-Euler −c/(1 + λ) (v·n̂) with
// c = γ_n k and λ = c dt/m*, which tends to the explicit dashpot for λ → 0 and stays
// bounded for λ ≫ 1.
template <class T>
[[gnu::always_inline]] inline T implicit_dashpot_total(const NormalTerms<T>& terms, double dt_s, T effective_mass_kg) {
  const T lambda = terms.dashpot * dt_s / effective_mass_kg;
  return terms.elastic + terms.damping / (1.0 + lambda);
}

struct HertzDashpot {
  double contact_modulus_pa = 0.0;  // E = Y/(1 − σ²)
  double damping_s = 0.0;           // γ_n
  bool clip_tension = false;

  struct Result {
    double elastic_n = 0.0;  // (2/3) E √R̄ ξ^{3/2} ≥ 0, N
    double damping_n = 0.0;  // −γ_n E √R̄ √ξ (v_ij·n̂), N (> 0 while approaching)
    double total_n = 0.0;    // signed magnitude along n̂_ij on i (> 0 pushes apart)
  };

  // Requires g.overlap_m > 0.
  Result force(const ContactGeometry& g) const {
    const NormalTerms<double> t =
        hertz_dashpot_terms(contact_modulus_pa, damping_s, g.effective_radius_m, g.overlap_m, g.normal_velocity);
    const double total = t.elastic + t.damping;
    return {t.elastic, t.damping, clip_tension ? packsim::clip_tension(total) : total};
  }

  // dF_elastic/dξ = E √R̄ √ξ, N/m: sets the elastic time scale √(m*/k).
  double stiffness(double overlap_m, double effective_radius_m) const {
    return hertz_dashpot_terms(contact_modulus_pa, damping_s, effective_radius_m, overlap_m, 0.0).stiffness;
  }

  // c = γ_n E √R̄ √ξ, N s/m: an explicit step of m* dv/dt = −c v is stable for dt < 2 m*/c.
  double damping_coefficient(double overlap_m, double effective_radius_m) const {
    return hertz_dashpot_terms(contact_modulus_pa, damping_s, effective_radius_m, overlap_m, 0.0).dashpot;
  }

  // Overlap at which the elastic force equals a load F (N): ξ = (3F / (2 E √R̄))^{2/3}.
  double overlap_under_load(double load_n, double effective_radius_m) const {
    return std::cbrt(std::pow(1.5 * load_n / (contact_modulus_pa * std::sqrt(effective_radius_m)), 2.0));
  }
};

}  // namespace packsim

// Normal contact force of Eq. 5: Hertz elasticity plus a viscous dashpot, both ∝ E √R̄.
//
// Validity: small overlaps (ξ_n ≪ R̄), quasi-static Hertz. The dashpot coefficient
// c = γ_n E √R̄ √ξ_n is derived from the Hertz contact alone, never from a force that
// includes cohesion (a known source of NaN in other codes, SPEC §7).
// As printed, the dashpot may pull (F_n < 0) while the particles separate; that is the
// default. `clip_tension` keeps F_n ≥ 0 instead (an option whose effect is measured).
#pragma once
#include <cmath>

#include "contact_geometry.hpp"

namespace packsim {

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
    // One square root: both terms are multiples of the stiffness k = E √(R̄ ξ).
    const double k = contact_modulus_pa * std::sqrt(g.effective_radius_m * g.overlap_m);
    Result r;
    r.elastic_n = (2.0 / 3.0) * k * g.overlap_m;
    r.damping_n = -damping_s * k * g.normal_velocity;
    r.total_n = r.elastic_n + r.damping_n;
    if (clip_tension && r.total_n < 0.0) r.total_n = 0.0;
    return r;
  }

  // dF_elastic/dξ = E √R̄ √ξ, N/m: sets the elastic time scale √(m*/k).
  double stiffness(double overlap_m, double effective_radius_m) const {
    return contact_modulus_pa * std::sqrt(effective_radius_m * overlap_m);
  }

  // c = γ_n E √R̄ √ξ, N s/m: an explicit step of m* dv/dt = −c v is stable for dt < 2 m*/c.
  double damping_coefficient(double overlap_m, double effective_radius_m) const {
    return damping_s * stiffness(overlap_m, effective_radius_m);
  }

  // Overlap at which the elastic force equals a load F (N): ξ = (3F / (2 E √R̄))^{2/3}.
  double overlap_under_load(double load_n, double effective_radius_m) const {
    return std::cbrt(std::pow(1.5 * load_n / (contact_modulus_pa * std::sqrt(effective_radius_m)), 2.0));
  }
};

}  // namespace packsim

// Time-step limits (see time_step.hpp and the derivations in engine/README.md).
#include "scene/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "forces/normal_law.hpp"
#include "forces/tangential_partial_slip.hpp"
#include "forces/van_der_waals.hpp"
#include "scene/initial_state.hpp"
#include "scene/law_constants.hpp"
#include "scene/size_distribution.hpp"

namespace packsim {

namespace {

// The limits of one kind of design contact: two spheres of radii ri, rj (equal: R̄ = R/2,
// m* = m/2) or a sphere of radius ri on the floor (R̄ = R, m* = m), with the laws that kind
// has switched on.
TimeStepLimits contact_limits(const Scene& s, const ForceSwitches& on, bool floor, double ri, double rj) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const Material& mat = s.material;
  const bool equal = floor || ri == rj;
  const double R = ri, Rbar = floor ? R : equal ? 0.5 * R : ri * rj / (ri + rj);
  const double m = 4.0 / 3.0 * M_PI * R * R * R * mat.density_kg_m3;
  const double mj = 4.0 / 3.0 * M_PI * rj * rj * rj * mat.density_kg_m3;
  const double mstar = floor ? m : equal ? 0.5 * m : m * mj / (m + mj);
  const VanDerWaals vdw{mat.hamaker_j, mat.min_separation_m, inf};
  const bool vdw_on = on.van_der_waals && mat.hamaker_j > 0.0;
  const auto fv = [&](double h) { return floor ? vdw.floor_magnitude(R, h) : vdw.pair_magnitude(ri, rj, h); };

  TimeStepLimits l;
  // Expected impact speed: free fall over the initial column height plus the speed gained
  // in the van der Waals well, ½ m* v_v² = H_a R̄/(6 h_min) (the well depth at h_min).
  const double vg2 = s.gravity ? 2.0 * s.gravity_m_s2 * column_height_m(s) : 0.0;
  const double well_j = vdw_on ? mat.hamaker_j * Rbar / (6.0 * mat.min_separation_m) : 0.0;
  double v2 = vg2 + 2.0 * well_j / mstar;
  if (v2 <= 0.0) v2 = s.gravity_m_s2 * s.diameter_m;  // no driving force: a nominal √(g d)
  l.impact_speed_m_s = std::sqrt(v2);
  // The normal law's own impact overlap, equilibrium overlap under the contact's attraction
  // (|F_v| at h_min, or a DMT pull-off) and stiffness at the larger of the two.
  const NormalConstants nc = normal_constants(s);
  const double fv0 = vdw_on ? fv(mat.min_separation_m) : 0.0;
  const NormalTerms<double> design = with_normal_law(s.normal_law, [&](auto law) {
    using N = decltype(law);
    l.impact_overlap_m = N::impact_overlap(nc, mstar, v2, Rbar);
    const double pull = fv0 + (on.normal ? N::pull_off(nc, Rbar) : 0.0);
    l.vdw_overlap_m = pull > 0.0 ? N::overlap_under_load(nc, pull, Rbar) : 0.0;
    l.design_overlap_m = std::max(l.impact_overlap_m, l.vdw_overlap_m);
    return N::terms(nc, Rbar, l.design_overlap_m, 0.0);
  });
  const double kn = design.stiffness, c = design.dashpot;
  // Dashpot: m* dv/dt = −c v. With the predicted contact velocity v* = v + dt a the scheme
  // is stable for c dt/m* < 1 (half_step velocity v + dt/2 a: < 2; integrator.hpp). A
  // particle with n_c contacts: Gershgorin bounds the largest eigenvalue of M⁻¹C by n_c c/m*.
  // n_c = 12 bounds the row 2 Σ_j c_ij/m_i of the smallest sphere, whose neighbours are at
  // least its size (at most 12 of them). Unequal sizes do not exceed it: a sphere of ρ times
  // the smallest diameter touches at most ≈ 4(1 + ρ)² small ones, but its mass is ρ³ times
  // larger (its row is 0.13 of the bound at ρ = 5, 0.03 at ρ = 20), and a larger neighbour of
  // a small sphere takes more of its solid angle than it adds damping (3.3× against 1.4× at
  // ρ = 5), so the row is largest with 12 equal neighbours.
  const double kappa = s.contact_velocity == ContactVelocity::half_step ? 2.0 : 1.0;
  l.dashpot_s = (on.normal && c > 0.0) ? kappa * mstar / (l.contacts_per_particle * c) : inf;
  l.normal_elastic_s = on.normal ? std::sqrt(mstar / kn) : inf;
  // Tangential spring: initial stiffness 2(1−σ)/(2−σ) k_n (tangential_partial_slip.hpp),
  // acting on the contact-point mass: 1/m_t = 1/m* + R²/I_i (+ R²/I_j) = 7/(2 m*).
  const double kt = tangential_stiffness_factor(mat.poisson_ratio) * kn;
  l.tangential_elastic_s = (on.normal && on.tangential && mat.sliding_friction > 0.0)
                               ? std::sqrt((2.0 / 7.0) * mstar / kt) : inf;
  if (vdw_on) {
    const double h = mat.min_separation_m, eps = 1e-6;
    const double kv = (fv0 - fv(h * (1.0 + eps))) / (h * eps);  // |dF_v/dh| just above h_min
    l.vdw_well_s = std::sqrt(mstar / kv);
  } else {
    l.vdw_well_s = inf;
  }
  return l;
}

}  // namespace

TimeStepLimits time_step_limits(const Scene& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // The pair contact of the smallest spheres is reported; the smallest against the largest
  // (unequal sizes) and the floor contact can only lower a limit (min of all).
  const double r_min = 0.5 * smallest_diameter_m(s), r_max = 0.5 * largest_diameter_m(s);
  TimeStepLimits l = contact_limits(s, s.particle, false, r_min, r_min);
  if (r_max != r_min) {
    const TimeStepLimits u = contact_limits(s, s.particle, false, r_min, r_max);
    l.dashpot_s = std::min(l.dashpot_s, u.dashpot_s);
    l.normal_elastic_s = std::min(l.normal_elastic_s, u.normal_elastic_s);
    l.tangential_elastic_s = std::min(l.tangential_elastic_s, u.tangential_elastic_s);
    l.vdw_well_s = std::min(l.vdw_well_s, u.vdw_well_s);
  }
  if (s.floor) {
    const TimeStepLimits f = contact_limits(s, s.floor_forces, true, r_min, r_min);
    const bool pair_has_contact = s.particle.normal || s.particle.van_der_waals;
    if (!pair_has_contact) {
      l = f;
      l.design_contact = "floor";
    } else {
      l.dashpot_s = std::min(l.dashpot_s, f.dashpot_s);
      l.normal_elastic_s = std::min(l.normal_elastic_s, f.normal_elastic_s);
      l.tangential_elastic_s = std::min(l.tangential_elastic_s, f.tangential_elastic_s);
      l.vdw_well_s = std::min(l.vdw_well_s, f.vdw_well_s);
    }
  }
  const double elastic = std::min({l.normal_elastic_s, l.tangential_elastic_s, l.vdw_well_s});
  const double by_elastic = s.safety_factor * elastic;
  // The implicit dashpot (dashpot_implicit.hpp) is stable at any step: its limit is still
  // reported, for comparison, but does not bind.
  l.dashpot_binds = s.scheme != IntegratorScheme::implicit_dashpot;
  if (by_elastic <= l.dashpot_s || !l.dashpot_binds) {
    l.automatic_s = by_elastic;
    l.binding = elastic == l.normal_elastic_s ? "normal_elastic"
                : elastic == l.tangential_elastic_s ? "tangential_elastic" : "vdw_well";
  } else {
    l.automatic_s = l.dashpot_s;
    l.binding = "dashpot";
  }
  if (!std::isfinite(l.automatic_s) || l.automatic_s == inf) {  // no contact law at all
    l.automatic_s = s.safety_factor * std::sqrt(s.diameter_m / s.gravity_m_s2);
    l.binding = "free_flight";
  }
  l.chosen_s = s.time_step_s ? *s.time_step_s : l.automatic_s;
  return l;
}

std::string limits_to_yaml(const TimeStepLimits& l) {
  std::ostringstream o;
  auto num = [](double v) { return std::isfinite(v) ? format_double(v) : std::string(".inf"); };
  o << "impact_speed_m_s: " << num(l.impact_speed_m_s) << "\n"
    << "impact_overlap_m: " << num(l.impact_overlap_m) << "\n"
    << "vdw_overlap_m: " << num(l.vdw_overlap_m) << "\n"
    << "design_overlap_m: " << num(l.design_overlap_m) << "\n"
    << "contacts_per_particle: " << num(l.contacts_per_particle) << "\n"
    << "dashpot_s: " << num(l.dashpot_s) << "\n"
    << "dashpot_binds: " << (l.dashpot_binds ? "true" : "false") << "\n"
    << "normal_elastic_s: " << num(l.normal_elastic_s) << "\n"
    << "tangential_elastic_s: " << num(l.tangential_elastic_s) << "\n"
    << "vdw_well_s: " << num(l.vdw_well_s) << "\n"
    << "automatic_s: " << num(l.automatic_s) << "\n"
    << "binding: " << l.binding << "\n"
    << "design_contact: " << l.design_contact << "\n"
    << "chosen_s: " << num(l.chosen_s) << "\n";
  return o.str();
}

}  // namespace packsim

// Normal contact force, linear spring–dashpot: F_n = k_n ξ_n − c_n (v_ij·n̂), the common
// alternative to Eq. 5 in DEM codes (Cundall and Strack's model; LAMMPS' and LIGGGHTS'
// "hooke"). forces.normal_law: linear, with forces.linear_normal.stiffness_n_m (k_n) and
// forces.linear_normal.damping_n_s_m (c_n).
//
// Closed form (tests/engine/test_force_linear.cpp): a head-on contact of reduced mass m* is
// a damped oscillator, ω₀ = √(k_n/m*), ζ = c_n/(2√(m* k_n)) < 1, ω_d = ω₀√(1 − ζ²); the
// overlap is (v₀/ω_d) e^{−ζω₀t} sin(ω_d t), so the contact lasts t_c = π/ω_d whatever the
// impact speed, and the restitution is e = exp(−ζω₀ t_c) = exp(−πζ/√(1 − ζ²)).
// Validity: a constant stiffness stands in for Hertz's, which grows as √ξ_n; choose k_n so
// that the overlap at the fastest impact, v √(m*/k_n), stays a small fraction of R. As
// printed for Eq. 5, the dashpot may pull (forces.dashpot_tension: clip keeps F_n ≥ 0); the
// explicit scheme only (the implicit dashpot is derived for Eq. 5).
#pragma once
#include "forces/normal_terms.hpp"

namespace packsim {

template <class T>
[[gnu::always_inline]] inline NormalTerms<T> linear_spring_dashpot_terms(double stiffness_n_m, double damping_n_s_m,
                                                                         T overlap_m, T normal_velocity) {
  return {T{} + stiffness_n_m, stiffness_n_m * overlap_m, -damping_n_s_m * normal_velocity, T{} + damping_n_s_m};
}

struct LinearSpringDashpot {
  double stiffness_n_m = 0.0;  // k_n
  double damping_n_s_m = 0.0;  // c_n

  NormalTerms<double> terms(double overlap_m, double normal_velocity) const {
    return linear_spring_dashpot_terms(stiffness_n_m, damping_n_s_m, overlap_m, normal_velocity);
  }
  // Overlap at which the elastic force equals a load F (N), m.
  double overlap_under_load(double load_n) const { return load_n / stiffness_n_m; }
};

}  // namespace packsim

// The normal contact laws behind one dispatch (forces.normal_law): each law a stateless type
// with the same members, and with_normal_law, the one place that maps the scene's choice to
// the type. The pair kernel's lanes, the scalar path, the time-step limits and the tests all
// reach a law through it, so that every path evaluates the same expressions (the pattern of
// LAMMPS' granular sub-models). A new law: its header (formula once, templated on the value
// type), a type here and a case in with_normal_law.
#pragma once
#include <cmath>
#include <stdexcept>

#include "forces/dmt_normal.hpp"
#include "forces/hertz_normal.hpp"
#include "forces/linear_normal.hpp"
#include "forces/normal_terms.hpp"

namespace packsim {

// forces.normal_law: Eq. 5 (Hertz + dashpot), a linear spring–dashpot (linear_normal.hpp), or
// Eq. 5 with a DMT pull-off in contact (dmt_normal.hpp).
enum class NormalLaw { hertz, linear, dmt };

// The per-run constants of every normal law (each reads its own).
struct NormalConstants {
  double contact_modulus_pa = 0.0;       // E = Y/(1 − σ²) (hertz, dmt)
  double damping_s = 0.0;                // γ_n (hertz, dmt)
  double stiffness_n_m = 0.0;            // k_n (linear)
  double damping_n_s_m = 0.0;            // c_n (linear)
  double pull_off_per_radius_n_m = 0.0;  // F_pull / R̄ = H_a/(6 h_min²) (dmt)
};

// Each law: terms() of Eq. 5's shape (NormalTerms), pull_off() (a constant attraction in
// contact, N; zero for a law without adhesion), overlap_under_load() (the elastic overlap
// under a load F, m), impact_overlap() (the largest overlap of a head-on impact of reduced
// mass m* at speed v, undamped, m: ½ m* v² = the elastic energy), and whether the implicit
// dashpot (derived for Eq. 5) may carry it.
struct HertzLaw {
  static constexpr bool adhesive = false, implicit_dashpot = true;
  template <class T>
  [[gnu::always_inline]] static NormalTerms<T> terms(const NormalConstants& c, T rbar, T overlap, T vn) {
    return hertz_dashpot_terms(c.contact_modulus_pa, c.damping_s, rbar, overlap, vn);
  }
  template <class T>
  [[gnu::always_inline]] static T pull_off(const NormalConstants&, T) {
    return T{};
  }
  static double overlap_under_load(const NormalConstants& c, double load_n, double rbar) {
    return HertzDashpot{c.contact_modulus_pa, c.damping_s, false}.overlap_under_load(load_n, rbar);
  }
  // ½ m* v² = ∫ (2/3) E √R̄ ξ^{3/2} dξ = (4/15) E √R̄ ξ^{5/2}.
  static double impact_overlap(const NormalConstants& c, double mstar_kg, double speed2_m2_s2, double rbar) {
    return std::pow(15.0 * mstar_kg * speed2_m2_s2 / (8.0 * c.contact_modulus_pa * std::sqrt(rbar)), 0.4);
  }
};

struct LinearLaw {
  static constexpr bool adhesive = false, implicit_dashpot = false;
  template <class T>
  [[gnu::always_inline]] static NormalTerms<T> terms(const NormalConstants& c, T, T overlap, T vn) {
    return linear_spring_dashpot_terms(c.stiffness_n_m, c.damping_n_s_m, overlap, vn);
  }
  template <class T>
  [[gnu::always_inline]] static T pull_off(const NormalConstants&, T) {
    return T{};
  }
  static double overlap_under_load(const NormalConstants& c, double load_n, double) {
    return LinearSpringDashpot{c.stiffness_n_m, c.damping_n_s_m}.overlap_under_load(load_n);
  }
  // ½ m* v² = ½ k_n ξ².
  static double impact_overlap(const NormalConstants& c, double mstar_kg, double speed2_m2_s2, double) {
    return std::sqrt(mstar_kg * speed2_m2_s2 / c.stiffness_n_m);
  }
};

struct DmtLaw {
  static constexpr bool adhesive = true, implicit_dashpot = false;
  template <class T>
  [[gnu::always_inline]] static NormalTerms<T> terms(const NormalConstants& c, T rbar, T overlap, T vn) {
    return hertz_dashpot_terms(c.contact_modulus_pa, c.damping_s, rbar, overlap, vn);
  }
  template <class T>
  [[gnu::always_inline]] static T pull_off(const NormalConstants& c, T rbar) {
    return dmt_pull_off(c.pull_off_per_radius_n_m, rbar);
  }
  static double overlap_under_load(const NormalConstants& c, double load_n, double rbar) {
    return HertzLaw::overlap_under_load(c, load_n, rbar);
  }
  // Hertz's (the pull-off's work in contact, at most F_pull ξ, is left out: the time step's
  // design overlap also takes the equilibrium overlap under F_pull, time_step.cpp).
  static double impact_overlap(const NormalConstants& c, double mstar_kg, double speed2_m2_s2, double rbar) {
    return HertzLaw::impact_overlap(c, mstar_kg, speed2_m2_s2, rbar);
  }
};

// fn(Law{}) for the scene's law: the one place the choice is made.
template <class Fn>
decltype(auto) with_normal_law(NormalLaw law, Fn&& fn) {
  switch (law) {
    case NormalLaw::hertz: return fn(HertzLaw{});
    case NormalLaw::linear: return fn(LinearLaw{});
    case NormalLaw::dmt: return fn(DmtLaw{});
  }
  throw std::logic_error("with_normal_law: unknown forces.normal_law");
}

}  // namespace packsim

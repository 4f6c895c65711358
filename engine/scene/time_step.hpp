// Time-step limits of the explicit scheme for a scene (docs/model.md, "Scales" and "Time integration") and the automatic step.
#pragma once
#include <string>

#include "scene/scene.hpp"

namespace packsim {

// All limits for the "design" contact of two equal spheres (R̄ = R/2, m* = m/2) of the
// smallest diameter the size distribution gives; each limit is lowered to that of the smallest
// sphere against the largest and to the floor contact's (R̄ = R, m* = m) where that is smaller,
// and the floor is the design contact when particles do not touch each other. Infinity marks a limit whose
// force law is off. Formulas: engine/README.md, time_step.cpp.
struct TimeStepLimits {
  double impact_speed_m_s = 0.0;     // expected impact speed, √(2 g H0 + 2 W_v/m*)
  double impact_overlap_m = 0.0;     // Hertz overlap of that impact
  double vdw_overlap_m = 0.0;        // equilibrium overlap under F_v(h_min) (or a DMT pull-off)
  double design_overlap_m = 0.0;     // max of the two: the stiffest expected contact
  double contacts_per_particle = 12; // Gershgorin count for the damping matrix
  double dashpot_s = 0.0;            // κ m*/(n_c c(ξ)), κ = 1 (predicted) or 2 (half_step)
  bool dashpot_binds = true;         // false for integrator.scheme: implicit_dashpot
  double normal_elastic_s = 0.0;     // √(m*/k_n(ξ)), k_n = E √R̄ √ξ
  double tangential_elastic_s = 0.0; // √((2/7) m*/k_t), k_t = 2(1−σ)/(2−σ) k_n
  double vdw_well_s = 0.0;           // √(m*/k_v), k_v = |dF_v/dh| at h_min
  double automatic_s = 0.0;          // min(safety × min(elastic limits), dashpot)
  double chosen_s = 0.0;             // the step used (automatic or time_step.value_s)
  std::string binding;               // which limit set the automatic step
  std::string design_contact = "pair";  // pair | floor: whose overlaps are reported
};

TimeStepLimits time_step_limits(const Scene& scene);

// The limits as YAML text (stored in the provenance, printed by `packsim check`).
std::string limits_to_yaml(const TimeStepLimits& limits);

}  // namespace packsim

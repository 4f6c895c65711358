// Rolling friction of Eq. 7: a torque −μ_r R_i |F_n| ω̂_i on particle i from each contact.
//
// Which radius and which angular velocity (docs/model.md, "Torques: friction and rolling, Eq. 7"): the torque arm is μ_r R_i, R_i the
// particle's own radius (not R̄), and ω̂_i is the particle's own angular velocity, as
// printed. |F_n| is the Eq. 5 normal force of the contact.
// The torque is discontinuous at ω = 0. The integrator therefore applies the summed rolling
// torque of a particle as a brake that can reduce |ω| to zero but never reverse it (see
// integrator.hpp); this unit only supplies the magnitude.
#pragma once

namespace packsim {

// |T_r| = μ_r R_i |F_n|, N m: the one formula. Linear in |F_n|, so the engine applies it
// once to a particle's summed |F_n| over its contacts (finish_sums in interactions.cpp).
template <class T>
[[gnu::always_inline]] inline T rolling_torque_magnitude(double rolling_friction, T radius_i_m, T normal_force_abs) {
  return rolling_friction * radius_i_m * normal_force_abs;
}

struct RollingFriction {
  double rolling_friction = 0.0;  // μ_r, dimensionless

  // |T_r| for one contact, N m.
  double torque_magnitude(double radius_i_m, double normal_force_abs) const {
    return rolling_torque_magnitude(rolling_friction, radius_i_m, normal_force_abs);
  }
};

}  // namespace packsim

// Velocity Verlet with synchronised contact velocities and the rolling-friction brake.
//
// One step of length dt, stages in order (Simulation::step):
//
//   1. kick + drift + predict (first_half):
//        v(t+dt/2) = v(t) + dt/2 F(t)/m              ω(t+dt/2) = B(ω(t) + dt/2 T(t)/I, dt/2 M_r(t)/I)
//        x(t+dt)   = x(t) + dt v(t+dt/2)
//        v*        = v(t+dt/2) + c dt/2 F(t)/m       ω*        = B(ω(t+dt/2) + c dt/2 T(t)/I, c dt/2 M_r(t)/I)
//   2. forces at x(t+dt) with v*, ω*  → F(t+dt), T(t+dt), M_r(t+dt)
//   3. kick (second_half):
//        v(t+dt) = v(t+dt/2) + dt/2 F(t+dt)/m        ω(t+dt) = B(ω(t+dt/2) + dt/2 T(t+dt)/I, dt/2 M_r(t+dt)/I)
//
// Why v*: the dashpot and the tangential increment need the velocity at t+dt, where the
// positions are. v(t+dt/2) lags half a step (docs/model.md, "Lessons from other DEM codes": spurious sticking); v* = v(t) + dt a(t)
// is its first-order prediction (c = 1, integrator.contact_velocity: predicted). With c = 0
// (half_step) the contact sees v(t+dt/2), as LAMMPS does. With the implicit dashpot, a(t)
// lacks the dashpot (it acts as impulses between the half kick and the drift), so
// predicted_with_dashpot adds the half step's whole change instead, v* = 2 v(t+dt/2) − v(t)
// (Simulation::step; engine/README.md "The implicit dashpot").
// Stability of the dashpot alone, m dv/dt = −c_d v, λ = c_d dt/m: with v* the update is the
// 2×2 map (v, dt a) → ((1−λ/2) v + (1−λ)/2 dt a, −λ v − λ dt a), characteristic polynomial
// z² − (1 − 3λ/2) z − λ/2; Jury's test gives |z| < 1 iff λ < 1. With v(t+dt/2) the map has
// eigenvalues 0 and 1 − λ: stable for λ < 2 (forward Euler's bound). Hence the dashpot limit
// κ m*/(n_c c) with κ = 1 or 2 (time_step.cpp).
//
// Rolling friction brake B(ω, Δ): T_r = −M_r ω̂ with M_r = Σ_contacts μ_r R_i |F_n| is
// discontinuous at ω = 0; an explicit kick −dt/2 M_r ω̂/I overshoots and flips ω every step
// (chatter) once |ω| < dt/2 M_r/I. Over a half step a constant-magnitude torque opposing ω
// reduces |ω| by exactly Δ = dt/2 M_r/I and can at most stop it. So after adding the other
// torques, B shortens ω along its own direction by Δ, clamped at zero:
//   B(ω, Δ) = ω (1 − Δ/|ω|)  if |ω| > Δ,  else 0.
// It never reverses ω and is exact for a rolling torque that is constant over the half step.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/particles.hpp"

namespace packsim {

inline Vec3 rolling_brake(const Vec3& w, double delta) {
  const double n2 = w.squaredNorm();
  if (!(n2 > delta * delta)) return delta > 0.0 ? Vec3::Zero() : w;
  return w * (1.0 - delta / std::sqrt(n2));
}

struct FirstHalfResult {
  double max_displacement2 = 0.0;  // since the list build, m²
  bool finite = true;
};

// Stage 1; writes v(t+dt/2), ω(t+dt/2), x(t+dt) into `p` and v*, ω* into v_pred, w_pred.
// `prediction` is c (1 predicted, 0 half_step).
FirstHalfResult first_half(Particles& p, const Vec3* reference, double dt, double prediction,
                           Vec3* v_pred, Vec3* w_pred, int threads);

// Stage 1 in two parts, for the implicit dashpot that acts between them (Simulation::step):
// the half kick v(t+dt/2), ω(t+dt/2); then the drift x(t+dt) and the prediction v*, ω*.
void kick_half(Particles& p, double dt, int threads);
FirstHalfResult drift_and_predict(Particles& p, const Vec3* reference, double dt, double prediction,
                                  Vec3* v_pred, Vec3* w_pred, int threads);

// Stage 3 from the new p.force, p.torque, p.rolling_torque.
void second_half(Particles& p, double dt, int threads);

// What the next step's stage 1 will find, computed by stage 3 from the state it leaves, with
// stage 1's own operations (x + dt (v + dt/2 F/m) − reference): whether that step may run as
// one pass over the particles (Simulation::step, the step wave), i.e. without a list build
// and with the pair kernel's close pairs still holding. Maxima only: the same values in any
// order of the particles.
struct NextDrift {
  double max_displacement2 = 0.0;  // from the list's reference, as first_half will return it, m²
  // max (x_c − x_close,c)² per component, m²: pack_state's AVX2 bound sums them, and that sum
  // is ≥ its scalar bound max |x − x_close|² (each square ≤ its maximum, rounding monotone).
  double close_lanes[3] = {0.0, 0.0, 0.0};
  bool finite = true;
  void merge(const NextDrift& o) {
    max_displacement2 = std::max(max_displacement2, o.max_displacement2);
    for (int c = 0; c < 3; ++c) close_lanes[c] = std::max(close_lanes[c], o.close_lanes[c]);
    finite = finite && o.finite;
  }
};

// Stage 1 for particles [lo, hi) of one thread (the step wave).
FirstHalfResult first_half_range(Particles& p, const Vec3* reference, double dt, double prediction, Vec3* v_pred,
                                 Vec3* w_pred, std::int64_t lo, std::int64_t hi);

// Stage 3 for particles [lo, hi) of one thread, and what the next stage 1 will find there
// (merged into `next`): displacements from `reference` (the list's) and, unless null,
// `close_reference` (3 per particle).
void second_half_and_predict(Particles& p, double dt, const Vec3* reference, const double* close_reference,
                             std::int64_t lo, std::int64_t hi, NextDrift& next);

}  // namespace packsim

// Resolution of `auto` scene values (see resolve.hpp).
#include "scene/resolve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "forces/van_der_waals.hpp"
#include "scene/size_distribution.hpp"

namespace packsim {

double neighbour_reach_m(const Scene& s) {
  const double cutoff = s.particle.van_der_waals ? s.vdw_cutoff_gap_m.value_or(0.0) : 0.0;
  return largest_diameter_m(s) + cutoff + s.skin_diameters * s.diameter_m;
}

double rest_diameter_m(const Scene& s) { return smallest_diameter_m(s); }

namespace {
// The gap (m) at which Eq. 8 between radii ri, rj falls to force_n (bisection, as
// VanDerWaals::gap_where_pair_force_is does for equal spheres).
double gap_where_force_is(const VanDerWaals& vdw, double ri, double rj, double force_n) {
  double lo = vdw.min_separation_m, hi = vdw.min_separation_m;
  if (vdw.pair_magnitude(ri, rj, lo) <= force_n) return lo;
  while (vdw.pair_magnitude(ri, rj, hi) > force_n) hi *= 2.0;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (vdw.pair_magnitude(ri, rj, mid) > force_n ? lo : hi) = mid;
  }
  return hi;
}
}  // namespace

void check_rest_window(const Scene& s) {
  // In a shorter window a sphere falling freely from rest, ½ g w², moves less than the
  // displacement tolerance: a column that has not begun to fall would count as at rest.
  const double tol_m = s.displacement_tolerance_diameters * rest_diameter_m(s);
  const double fall_s = std::sqrt(2.0 * tol_m / s.gravity_m_s2);
  const double steps_s = 10.0 * *s.time_step_s;  // and a displacement needs steps to build up
  const double lower = std::max(fall_s, steps_s);
  if (*s.window_s < lower)
    throw SceneError("scene: end.window_s: " + format_double(*s.window_s) + " s is below " + format_double(lower) +
                     " s, the longer of the time in which a sphere falling freely from rest moves "
                     "end.displacement_tolerance_diameters (" + format_double(fall_s) + " s) and 10 time steps (" +
                     format_double(steps_s) + " s): in it a falling column would count as at rest");
}

TimeStepLimits resolve_scene(Scene& s) {
  check_size_distribution(s);
  const double d = s.diameter_m, R = 0.5 * smallest_diameter_m(s), R_max = 0.5 * largest_diameter_m(s);
  const double weight = 4.0 / 3.0 * M_PI * R * R * R * s.material.density_kg_m3 * s.gravity_m_s2;
  if (!s.vdw_cutoff_gap_m) {
    // The gap at which the equal-sphere force of Eq. 8 falls to tol × m g (the floor uses
    // the same gap; see engine/README.md). Unequal sizes: the force between the smallest and
    // the largest sphere against the smallest one's weight, the largest ratio of any pair.
    const VanDerWaals vdw{s.material.hamaker_j, s.material.min_separation_m, 0.0};
    const double force = s.vdw_cutoff_force_tolerance * weight;
    s.vdw_cutoff_gap_m = !(s.material.hamaker_j > 0.0) ? 0.0
                         : R == R_max ? vdw.gap_where_pair_force_is(R, force)
                                      : gap_where_force_is(vdw, R, R_max, force);
  }
  if (s.scheme == IntegratorScheme::implicit_dashpot && s.dashpot_solver == DashpotSolver::conjugate_gradient && s.dashpot_clip)
    throw SceneError("scene: integrator.dashpot_solver: conjugate_gradient cannot keep F_n >= 0 "
                     "(forces.dashpot_tension: clip); use gauss_seidel with clip");
  if (s.scheme == IntegratorScheme::implicit_dashpot && s.normal_law == NormalLaw::linear)
    throw SceneError("scene: forces.normal_law: linear works with integrator.scheme: explicit only "
                     "(the implicit dashpot's bounds and floor coefficient are derived for Eq. 5)");
  if (s.normal_law == NormalLaw::dmt) {
    if (s.scheme == IntegratorScheme::implicit_dashpot)
      throw SceneError("scene: forces.normal_law: dmt works with integrator.scheme: explicit only "
                       "(the implicit dashpot's tension bound is derived for Eq. 5 without adhesion)");
    if (s.particle.van_der_waals || s.floor_forces.van_der_waals)
      throw SceneError("scene: forces.normal_law: dmt is Eq. 5 with van der Waals' force at contact as its "
                       "pull-off: set forces.particle.van_der_waals and forces.floor.van_der_waals to false "
                       "(with either on, the contact's attraction would count twice)");
  }
  const double reach = neighbour_reach_m(s), L = s.width_diameters * d;
  if (L <= 2.0 * reach)
    throw SceneError("scene: box.width_diameters: the box (" + format_double(s.width_diameters) +
                     " d) must be wider than twice the neighbour reach (" +
                     format_double(reach / d) +
                     " d = " + (R == R_max ? "d" : "the largest diameter") +
                     " + van_der_waals.cutoff_gap_m + neighbour.skin_diameters)");
  if (!s.window_s) s.window_s = s.window_sqrt_d_over_g * std::sqrt(rest_diameter_m(s) / s.gravity_m_s2);
  if (!s.timeseries_interval_s) s.timeseries_interval_s = *s.window_s / 20.0;
  TimeStepLimits limits = time_step_limits(s);
  if (!s.time_step_s) s.time_step_s = limits.automatic_s;
  limits.chosen_s = *s.time_step_s;
  check_rest_window(s);
  const double steps = s.max_time_s / *s.time_step_s;
  if (steps > 1e13)
    throw SceneError("scene: end.max_time_s: " + format_double(steps) +
                     " steps of " + format_double(*s.time_step_s) + " s would never finish");
  return limits;
}

}  // namespace packsim

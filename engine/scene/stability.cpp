// The diagnosis of an instability stop (see stability.hpp).
#include "scene/stability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "forces/hertz_normal.hpp"
#include "forces/linear_normal.hpp"
#include "forces/van_der_waals.hpp"
#include "scene/initial_state.hpp"
#include "scene/time_step.hpp"

namespace packsim {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Random close packing: the densest bed the column settles into, for its weight.
constexpr double kBedSolidFraction = 0.64;

}  // namespace

PhysicalOverlap physical_overlap(const Scene& s) {
  const Material& mat = s.material;
  const double E = mat.contact_modulus_pa();
  const double R = 0.5 * s.diameter_m, L = s.width_diameters * s.diameter_m;
  const double m = 4.0 / 3.0 * M_PI * R * R * R * mat.density_kg_m3;
  const double g = s.gravity ? s.gravity_m_s2 : 0.0;
  const bool linear = s.normal_law == NormalLaw::linear;
  const LinearSpringDashpot lin{s.linear_normal_stiffness_n_m, s.linear_normal_damping_n_s_m};
  const HertzDashpot hertz{E, mat.normal_damping_s, false};
  const VanDerWaals vdw{mat.hamaker_j, mat.min_separation_m, 1.0};
  // Spheres above one of the lowest: the bed's layers (at least the sphere itself).
  const double layers = std::max(1.0, static_cast<double>(s.count) * (M_PI / 6.0) * s.diameter_m * s.diameter_m /
                                          (kBedSolidFraction * L * L));
  PhysicalOverlap worst;
  for (const bool floor : {false, true}) {
    const ForceSwitches& on = floor ? s.floor_forces : s.particle;
    if (!on.normal || (floor && !s.floor)) continue;
    const double Rbar = floor ? R : 0.5 * R, mstar = floor ? m : 0.5 * m;
    const bool vdw_on = on.van_der_waals && mat.hamaker_j > 0.0;
    const double fall_m = g > 0.0 ? column_height_m(s) : 0.0;
    const double well_j = vdw_on ? mat.hamaker_j * Rbar / (6.0 * mat.min_separation_m) : 0.0;
    // Two spheres at the initial speed head-on meet at twice it; one on the floor at it.
    const double v0 = (floor ? 1.0 : 2.0) * s.initial_random_speed_m_s;
    const double v2 = v0 * v0 + 2.0 * g * fall_m + 2.0 * well_j / mstar;
    const double impact = linear ? std::sqrt(mstar * v2 / lin.stiffness_n_m)
                                 : std::pow(15.0 * mstar * v2 / (8.0 * E * std::sqrt(Rbar)), 0.4);
    const double f_vdw = vdw_on ? (floor ? vdw.floor_magnitude(R, mat.min_separation_m)
                                         : vdw.pair_magnitude(R, R, mat.min_separation_m)) : 0.0;
    const double f_weight = m * g * layers;
    const double load = f_vdw + f_weight;
    const double compression = load > 0.0 ? (linear ? lin.overlap_under_load(load) : hertz.overlap_under_load(load, Rbar)) : 0.0;
    const char* contact = floor ? "a sphere on the floor" : "two spheres";
    if (impact / R > worst.fraction)
      worst = {impact / R, std::string("an impact of ") + contact + " at " + num(std::sqrt(v2)) + " m/s (" +
                               (fall_m > 0.0 ? "a fall of " + num(fall_m) + " m over the initial column" : std::string("no fall")) +
                               (well_j > 0.0 ? ", the van der Waals well" : "") +
                               (v0 > 0.0 ? ", initial.random_speed_m_s = " + num(s.initial_random_speed_m_s) + " m/s" : "") +
                               ")"};
    if (compression / R > worst.fraction)
      worst = {compression / R, std::string("the static load on ") + contact + ", " + num(load) + " N (" +
                                    (f_vdw > 0.0 ? "van der Waals at h_min = " + num(mat.min_separation_m) + " m: " +
                                                       num(f_vdw) + " N" : std::string()) +
                                    (f_vdw > 0.0 && f_weight > 0.0 ? "; " : "") +
                                    (f_weight > 0.0 ? "the bed's weight: " + num(f_weight) + " N" : std::string()) + ")"};
  }
  return worst;
}

std::string instability_remedy(const Scene& s, bool first_step) {
  if (!s.particle.normal || (s.floor && !s.floor_forces.normal))
    return std::string("forces.") + (!s.particle.normal ? "particle" : "floor") +
           ".normal is false: nothing keeps the spheres apart, so overlaps grow until the guard "
           "(time_step.max_overlap_fraction) stops the run; switch the normal force on";
  if (first_step)
    return "the initial positions already overlap (or the first step moved a sphere by that much); "
           "check the initial state, else set a smaller time_step.value_s or time_step.safety_factor";
  // Half the guard or more: contacts that deep reach it by the spread of real impacts and
  // loads; no time step changes the physics.
  const PhysicalOverlap phys = physical_overlap(s);
  if (phys.fraction >= 0.5 * s.max_overlap_fraction)
    return "the overlap is physical, not the time step's: " + phys.cause + " compresses spheres of " +
           "material.youngs_modulus_pa = " + num(s.material.youngs_modulus_pa) + " Pa by about " + num(phys.fraction) +
           " R by the " + (s.normal_law == NormalLaw::linear ? "linear spring" : "Hertz law") +
           ", against time_step.max_overlap_fraction = " + num(s.max_overlap_fraction) +
           (s.normal_law == NormalLaw::linear ? "" : "; Hertz's law holds only for overlaps much smaller than R") +
           "; a smaller time step will not help: use a stiffer material (material.youngs_modulus_pa), a gentler "
           "start or load (a shorter fall, a lower speed or gravity, a weaker van der Waals force), or another "
           "normal law";
  const TimeStepLimits l = time_step_limits(s);
  const double dt = s.time_step_s.value_or(0.0);
  const bool given = dt != l.automatic_s;
  return "the time step is too large: dt = " + num(dt) + " s (" +
         (given ? "time_step.value_s, against the automatic " + num(l.automatic_s) + " s set by " + l.binding
                : "set by " + l.binding + ", safety factor " + num(s.safety_factor)) +
         "; the physics implies overlaps of about " + num(phys.fraction) + " R only); " +
         (given ? "set a smaller time_step.value_s, or auto" : "set a smaller time_step.safety_factor or time_step.value_s");
}

}  // namespace packsim

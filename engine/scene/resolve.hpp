// Resolution of a parsed scene: `auto` values filled in and cross-key checks.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "scene/time_step.hpp"

namespace packsim {

// Neighbour reach: the largest diameter + (vdW cut-off if particle vdW is on) + skin, m.
double neighbour_reach_m(const Scene& scene);

// The diameter of the rest criterion (end.displacement_tolerance_diameters, end.speed_tolerance,
// end.window_sqrt_d_over_g), m: the smallest the size distribution gives (d if monosized), so
// that the tolerances bound every particle's motion relative to its own diameter.
double rest_diameter_m(const Scene& scene);

// Fills van_der_waals.cutoff_gap_m, time_step.value_s, end.window_s and
// output.timeseries_interval_s where they are auto; checks the box against the reach.
// Returns the time-step limits. Throws SceneError naming the key.
TimeStepLimits resolve_scene(Scene& scene);

// end.window_s against its meaningful lower bound (called by resolve_scene): at least the time
// a sphere falling from rest needs to move end.displacement_tolerance_diameters, and 10 steps.
void check_rest_window(const Scene& resolved_scene);

// Warnings for a time step given in the scene (time_step.value_s) above a stability limit
// that binds for the scheme (packsim check prints them): one line each, empty if none.
std::vector<std::string> given_step_warnings(const Scene& resolved_scene, const TimeStepLimits& limits);

}  // namespace packsim

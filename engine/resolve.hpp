// Resolution of a parsed scene: `auto` values filled in and cross-key checks.
#pragma once
#include "scene.hpp"
#include "time_step.hpp"

namespace packsim {

// Neighbour reach: 2R + (vdW cut-off if particle vdW is on) + skin, m.
double neighbour_reach_m(const Scene& scene);

// Fills van_der_waals.cutoff_gap_m, time_step.value_s, end.window_s and
// output.timeseries_interval_s where they are auto; checks the box against the reach.
// Returns the time-step limits. Throws SceneError naming the key.
TimeStepLimits resolve_scene(Scene& scene);

}  // namespace packsim

// The initial column: random, non-overlapping spheres, at rest or at initial.random_speed_m_s.
#pragma once
#include <vector>

#include "core/particles.hpp"
#include "scene/scene.hpp"

namespace packsim {

// Column height H = Σ (π/6) D_i³ / ((1 − ε) L²) (monosized: N (π/6) d³ / ((1 − ε) L²)):
// the column [0, H] × L² holding the spheres of the scene's diameters has porosity ε.
double column_height_m(const Scene& scene);
// The same for the given diameters (m).
double column_height_m(const Scene& scene, const std::vector<double>& diameters_m);

// An estimate of the earliest simulated time at which the run can be at rest (s): the top of
// the column falls freely onto the densest bed it could form (porosity 0.36, random close
// packing), and then one at-rest window (end.window_s) must pass. 0 without gravity. For the
// progress line's "time left"; not a strict bound (van der Waals may pull a sphere down a
// little faster than g), but settling runs take longer: 1000 µm 0.18 s against 0.45 s
// measured, 1 µm 5.7 ms against 6.4 ms.
double earliest_rest_time_s(const Scene& resolved_scene);

// Random sequential insertion of centres in [0, L)² × [R_i, H − R_i], largest sphere first
// (size_distribution.hpp), each checked against all placed ones with the minimum image in x
// and y. Reproducible from scene.seed: the positions from its stream, the sizes from their own.
// Throws SceneError when the porosity leaves no room (too many rejected tries).
Particles initial_column(const Scene& scene);

}  // namespace packsim

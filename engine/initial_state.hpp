// The initial column: random, non-overlapping spheres at rest at a given porosity.
#pragma once
#include "particles.hpp"
#include "scene.hpp"

namespace packsim {

// Column height H = N (π/6) d³ / ((1 − ε) L²): the column [0, H] × L² has porosity ε.
double column_height_m(const Scene& scene);

// Random sequential insertion of centres in [0, L)² × [R, H − R], each checked against all
// placed ones with the minimum image in x and y. Reproducible from scene.seed.
// Throws SceneError when the porosity leaves no room (too many rejected tries).
Particles initial_column(const Scene& scene);

}  // namespace packsim

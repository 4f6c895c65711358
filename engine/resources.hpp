// Resource guard: a scene whose step count or memory would be absurd is refused before
// anything is allocated or written (packsim exits 2 with the estimate).
#pragma once
#include <string>

#include "scene.hpp"

namespace packsim {

// Most steps a run may be asked for (end.max_time_s / time_step.value_s). The paper scene
// at 1 µm asks for 9.1e11 steps (its 5 s cap at dt = 5.5e-12 s; it settles long before), so
// the limit sits above that. run.allow_huge: true lifts it.
inline constexpr double kMaxSteps = 1e12;

struct ResourceEstimate {
  double steps = 0.0;               // end.max_time_s / dt, the most the run can take
  double pairs_per_particle = 0.0;  // listed pairs in the densest packing, see resources.cpp
  double timeseries_samples = 0.0;
  double memory_bytes = 0.0;        // peak, roughly (the largest arrays and their copies)
};

// For a resolved scene.
ResourceEstimate estimate_resources(const Scene& scene);

// Physical memory of this machine (sysconf), bytes; 0 if unknown.
double physical_memory_bytes();

// Throws SceneError with the estimate unless scene.allow_huge: steps above kMaxSteps, or
// memory above `ram_bytes` (skipped when ram_bytes is 0).
void check_resources(const Scene& scene, double ram_bytes = physical_memory_bytes());

}  // namespace packsim

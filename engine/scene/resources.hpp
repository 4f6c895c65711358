// Resource guard: a scene whose step count or memory would be absurd is refused before
// anything is allocated or written (packsim exits 2 with the estimate).
#pragma once
#include <string>

#include "scene/scene.hpp"

namespace packsim {

// Most steps a run may be asked for (end.max_time_s / time_step.value_s). The paper scene
// at 1 µm asks for 9.1e11 steps (its 5 s cap at dt = 5.5e-12 s; it settles long before), so
// the limit sits above that. run.allow_huge: true lifts it.
inline constexpr double kMaxSteps = 1e12;

struct ResourceEstimate {
  double steps = 0.0;               // end.max_time_s / dt, the most the run can take
  double pairs_per_particle = 0.0;  // listed pairs in the densest packing, see resources.cpp
  double timeseries_samples = 0.0;
  double memory_bytes = 0.0;        // peak resident set, a fit of measured ones (resources.cpp)
};

// For a resolved scene.
ResourceEstimate estimate_resources(const Scene& scene);

// Physical memory of this machine (sysconf), bytes; 0 if unknown.
double physical_memory_bytes();
// What a new process may use: the least of the physical memory, /proc/meminfo's
// MemAvailable and a cgroup's memory.max; bytes, 0 if unknown.
double available_memory_bytes();

// The program itself (code, libraries, HDF5's and OpenMP's set-up), outside memory_bytes.
inline constexpr double kFixedBytes = 18.0 * 1024 * 1024;
// The share of the available memory a run may plan to use: the rest is headroom for the
// allocator's fragmentation, the page cache and the spread of the fit (resources.cpp).
inline constexpr double kUsableFraction = 0.9;

// Throws SceneError with the estimate unless scene.allow_huge: steps above kMaxSteps, or
// memory_bytes + kFixedBytes above kUsableFraction × `ram_bytes` (skipped when 0).
void check_resources(const Scene& scene, double ram_bytes = available_memory_bytes());

}  // namespace packsim

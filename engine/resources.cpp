// Resource estimate and guard (see resources.hpp).
#include "resources.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "resolve.hpp"
#include "size_distribution.hpp"

namespace packsim {
namespace {

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::string bytes_text(double b) {
  const char* unit[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int k = 0;
  while (b >= 1024.0 && k < 6) {
    b /= 1024.0;
    ++k;
  }
  return g3(b) + " " + unit[k];
}

}  // namespace

ResourceEstimate estimate_resources(const Scene& s) {
  ResourceEstimate e;
  const double dt = s.time_step_s.value_or(0.0);
  const double n = static_cast<double>(s.count);
  e.steps = dt > 0.0 ? s.max_time_s / dt : 0.0;
  // Listed pairs per particle: half the neighbours within the reach at the densest packing
  // of spheres (solid fraction π/√18 = 0.74): 4 φ (reach/d)³. 3.9 for 1000 µm (measured on a
  // settled bed: 4.0), 67 for 1 µm with its 1.7 d van der Waals cut-off.
  // Unequal sizes: the same count with d³ → ⟨D³⟩ (number density 6 φ/(π ⟨D³⟩)) and every
  // pair at the largest reach, an upper bound.
  const double rd = neighbour_reach_m(s) / s.diameter_m;
  e.pairs_per_particle = s.size_distribution == SizeDistribution::monosized
      ? 4.0 * 0.7405 * rd * rd * rd
      : 4.0 * 0.7405 * std::pow(neighbour_reach_m(s), 3) / distribution_summary(s).mean_cube_m3;
  const double interval = s.timeseries_interval_s.value_or(0.0);
  const double every = dt > 0.0 ? std::max(1.0, std::round(interval / dt)) : 1.0;
  e.timeseries_samples = e.steps / every + 2.0;
  // Bytes: per particle 6 Vec3 + 4 doubles + 2 int32 of state, 2 predicted velocities, floor
  // ξ_s, window start, list reference, CSR, cell list (≈ 400 B); per pair the list (i, j,
  // shifts, ξ_s, two CSR entries, implicit-dashpot c and n̂), the kernel's output, the
  // rebuild's new list and the output's contact records (≈ 320 B); per time-series sample
  // 32 B stored plus the writer's and the checkpoint's copies (96 B); per snapshot N (24 + 8) B.
  const double snapshots = static_cast<double>(s.snapshot_times_s.size());
  e.memory_bytes = n * 400.0 + n * e.pairs_per_particle * 320.0 + e.timeseries_samples * 96.0 +
                   snapshots * n * 32.0;
  return e;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

void check_resources(const Scene& s, double ram_bytes) {
  if (s.allow_huge) return;
  const ResourceEstimate e = estimate_resources(s);
  const std::string lift = "; set run.allow_huge: true to run it anyway";
  if (e.steps > kMaxSteps)
    throw SceneError("scene: end.max_time_s: " + g3(s.max_time_s) + " s at time_step.value_s = " +
                     g3(*s.time_step_s) + " s is " + g3(e.steps) + " steps, more than the guard's " +
                     g3(kMaxSteps) + " (at 100 ns per particle-step, " +
                     g3(e.steps * static_cast<double>(s.count) * 1e-7 / 3.15576e7) +
                     " years); lower end.max_time_s or raise time_step.value_s" + lift);
  if (ram_bytes > 0.0 && e.memory_bytes > ram_bytes) {
    // Name the key behind the largest part of the estimate.
    const double n = static_cast<double>(s.count);
    const double part_particles = n * (400.0 + e.pairs_per_particle * 320.0);
    const double part_series = e.timeseries_samples * 96.0;
    const double part_snaps = static_cast<double>(s.snapshot_times_s.size()) * n * 32.0;
    std::string key = "particles.count";
    if (part_series > part_particles && part_series > part_snaps) key = "output.timeseries_interval_s";
    else if (part_snaps > part_particles) key = "output.snapshot_times_s";
    throw SceneError("scene: " + key + ": the run would need about " + bytes_text(e.memory_bytes) +
                     " of memory (N = " + std::to_string(s.count) + ", " + g3(e.pairs_per_particle) +
                     " listed pairs per particle, " + g3(e.timeseries_samples) + " time-series samples, " +
                     std::to_string(s.snapshot_times_s.size()) + " snapshots), more than this machine's " +
                     bytes_text(ram_bytes) + lift);
  }
}

}  // namespace packsim

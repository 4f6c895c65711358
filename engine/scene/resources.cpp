// Resource estimate and guard (see resources.hpp).
#include "scene/resources.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scene/resolve.hpp"
#include "scene/size_distribution.hpp"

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
  // Bytes: a fit of the peak resident set (/usr/bin/time -v) measured on ae6ea7e, Release,
  // 1 mm and 1 µm, N = 16 000 to 1 000 000, through the run's densest state and its writing:
  // - the loose initial column (`bench`, 0.09 pairs per particle): 645 B per particle
  //   (592 from N = 16 000 to 64 000, 643 from 64 000 to 1 000 000);
  // - a settled 1 mm bed (`bench --from` a 1024 bed tiled ×1–×64, 3.92 pairs): 1066 B, so
  //   124 B per near pair; the same bed at 1 µm (3.92 near + 47.2 far pairs): 2071 B, so
  //   21.3 B per far pair;
  // - more than one thread: 240 B per particle (T = 2 and 8 alike);
  // - writing the packing (`run` less `bench` on the same state): 1.6–2.1 × the bytes
  //   written, 224 B per particle (packing and .vtp); 2.1 taken; each contact 64 B in the
  //   file, held four times over (the diagnostics, their columns, the HDF5 image and the
  //   sealed copy): 256 B;
  // - writing a checkpoint (SIGTERM at N = 64 000): 2.1 × its 284 B per particle (280 B and
  //   88 B per near pair, 20 B per far pair, counted from its layout);
  // - a fixed 18 MiB (the program), kFixedBytes.
  // Near pairs are those within d + skin (4 φ (1 + skin/d)³ at the densest packing: 3.94 for
  // skin 0.1 d, measured 3.92), the rest of the listed ones far; contacts counted as near
  // pairs. Per time-series sample 32 B stored plus the writer's and the checkpoint's copies
  // (96 B); per snapshot N 32 B held, and its share of the files (72 B) when written.
  // 10⁷ spheres of 1 mm: 26 GB (an earlier estimate of 16.5 GB passed on a 23 GB machine, and
  // the run died of std::bad_alloc).
  const double near = std::min(e.pairs_per_particle, 4.0 * 0.7405 * std::pow(1.0 + s.skin_diameters, 3.0));
  const double far = e.pairs_per_particle - near;
  const double snapshots = static_cast<double>(s.snapshot_times_s.size());
  const double state = 645.0 + 124.0 * near + 21.3 * far + (s.threads > 1 ? 240.0 : 0.0) + 32.0 * snapshots;
  const double packing = 2.1 * (224.0 + 72.0 * snapshots) + 256.0 * near;
  const double checkpoint = 2.1 * (280.0 + 88.0 * near + 20.0 * far + 32.0 * snapshots);
  e.memory_bytes = n * (state + std::max(packing, checkpoint)) + e.timeseries_samples * 96.0;
  return e;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

double available_memory_bytes() {
  double available = physical_memory_bytes();
  const auto lower = [&available](double v) {
    if (v > 0.0 && (available <= 0.0 || v < available)) available = v;
  };
  if (std::FILE* f = std::fopen("/proc/meminfo", "r")) {
    char line[256];
    unsigned long long kib = 0;
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "MemAvailable: %llu kB", &kib) == 1) lower(1024.0 * static_cast<double>(kib));
    std::fclose(f);
  }
  if (std::FILE* f = std::fopen("/sys/fs/cgroup/memory.max", "r")) {  // a container's limit ("max": none)
    unsigned long long bytes = 0;
    if (std::fscanf(f, "%llu", &bytes) == 1) lower(static_cast<double>(bytes));
    std::fclose(f);
  }
  return available;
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
  if (ram_bytes > 0.0 && e.memory_bytes + kFixedBytes > kUsableFraction * ram_bytes) {
    // Name the key behind the largest part of the estimate.
    const double n = static_cast<double>(s.count);
    const double part_series = e.timeseries_samples * 96.0;
    const double part_snaps = static_cast<double>(s.snapshot_times_s.size()) * n * (32.0 + 2.1 * 72.0);  // at most
    const double part_particles = e.memory_bytes - part_series - part_snaps;
    std::string key = "particles.count";
    if (part_series > part_particles && part_series > part_snaps) key = "output.timeseries_interval_s";
    else if (part_snaps > part_particles) key = "output.snapshot_times_s";
    throw SceneError("scene: " + key + ": the run would need about " + bytes_text(e.memory_bytes) +
                     " of memory (N = " + std::to_string(s.count) + ", " + g3(e.pairs_per_particle) +
                     " listed pairs per particle, " + g3(e.timeseries_samples) + " time-series samples, " +
                     std::to_string(s.snapshot_times_s.size()) + " snapshots; a fit of measured peaks), more than " +
                     g3(100.0 * kUsableFraction) + " % of the " + bytes_text(ram_bytes) +
                     " of memory available here" + lift);
  }
}

}  // namespace packsim

// The starting state of `packsim bench --from PACKING.h5 [--tile K]` (bench/README.md).
//
// A benchmark needs a representative state of the scene being timed, which for the fine
// scenes the paper's explicit scheme cannot produce by settling them (docs/model.md, "Scales": 1e-10 s
// steps; the implicit dashpot can, bench/README.md). So the particles of a packing file
// are adapted to the scene:
// - scaled: if the packing's number-mean diameter differs from that of the diameters the
//   scene draws for as many particles (d for a monosized scene), positions are scaled by
//   their ratio about the origin (the floor stays at z = 0, the periodic box of
//   width_diameters × d is the same in diameters), radii likewise, and the particles start
//   at rest (a settled bed's residual motion has no meaning at another size). A bed of the
//   scene's own distribution at another d so keeps its sizes relative to d, and a polydisperse
//   bed is not shrunk onto the scene's median;
// - tiled: K copies stacked in z, copy k shifted up by k (z_top + 0.01 d), z_top the top of
//   the highest sphere, so that an N = 1024 bed gives an N = 1024 K column of beds in the
//   same periodic box (no overlaps are created; each copy falls 0.01 d onto the one below).
// The contact history starts at zero (it is not stored in a packing file).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "core/particles.hpp"
#include "scene/scene.hpp"
#include "scene/size_distribution.hpp"

namespace packsim {

// The factor the packing's lengths are scaled by: the number-mean diameter of the sizes the
// scene draws for the packing's N over the packing's own (1 when they agree up to rounding).
inline double bench_scale(const Particles& from, const Scene& scene) {
  const std::size_t n = from.size();
  double mean_d = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean_d += 2.0 * from.radius[i];
  mean_d = n ? mean_d / static_cast<double>(n) : scene.diameter_m;
  Scene one = scene;  // the sizes of one copy (--tile stacks copies of the packing)
  one.count = static_cast<std::int64_t>(std::max<std::size_t>(n, 1));
  const double scene_mean_d = diameters_summary(particle_diameters(one)).number_mean_m;
  double scale = scene_mean_d / mean_d;
  if (std::abs(scale - 1.0) < 1e-12) scale = 1.0;  // the same diameter (mean up to rounding)
  return scale;
}

// The packing must give a state of this scene: finite positions, radii positive and finite,
// and scaled by bench_scale every diameter within the scene's sizes [d_min, d_max]: none
// larger than the largest sphere, which sets the neighbour list's reach (a larger one would
// be missed by the list, and one larger than the box overlaps its own images), none smaller
// than the smallest, which sets the time step and the rest criterion; and a packing of one
// size for a scene of several is no state of it. Throws SceneError naming the file and the
// particle.
inline void check_bench_source(const Particles& from, const Scene& scene, const std::string& path) {
  const std::size_t n = from.size();
  if (n == 0) throw SceneError(path + ": --from: the packing holds no particles");
  for (std::size_t i = 0; i < n; ++i) {
    if (!from.position[i].allFinite() || !from.velocity[i].allFinite() || !from.angular_velocity[i].allFinite())
      throw SceneError(path + ": --from: particle " + std::to_string(i) + " has a non-finite position or velocity");
    if (!(from.radius[i] > 0.0 && std::isfinite(from.radius[i])))
      throw SceneError(path + ": --from: particle " + std::to_string(i) + " has a radius that is not finite and > 0");
  }
  const double scale = bench_scale(from, scene);
  const double d_min = smallest_diameter_m(scene), d_max = largest_diameter_m(scene);
  const std::string sizes = d_min == d_max ? "the scene's d = " + format_double(d_max) + " m"
                                           : "the scene's diameters [" + format_double(d_min) + ", " +
                                                 format_double(d_max) + "] m";
  // Too large first: one huge sphere shrinks every other one below d_min, and is the cause.
  for (const bool large : {true, false})
    for (std::size_t i = 0; i < n; ++i) {
      const double d = 2.0 * from.radius[i] * scale;
      if (large ? d > d_max * (1.0 + 1e-9) : d < d_min * (1.0 - 1e-9))
        throw SceneError(path + ": --from: particle " + std::to_string(i) + " has radius " + format_double(from.radius[i]) +
                         " m; scaled by " + format_double(scale) + " to the scene's sizes its diameter " + format_double(d) +
                         " m lies outside " + sizes + " (bench needs a packing of the scene's size distribution)");
    }
  bool one_size = true;
  for (std::size_t i = 0; i < n; ++i) one_size = one_size && from.radius[i] == from.radius[0];
  if (one_size && d_min != d_max)
    throw SceneError(path + ": --from: the packing's spheres are all of one size, but the scene's particles." +
                     "size_distribution spans [" + format_double(d_min) + ", " + format_double(d_max) +
                     "] m (bench needs a packing of the scene's size distribution)");
}

inline Particles bench_state(const Particles& from, const Scene& scene, int tile) {
  const std::size_t n = from.size();
  const double scale = bench_scale(from, scene), diameter_m = scene.diameter_m, density_kg_m3 = scene.material.density_kg_m3;
  double top = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    top = std::max(top, scale * (from.position[i].z() + from.radius[i]));
  const double lift = top + 0.01 * diameter_m;
  Particles p;
  for (int k = 0; k < tile; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      const double r = scale == 1.0 ? from.radius[i] : scale * from.radius[i];
      const Vec3 x = (scale == 1.0 ? from.position[i] : scale * from.position[i]) + Vec3(0.0, 0.0, k * lift);
      if (scale == 1.0) p.add(x, r, density_kg_m3, from.velocity[i], from.angular_velocity[i]);
      else p.add(x, r, density_kg_m3);
    }
  return p;
}

}  // namespace packsim

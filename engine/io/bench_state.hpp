// The starting state of `packsim bench --from PACKING.h5 [--tile K]` (bench/README.md).
//
// A benchmark needs a representative state of the scene being timed, which for the fine
// scenes the paper's explicit scheme cannot produce by settling them (docs/model.md, "Scales": 1e-10 s
// steps; the implicit dashpot can, bench/README.md). So the particles of a packing file
// are adapted to the scene:
// - scaled: if the packing's mean diameter differs from the scene's, positions are scaled
//   by d_scene / d_packing about the origin (the floor stays at z = 0, the periodic box of
//   width_diameters × d is the same in diameters), radii likewise, and the particles start
//   at rest (a settled bed's residual motion has no meaning at another size);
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

namespace packsim {

// The packing must give a state of this scene: finite positions, radii positive and finite,
// and scaled to the scene's diameter (above) none larger than the scene's spheres, which set
// the neighbour list's reach (a larger one would be missed by the list, and one larger than
// the box overlaps its own images). Throws SceneError naming the file and the particle.
inline void check_bench_source(const Particles& from, double diameter_m, const std::string& path) {
  const std::size_t n = from.size();
  if (n == 0) throw SceneError(path + ": --from: the packing holds no particles");
  double mean_d = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!from.position[i].allFinite() || !from.velocity[i].allFinite() || !from.angular_velocity[i].allFinite())
      throw SceneError(path + ": --from: particle " + std::to_string(i) + " has a non-finite position or velocity");
    if (!(from.radius[i] > 0.0 && std::isfinite(from.radius[i])))
      throw SceneError(path + ": --from: particle " + std::to_string(i) + " has a radius that is not finite and > 0");
    mean_d += 2.0 * from.radius[i] / static_cast<double>(n);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (2.0 * from.radius[i] / mean_d > 1.0 + 1e-9)
      throw SceneError(path + ": --from: particle " + std::to_string(i) + " has radius " +
                       format_double(from.radius[i]) + " m, " + format_double(2.0 * from.radius[i] / mean_d) +
                       " times the packing's mean diameter; scaled to the scene's d = " + format_double(diameter_m) +
                       " m it would be larger than the scene's spheres (bench needs a packing of the scene's size)");
}

inline Particles bench_state(const Particles& from, double diameter_m, double density_kg_m3, int tile) {
  const std::size_t n = from.size();
  double mean_d = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean_d += 2.0 * from.radius[i];
  mean_d = n ? mean_d / static_cast<double>(n) : diameter_m;
  double scale = diameter_m / mean_d;
  if (std::abs(scale - 1.0) < 1e-12) scale = 1.0;  // the same diameter (mean up to rounding)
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

// The solid-fraction profile φ(z) of the whole bed and the location of its free surface.
#pragma once
#include <vector>

#include "packstat/packing.hpp"

namespace packstat {

// φ in bins [k dz, (k+1) dz), k = 0 … up to the top of the highest sphere: exact slice volume
// of every sphere over the bin volume lx·ly·dz (overlapping volume, if any, counts for each
// sphere, which keeps Σφ·V = N·πd³/6).
struct Profile {
  double dz = 0.1;
  std::vector<double> solid_fraction;
  double z(std::size_t k) const { return (k + 0.5) * dz; }  // bin centre
};
Profile solid_fraction_profile(const Packing& p, double dz);

// Solid volume of all spheres between the planes z1 < z2 (exact, whole periodic box).
double solid_volume_in_slab(const Packing& p, double z1, double z2);

// The free surface: the highest height z_s at which the solid fraction of the slab
// [z − w/2, z + w/2] (w = window, 1 d by default) is still at least half the bulk value φ_b,
// with φ_b the solid fraction of [floor_margin, z_s − surface_margin] (the sample slab
// itself), found by fixed-point iteration from φ_b of [floor_margin, z_top / 2]. A mid-height
// crossing of a smoothed profile is robust to the sparse branches on top of a loose packing
// (which the top sphere, or a "top layer", is not). For a bed of whole layers p apart it lies
// half a spacing above the centres of the top layer: the top of a uniform bed holding the same
// solid (a Gibbs dividing surface); for a loose bed, where the density fades over several d,
// in the middle of the fade.
struct Surface {
  double z = 0.0;                // z_s
  double bulk_solid_fraction = 0.0;  // φ_b
  double top_z = 0.0;            // max(z_i + r_i)
  int iterations = 0;
  bool converged = false;
};
Surface locate_free_surface(const Packing& p, double floor_margin, double surface_margin,
                            double window = 1.0, double dz = 0.02);

}  // namespace packstat

// The central sample: the region whose porosity is reported and whose particles (centres
// inside) are the reference particles of every per-particle measure.
#pragma once
#include <string>
#include <vector>

#include "packstat/packing.hpp"

namespace packstat {

enum class SampleShape { Slab, Sphere };
const char* to_string(SampleShape s);

struct SampleRegion {
  SampleShape shape = SampleShape::Slab;
  double z_lo = 0.0, z_hi = 0.0;  // slab: the full periodic box between these heights
  Vec3 centre = Vec3::Zero();     // sphere
  double radius = 0.0;            // sphere

  // Is the point inside (lateral distances by minimum image)?
  bool contains(const Vec3& x, double lx, double ly) const;
  double volume(double lx, double ly) const;
  bool empty() const;
  std::string describe() const;  // for messages, in the packing's units
};

// Slab from z_lo to z_hi across the whole box.
SampleRegion slab_region(double z_lo, double z_hi);

// The largest sphere in the slab [z_lo, z_hi] that does not meet its own periodic images:
// centre (lx/2, ly/2, (z_lo + z_hi)/2), radius min((z_hi − z_lo)/2, lx/2, ly/2).
SampleRegion central_sphere(double lx, double ly, double z_lo, double z_hi);

// The sample of `shape` between floor_margin above the floor and surface_margin below the
// free surface z_s.
SampleRegion sample_region(SampleShape shape, double lx, double ly, double surface_z,
                           double floor_margin, double surface_margin);

// Indices (ascending) of the particles whose centres lie in the region.
std::vector<int> particles_in(const Packing& p, const SampleRegion& region);

}  // namespace packstat

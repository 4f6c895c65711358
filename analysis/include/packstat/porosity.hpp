// Porosity of a sample region by exact sphere–region intersection volumes.
#pragma once
#include "packstat/packing.hpp"
#include "packstat/sample.hpp"

namespace packstat {

// Σ_i V(sphere_i ∩ region), periodic images of every sphere included (for a slab they are
// implied: the slab spans the box). Overlaps between spheres count for each sphere.
double solid_volume_in(const Packing& p, const SampleRegion& region);

// 1 − solid_volume_in / region volume.
double porosity(const Packing& p, const SampleRegion& region);

}  // namespace packstat

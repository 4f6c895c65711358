#include "packstat/sample.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "packstat/geometry.hpp"

namespace packstat {

const char* to_string(SampleShape s) { return s == SampleShape::Slab ? "slab" : "sphere"; }

bool SampleRegion::contains(const Vec3& x, double lx, double ly) const {
  if (shape == SampleShape::Slab) return x.z() >= z_lo && x.z() < z_hi;
  double dx = x.x() - centre.x(), dy = x.y() - centre.y();
  dx -= lx * std::round(dx / lx);
  dy -= ly * std::round(dy / ly);
  const double dz = x.z() - centre.z();
  return dx * dx + dy * dy + dz * dz < radius * radius;
}

double SampleRegion::volume(double lx, double ly) const {
  return shape == SampleShape::Slab ? lx * ly * std::max(0.0, z_hi - z_lo) : sphere_volume(radius);
}

bool SampleRegion::empty() const {
  return shape == SampleShape::Slab ? !(z_hi > z_lo) : !(radius > 0.0);
}

std::string SampleRegion::describe() const {
  std::ostringstream s;
  if (shape == SampleShape::Slab)
    s << "slab " << z_lo << " <= z < " << z_hi;
  else
    s << "sphere of radius " << radius << " about (" << centre.x() << ", " << centre.y() << ", "
      << centre.z() << ")";
  return s.str();
}

SampleRegion slab_region(double z_lo, double z_hi) {
  SampleRegion r;
  r.shape = SampleShape::Slab;
  r.z_lo = z_lo;
  r.z_hi = z_hi;
  return r;
}

SampleRegion central_sphere(double lx, double ly, double z_lo, double z_hi) {
  SampleRegion r;
  r.shape = SampleShape::Sphere;
  r.z_lo = z_lo;
  r.z_hi = z_hi;
  r.centre = Vec3(0.5 * lx, 0.5 * ly, 0.5 * (z_lo + z_hi));
  r.radius = std::max(0.0, std::min({0.5 * (z_hi - z_lo), 0.5 * lx, 0.5 * ly}));
  return r;
}

SampleRegion sample_region(SampleShape shape, double lx, double ly, double surface_z,
                           double floor_margin, double surface_margin) {
  const double lo = floor_margin, hi = surface_z - surface_margin;
  return shape == SampleShape::Slab ? slab_region(lo, hi) : central_sphere(lx, ly, lo, hi);
}

std::vector<int> particles_in(const Packing& p, const SampleRegion& region) {
  std::vector<int> out;
  if (region.empty()) return out;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (region.contains(p.position[i], p.lx, p.ly)) out.push_back(static_cast<int>(i));
  return out;
}

}  // namespace packstat

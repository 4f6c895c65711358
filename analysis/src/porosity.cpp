#include "packstat/porosity.hpp"

#include <cmath>

#include "packstat/geometry.hpp"

namespace packstat {

double solid_volume_in(const Packing& p, const SampleRegion& region) {
  if (region.empty()) return 0.0;
  double v = 0.0;
  if (region.shape == SampleShape::Slab) {
    // The slab spans the periodic box: every sphere's periodic images together put exactly
    // one copy of its volume into the box, so the slab cut of the sphere itself is the answer.
    for (std::size_t i = 0; i < p.size(); ++i)
      v += sphere_slab_volume(p.position[i].z(), p.radius[i], region.z_lo, region.z_hi);
    return v;
  }
  const Vec3& c = region.centre;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const double dz = p.position[i].z() - c.z();
    if (std::fabs(dz) >= region.radius + r) continue;
    double dx0 = p.position[i].x() - c.x(), dy0 = p.position[i].y() - c.y();
    dx0 -= p.lx * std::round(dx0 / p.lx);
    dy0 -= p.ly * std::round(dy0 / p.ly);
    const int kx = static_cast<int>(std::ceil((region.radius + r) / p.lx));
    const int ky = static_cast<int>(std::ceil((region.radius + r) / p.ly));
    for (int a = -kx; a <= kx; ++a) {
      for (int b = -ky; b <= ky; ++b) {
        const double dx = dx0 + a * p.lx, dy = dy0 + b * p.ly;
        v += sphere_sphere_volume(std::sqrt(dx * dx + dy * dy + dz * dz), region.radius, r);
      }
    }
  }
  return v;
}

double porosity(const Packing& p, const SampleRegion& region) {
  return 1.0 - solid_volume_in(p, region) / region.volume(p.lx, p.ly);
}

}  // namespace packstat

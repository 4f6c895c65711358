// Exact intersection volumes used by the porosity and the solid-fraction profile.
#pragma once
#include <algorithm>
#include <cmath>

namespace packstat {

inline constexpr double kPi = 3.14159265358979323846;

inline double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// Volume of the sphere (centre height zc, radius r) between the planes z = z1 and z = z2
// (z1 <= z2). With t = z − zc the cross-section is π(r² − t²), so the volume is
// π [r² t − t³/3] between the clamped limits a = max(z1 − zc, −r), b = min(z2 − zc, r).
inline double sphere_slab_volume(double zc, double r, double z1, double z2) {
  const double a = std::max(z1 - zc, -r);
  const double b = std::min(z2 - zc, r);
  if (b <= a) return 0.0;
  const double r2 = r * r;
  return kPi * ((r2 * b - b * b * b / 3.0) - (r2 * a - a * a * a / 3.0));
}

// Volume of the lens common to two spheres of radii r1, r2 whose centres are D apart:
// V = π (r1 + r2 − D)² (D² + 2D(r1 + r2) − 3(r1 − r2)²) / (12 D)
// (the sum of the two spherical caps cut by the radical plane), the smaller sphere's volume
// when one contains the other, and 0 when they are apart.
inline double sphere_sphere_volume(double D, double r1, double r2) {
  if (D >= r1 + r2) return 0.0;
  if (D <= std::fabs(r1 - r2)) return sphere_volume(std::min(r1, r2));
  const double s = r1 + r2 - D;
  const double dr = r1 - r2;
  return kPi * s * s * (D * D + 2.0 * D * (r1 + r2) - 3.0 * dr * dr) / (12.0 * D);
}

}  // namespace packstat

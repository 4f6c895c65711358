#include "packstat/profile.hpp"

#include <algorithm>
#include <cmath>

#include "packstat/geometry.hpp"

namespace packstat {

namespace {
double top_of_bed(const Packing& p) {
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z() + p.radius[i]);
  return top;
}
}  // namespace

Profile solid_fraction_profile(const Packing& p, double dz) {
  Profile prof;
  prof.dz = dz;
  const double top = top_of_bed(p);
  const std::size_t nb = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(top / dz)));
  prof.solid_fraction.assign(nb, 0.0);
  const double bin_volume = p.lx * p.ly * dz;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.position[i].z(), r = p.radius[i];
    const long k0 = std::max(0L, static_cast<long>(std::floor((z - r) / dz)));
    const long k1 = std::min(static_cast<long>(nb) - 1, static_cast<long>(std::floor((z + r) / dz)));
    for (long k = k0; k <= k1; ++k)
      prof.solid_fraction[k] += sphere_slab_volume(z, r, k * dz, (k + 1) * dz) / bin_volume;
  }
  return prof;
}

double solid_volume_in_slab(const Packing& p, double z1, double z2) {
  double v = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) v += sphere_slab_volume(p.position[i].z(), p.radius[i], z1, z2);
  return v;
}

Surface locate_free_surface(const Packing& p, double floor_margin, double surface_margin,
                            double window, double dz) {
  Surface s;
  s.top_z = top_of_bed(p);
  const Profile prof = solid_fraction_profile(p, dz);
  const std::size_t nb = prof.solid_fraction.size();
  // cum[k]: solid volume per unit area below z = k dz.
  std::vector<double> cum(nb + 1, 0.0);
  for (std::size_t k = 0; k < nb; ++k) cum[k + 1] = cum[k] + prof.solid_fraction[k] * dz;
  const long half = std::max(1L, std::lround(0.5 * window / dz));
  const double w = 2.0 * half * dz;  // the window actually used, a whole number of bins
  // smooth[k]: solid fraction of [k dz − w/2, k dz + w/2] (nothing lies outside [0, nb dz]).
  std::vector<double> smooth(nb + 1);
  for (long k = 0; k <= static_cast<long>(nb); ++k) {
    const long a = std::max(0L, k - half), b = std::min(static_cast<long>(nb), k + half);
    smooth[k] = (cum[b] - cum[a]) / w;
  }
  const double area = p.lx * p.ly;
  auto bulk = [&](double lo, double hi) { return solid_volume_in_slab(p, lo, hi) / (area * (hi - lo)); };
  auto crossing = [&](double threshold) {
    for (long k = static_cast<long>(nb); k >= 0; --k) {
      if (smooth[k] >= threshold) {
        if (k == static_cast<long>(nb)) return nb * dz;
        // Linear interpolation to the crossing between z_k and z_{k+1}.
        return k * dz + dz * (smooth[k] - threshold) / (smooth[k] - smooth[k + 1]);
      }
    }
    return 0.0;
  };

  double lo = floor_margin, hi = 0.5 * s.top_z;
  if (hi - lo < window) {  // a bed too thin for its margins: start from all of it
    lo = 0.0;
    hi = s.top_z;
  }
  s.bulk_solid_fraction = bulk(lo, hi);
  s.z = crossing(0.5 * s.bulk_solid_fraction);
  for (s.iterations = 1; s.iterations < 100; ++s.iterations) {
    lo = floor_margin;
    hi = s.z - surface_margin;
    if (hi - lo < window) break;  // no bulk left between the margins: the sample will be empty
    const double phib = bulk(lo, hi);
    const double z = crossing(0.5 * phib);
    if (std::fabs(z - s.z) <= 1e-12 * std::max(1.0, s.z)) {
      s.bulk_solid_fraction = phib;
      s.converged = true;
      break;
    }
    s.bulk_solid_fraction = phib;
    s.z = z;
  }
  return s;
}

}  // namespace packstat

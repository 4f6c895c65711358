// Plausibility of a packing before it is measured (see plausibility.hpp).
#include "packstat/plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "packstat/cell_list.hpp"
#include "packstat/errors.hpp"

namespace packstat {

void check_plausible(const Packing& raw, const std::string& source, const BoxNames& names) {
  const double d = mean_diameter(raw);
  const double lx = raw.lx / d, ly = raw.ly / d;
  for (const auto& [name, v, metres] : {std::tuple{names.x, lx, raw.lx}, std::tuple{names.y, ly, raw.ly}}) {
    if (!(v >= 1.0)) {
      std::ostringstream m;
      m << name << " is " << metres << ", " << v << " mean diameters: the box is narrower than a sphere";
      throw InputError(source + ": " + m.str());
    }
  }
  double z_lo = raw.position[0].z(), z_hi = z_lo;
  for (const auto& x : raw.position) {
    z_lo = std::min(z_lo, x.z());
    z_hi = std::max(z_hi, x.z());
  }
  const double height = (z_hi - z_lo) / d + 1.0;
  const double cells = std::ceil(lx) * std::ceil(ly) * std::ceil(height);
  const double limit = std::max(kMinGridCells, kMaxGridCellsPerSphere * static_cast<double>(raw.size()));
  if (!(cells <= limit)) {
    // The factor at fault: the box's floor alone, or else the height.
    std::ostringstream culprit;
    if (std::ceil(lx) * std::ceil(ly) > limit)
      culprit << (lx >= ly ? names.x : names.y) << " (" << (lx >= ly ? raw.lx : raw.ly) << ", "
              << std::max(lx, ly) << " mean diameters)";
    else
      culprit << "the bed height (" << height << " mean diameters for " << raw.size() << " spheres)";
    std::ostringstream m;
    m << "the neighbour grid would have " << cells << " cells (limit " << limit << ", "
      << kMaxGridCellsPerSphere << " a sphere): " << culprit.str()
      << " is absurd for the spheres' size; are positions, radii and box in the same unit?";
    throw InputError(source + ": " + m.str());
  }
  const Packing p = in_diameter_units(raw);
  const double r_big = *std::max_element(p.radius.begin(), p.radius.end());
  const CellList cells_list(p.position, p.lx, p.ly, 2.0 * r_big);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ri = p.radius[i];
    cells_list.for_each_within(p.position[i], 2.0 * r_big, [&](int j, const Vec3&, double r2) {
      if (j <= static_cast<int>(i)) return;
      const double rj = p.radius[j];
      const double overlap = ri + rj - std::sqrt(r2);
      if (overlap > kMaxOverlapFraction * std::min(ri, rj)) {
        std::ostringstream m;
        m << "spheres " << i << " and " << j << " overlap by " << overlap / std::min(ri, rj)
          << " of the smaller radius (at most " << kMaxOverlapFraction
          << " is accepted): duplicated or misplaced particles";
        throw InputError(source + ": " + m.str());
      }
    });
  }
}

void check_porosity(double porosity, const std::string& source) {
  if (!(porosity >= 0.0 && porosity < 1.0)) {
    std::ostringstream m;
    m << "the sample's porosity is " << porosity << ", outside [0, 1): not a packing of these spheres";
    throw InputError(source + ": " + m.str());
  }
}

}  // namespace packstat

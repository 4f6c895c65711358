#include "packstat/contact_network.hpp"

#include <algorithm>

#include "packstat/cell_list.hpp"

namespace packstat {

std::vector<ContactEdge> contact_network(const Packing& p, const SampleRegion& region, double c) {
  std::vector<ContactEdge> out;
  if (p.size() == 0 || region.empty()) return out;
  const double r_big = *std::max_element(p.radius.begin(), p.radius.end());
  const double reach = c * 2.0 * r_big;
  const CellList cells(p.position, p.lx, p.ly, reach);
  for (int i : particles_in(p, region)) {
    const Vec3& xi = p.position[i];
    cells.for_each_within(xi, reach, [&](int j, const Vec3& d, double r2) {
      if (j < i || (j == i && r2 == 0.0)) return;
      // A particle touching its own image appears twice (±d); keep one.
      if (j == i && (d.x() < 0 || (d.x() == 0 && (d.y() < 0 || (d.y() == 0 && d.z() < 0))))) return;
      const double lim = c * (p.radius[i] + p.radius[j]);
      if (r2 >= lim * lim) return;
      const Vec3 xj = xi + d;
      if (!region.contains(xj, p.lx, p.ly)) return;
      out.push_back({i, j, xi, xj});
    });
  }
  return out;
}

}  // namespace packstat

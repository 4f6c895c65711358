#include "packstat/angles.hpp"

#include <algorithm>
#include <cmath>

#include "packstat/cell_list.hpp"
#include "packstat/geometry.hpp"

namespace packstat {

AngleHistogram contact_angles(const Packing& p, const std::vector<int>& refs, double c,
                              double bin_deg) {
  AngleHistogram h;
  h.bin_deg = bin_deg;
  const std::size_t nb = static_cast<std::size_t>(std::lround(180.0 / bin_deg));
  h.theta_deg.resize(nb);
  h.count.assign(nb, 0.0);
  h.pdf.assign(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) h.theta_deg[b] = (b + 0.5) * bin_deg;
  if (p.size() == 0) return h;

  const double r_big = *std::max_element(p.radius.begin(), p.radius.end());
  const double reach = c * 2.0 * r_big;
  const CellList cells(p.position, p.lx, p.ly, reach);
  std::vector<Vec3> u;
  for (int i : refs) {
    u.clear();
    const double ri = p.radius[i];
    cells.for_each_within(p.position[i], reach, [&](int j, const Vec3& d, double r2) {
      if (j == i && r2 == 0.0) return;
      const double lim = c * (ri + p.radius[j]);
      if (r2 < lim * lim) u.push_back(d / std::sqrt(r2));
    });
    for (std::size_t a = 0; a < u.size(); ++a) {
      for (std::size_t b = a + 1; b < u.size(); ++b) {
        const double cosine = std::clamp(u[a].dot(u[b]), -1.0, 1.0);
        const double theta = std::acos(cosine) * 180.0 / kPi;
        const std::size_t k = std::min(nb - 1, static_cast<std::size_t>(theta / bin_deg));
        h.count[k] += 1.0;
        h.n_angles += 1.0;
      }
    }
  }
  if (h.n_angles > 0)
    for (std::size_t b = 0; b < nb; ++b) h.pdf[b] = h.count[b] / (h.n_angles * bin_deg);
  return h;
}

}  // namespace packstat

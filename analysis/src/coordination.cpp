#include "packstat/coordination.hpp"

#include <algorithm>

#include "packstat/cell_list.hpp"

namespace packstat {

std::vector<std::vector<int>> coordination_numbers(const Packing& p, const std::vector<double>& cs) {
  std::vector<std::vector<int>> counts(cs.size(), std::vector<int>(p.size(), 0));
  if (p.size() == 0 || cs.empty()) return counts;
  const double c_max = *std::max_element(cs.begin(), cs.end());
  const double r_big = *std::max_element(p.radius.begin(), p.radius.end());
  const double reach = c_max * 2.0 * r_big;
  const CellList cells(p.position, p.lx, p.ly, reach);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ri = p.radius[i];
    cells.for_each_within(p.position[i], reach, [&](int j, const Vec3&, double r2) {
      if (j == static_cast<int>(i) && r2 == 0.0) return;
      const double sum = ri + p.radius[j];
      for (std::size_t k = 0; k < cs.size(); ++k)
        if (r2 < cs[k] * cs[k] * sum * sum) ++counts[k][i];
    });
  }
  return counts;
}

CoordinationDistribution coordination_distribution(const std::vector<int>& per_particle,
                                                   const std::vector<int>& refs, double c) {
  CoordinationDistribution d;
  d.c = c;
  d.n_ref = refs.size();
  double sum = 0.0;
  for (int i : refs) {
    const int n = per_particle[i];
    if (static_cast<std::size_t>(n) >= d.count.size()) d.count.resize(n + 1, 0.0);
    d.count[n] += 1.0;
    sum += n;
  }
  d.mean = refs.empty() ? 0.0 : sum / refs.size();
  return d;
}

}  // namespace packstat

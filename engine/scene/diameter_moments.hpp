// The moments of a set of sphere diameters: number mean, Sauter mean, mean cube and geometric
// standard deviation, one body for packsim (the drawn diameters of `packsim check`) and
// packstat (size_distribution.csv), which includes it from here.
//
// Self-contained (standard library only), so that packstat can include it without the engine.
// The sums run over the diameters in the order given; both callers pass them sorted smallest
// first, and that order is part of the bits they print.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace finepack {

struct DiameterMoments {
  double number_mean = 0.0;    // ⟨D⟩
  double sauter_mean = 0.0;    // ⟨D³⟩/⟨D²⟩
  double mean_cube = 0.0;      // ⟨D³⟩ (the mean sphere volume is π/6 of it)
  double geometric_std = 1.0;  // exp(standard deviation of ln D); exactly 1 for equal sizes
};

// The moments of `sorted` (ascending, non-empty, every value > 0), in its units.
inline DiameterMoments diameter_moments(const std::vector<double>& sorted) {
  double m1 = 0.0, m2 = 0.0, m3 = 0.0, l1 = 0.0, l2 = 0.0;
  for (double x : sorted) {
    m1 += x;
    m2 += x * x;
    m3 += x * x * x;
    l1 += std::log(x);
    l2 += std::log(x) * std::log(x);
  }
  const double n = static_cast<double>(sorted.size());
  DiameterMoments out;
  out.number_mean = m1 / n;
  out.sauter_mean = m3 / m2;
  out.mean_cube = m3 / n;
  // Equal sizes: the rounded sums could leave a variance of a few ulps.
  if (sorted.front() != sorted.back())
    out.geometric_std = std::exp(std::sqrt(std::max(0.0, l2 / n - (l1 / n) * (l1 / n))));
  return out;
}

}  // namespace finepack

#include "packstat/size_classes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "scene/diameter_moments.hpp"

namespace packstat {

std::vector<SizeClass> size_classes(const Packing& p, const std::vector<int>& sample,
                                    const std::vector<int>& coordination, std::vector<int>* class_of_out) {
  const std::size_t n = p.size();
  std::vector<int> class_of(n, 0);
  std::vector<double> distinct(p.radius.begin(), p.radius.end());
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::size_t classes = 0;
  if (distinct.size() <= kMaxDiscreteClasses) {
    classes = distinct.size();
    for (std::size_t i = 0; i < n; ++i)
      class_of[i] = static_cast<int>(std::lower_bound(distinct.begin(), distinct.end(), p.radius[i]) - distinct.begin());
  } else {
    classes = kQuantileClasses;
    std::vector<std::size_t> rank(n);
    std::iota(rank.begin(), rank.end(), 0);
    std::stable_sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) { return p.radius[a] < p.radius[b]; });
    for (std::size_t k = 0; k < n; ++k) class_of[rank[k]] = static_cast<int>(k * classes / n);
  }
  std::vector<SizeClass> out(classes);
  for (auto& c : out) {
    c.diameter_lo = std::numeric_limits<double>::infinity();
    c.diameter_hi = 0.0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    SizeClass& c = out[class_of[i]];
    const double D = 2.0 * p.radius[i];
    c.diameter_lo = std::min(c.diameter_lo, D);
    c.diameter_hi = std::max(c.diameter_hi, D);
    c.diameter_mean += D;
    ++c.n_packing;
  }
  std::vector<double> sum(classes, 0.0);
  for (int i : sample) {
    ++out[class_of[i]].n_sample;
    sum[class_of[i]] += coordination[i];
  }
  for (std::size_t k = 0; k < classes; ++k) {
    out[k].diameter_mean /= static_cast<double>(out[k].n_packing);
    out[k].coordination_mean = out[k].n_sample ? sum[k] / static_cast<double>(out[k].n_sample) : std::nan("");
  }
  if (class_of_out) *class_of_out = std::move(class_of);
  return out;
}

SizeStats size_stats(const std::string& population, std::vector<double> D) {
  SizeStats s;
  s.population = population;
  s.n = D.size();
  if (D.empty()) {
    s.d_min = s.d10 = s.d50 = s.d90 = s.d_max = s.number_mean = s.sauter_mean = s.geometric_std = std::nan("");
    return s;
  }
  std::sort(D.begin(), D.end());
  const std::size_t n = D.size();
  const auto quantile = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n) - 1e-9));
    return D[std::min(n - 1, k == 0 ? 0 : k - 1)];
  };
  s.d_min = D.front();
  s.d_max = D.back();
  s.d10 = quantile(0.1);
  s.d50 = quantile(0.5);
  s.d90 = quantile(0.9);
  const finepack::DiameterMoments m = finepack::diameter_moments(D);
  s.number_mean = m.number_mean;
  s.sauter_mean = m.sauter_mean;
  s.geometric_std = m.geometric_std;
  return s;
}

}  // namespace packstat

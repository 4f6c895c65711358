#include "packstat/force_ratios.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "packstat/errors.hpp"

namespace packstat {

ForceRatios force_ratios(const Packing& p, const std::vector<int>& refs) {
  if (!p.forces) throw InputError("force ratios need the per-particle force datasets");
  const ForceSums& f = *p.forces;
  ForceRatios out;
  for (int i : refs) {
    const double w = f.weight[i];
    out.id.push_back(i);
    out.chi_v.push_back(f.vdw_net[i] / w);
    out.chi_v_prime.push_back(f.vdw_sum[i] / w);
    out.chi_c.push_back(f.contact_net[i] / w);
    out.chi_c_prime.push_back(f.contact_sum[i] / w);
  }
  return out;
}

LogPdf log10_pdf(const std::string& quantity, const std::vector<double>& chi, double bin) {
  LogPdf out;
  out.quantity = quantity;
  out.bin = bin;
  std::map<long, double> counts;  // bin index k: [k bin, (k+1) bin)
  double sum = 0.0, sum_log = 0.0;
  for (double x : chi) {
    sum += x;
    if (!(x > 0.0)) {
      ++out.n_zero;
      continue;
    }
    const double l = std::log10(x);
    sum_log += l;
    ++out.n_used;
    counts[static_cast<long>(std::floor(l / bin))] += 1.0;
  }
  out.mean = chi.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / chi.size();
  out.mean_log10 = out.n_used ? sum_log / out.n_used : std::numeric_limits<double>::quiet_NaN();
  if (counts.empty()) return out;
  // Every bin from the lowest to the highest occupied one, empty ones as 0.
  for (long k = counts.begin()->first; k <= counts.rbegin()->first; ++k) {
    out.log10_chi.push_back((k + 0.5) * bin);
    const auto it = counts.find(k);
    out.pdf.push_back(it == counts.end() ? 0.0 : it->second / (out.n_used * bin));
  }
  return out;
}

}  // namespace packstat

// Force ratios χ_v, χ'_v, χ_c, χ'_c (Eqs. 11 and 12, Figs. 10–12).
#pragma once
#include <string>
#include <vector>

#include "packstat/packing.hpp"

namespace packstat {

struct ForceRatios {
  std::vector<int> id;
  std::vector<double> chi_v;        // |Σ_j F_v,ij| / m_i g
  std::vector<double> chi_v_prime;  // Σ_j |F_v,ij| / m_i g
  std::vector<double> chi_c;        // |Σ_j F_c,ij| / m_i g, F_c = F_n + F_s
  std::vector<double> chi_c_prime;  // Σ_j |F_c,ij| / m_i g
};

// The ratios for the reference particles; InputError if the packing carries no forces.
ForceRatios force_ratios(const Packing& p, const std::vector<int>& refs);

// PDF of log10 χ over the values χ > 0, in bins [k·bin, (k+1)·bin) (k integer, so bins line up
// across packings), pdf integrating to 1 over log10 χ. Zeros cannot be logged: counted apart.
struct LogPdf {
  std::string quantity;
  double bin = 0.1;
  std::vector<double> log10_chi;  // bin centres
  std::vector<double> pdf;
  std::size_t n_used = 0;
  std::size_t n_zero = 0;
  double mean = 0.0;        // mean of χ over all values, zeros included
  double mean_log10 = 0.0;  // mean of log10 χ over the values χ > 0 (NaN if none)
};
LogPdf log10_pdf(const std::string& quantity, const std::vector<double>& chi, double bin = 0.1);

}  // namespace packstat

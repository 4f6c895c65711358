// Angular distribution P(θ) of the angles j–i–k between pairs of contacts of a particle (Fig. 6).
#pragma once
#include <vector>

#include "packstat/packing.hpp"

namespace packstat {

struct AngleHistogram {
  double bin_deg = 1.0;
  std::vector<double> theta_deg;  // bin centres 0.5 … 179.5
  std::vector<double> count;      // number of angles in each bin
  std::vector<double> pdf;        // count / (n_angles · bin_deg); integrates to 1 over degrees
  double n_angles = 0;
};

// For every reference particle i, every unordered pair (j, k) of its contacts — neighbours
// (periodic images included) with |r_ij| < c (r_i + r_j) — contributes the angle between
// r_j − r_i and r_k − r_i. Raw angle counts: no division by sin θ.
AngleHistogram contact_angles(const Packing& p, const std::vector<int>& refs, double c,
                              double bin_deg = 1.0);

}  // namespace packstat

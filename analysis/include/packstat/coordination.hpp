// Coordination numbers for a list of critical separations c (Figs. 8 and 9, Table II).
#pragma once
#include <vector>

#include "packstat/packing.hpp"

namespace packstat {

// counts[k][i]: number of particle images j ≠ i with |r_ij| < c_k (r_i + r_j) (the paper's
// c·d for equal spheres). The floor is not a neighbour. All particles.
std::vector<std::vector<int>> coordination_numbers(const Packing& p, const std::vector<double>& cs);

struct CoordinationDistribution {
  double c = 0.0;
  std::vector<double> count;  // count[n] = number of reference particles with n neighbours
  double mean = 0.0;
  std::size_t n_ref = 0;
};
CoordinationDistribution coordination_distribution(const std::vector<int>& per_particle,
                                                   const std::vector<int>& refs, double c);

}  // namespace packstat

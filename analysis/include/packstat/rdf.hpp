// Radial distribution function g(r) and N(r) (Eq. 9, Figs. 5 and 7).
#pragma once
#include <vector>

#include "packstat/packing.hpp"

namespace packstat {

struct RdfOptions {
  double dr = 0.02;    // bin width, d
  double r_max = 5.0;  // d
  // Normalise each reference particle's shell by its volume inside the bed, the heights
  // [domain_lo, domain_hi] where centres can be (floor + mean radius … free surface), instead
  // of by the full 4π r² dr. Without it g(r) falls at large r for every reference particle
  // whose shell reaches below the floor.
  bool edge_correction = true;
  double domain_lo = 0.5;
  double domain_hi = 1e300;
};

struct Rdf {
  std::vector<double> r;         // bin centres
  std::vector<double> g;         // dN / (ρ0 dV), dV = shell volume (inside the bed if corrected)
  std::vector<double> n_within;  // N(r) at the bin centre: mean number of centres within r
  std::vector<double> pair_count;  // raw counts in each bin, summed over reference particles
  std::size_t n_ref = 0;
  double rho0 = 0.0;
};

// Pairs between every reference particle and every other particle image (anywhere).
// ρ0 = 6(1 − ε)/π for a sample porosity ε in d units.
Rdf radial_distribution(const Packing& p, const std::vector<int>& refs, double rho0,
                        const RdfOptions& opt);

// Volume of the ball of radius s about height z0 between the planes a < b.
double ball_slab_volume(double z0, double s, double a, double b);

}  // namespace packstat

// The contact network for the Fig. 3 picture.
#pragma once
#include <vector>

#include "packstat/packing.hpp"
#include "packstat/sample.hpp"

namespace packstat {

struct ContactEdge {
  int i = 0, j = 0;  // i < j, or i == j for a particle touching its own periodic image
  Vec3 xi, xj;       // xj: the image of j nearest i (the one within c)
};

// Pairs with |r_ij| < c (r_i + r_j) whose two centres (j's image) both lie in `region`.
std::vector<ContactEdge> contact_network(const Packing& p, const SampleRegion& region, double c);

}  // namespace packstat

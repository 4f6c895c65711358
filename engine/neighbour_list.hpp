// Verlet pair list built from a cell list, periodic in x and y, with per-pair contact history.
//
// Pairs (i < j) whose minimum-image centre distance is below the reach
//   reach = 2R + vdW cut-off + skin
// are listed, sorted by (i, j): a fixed order, so every reduction over pairs is deterministic.
// Each pair stores the periodic shift that turns x_i − x_j into the minimum image at build
// time; positions are wrapped into [0, L) only at a build, so the shift stays valid until the
// next one. The list is rebuilt when some particle has moved more than skin/2 since the build
// (two particles approaching each other by at most `skin` cannot then enter the force range
// unlisted). Contact history (the tangential displacement ξ_s) lives with the pair and is
// carried to the new list by (i, j) key (contact_history.hpp): rebuilds and wraps keep it.
#pragma once
#include <cstdint>
#include <vector>

#include "particles.hpp"

namespace packsim {

struct PairList {
  std::vector<std::int32_t> i, j;        // i < j, lexicographically sorted
  std::vector<double> shift_x, shift_y;  // add to (x_i − x_j): minimum image, m
  std::vector<Vec3> history;             // ξ_s of the pair, m (zero when not in contact)

  // Per-particle index (CSR): the pairs of particle p are entry[start[p] .. start[p+1]),
  // in increasing pair order (an entry is the pair index k). Pairs with p == j (i < p) come
  // first, up to middle[p]; from there on p == i.
  std::vector<std::int32_t> start, middle, entry;

  // Implicit dashpot (integrator.scheme: implicit_dashpot) only, written by the pair kernel:
  // c of each touching pair (0 otherwise) and its n̂, at x(t+dt).
  std::vector<double> dashpot_coefficient;
  std::vector<Vec3> contact_normal;

  std::vector<Vec3> reference_position;  // positions at the build (displacement check)
  double reach_m = 0.0;
  std::int64_t builds = 0;

  std::size_t size() const { return i.size(); }
};

// Wraps x, y into [0, L) (counting images), rebuilds `list` for the current positions and
// carries the history of pairs that are in both the old and the new list.
// Throws InstabilityError (stability.hpp) if a position is not finite.
void rebuild_pair_list(PairList& list, Particles& particles, double box_length_m, double reach_m);

}  // namespace packsim

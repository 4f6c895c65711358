// Contact history: the tangential spring ξ_s of each contact, keyed by its (i, j) pair.
//
// Particle pairs: ξ_s is stored beside the pair in the Verlet list (PairList::history). It is
// created at first touch (it starts at zero and the first contact step adds v_t dt), erased
// (set to zero) in the step the overlap becomes ≤ 0, and carried to the new list at every
// rebuild by matching (i, j) keys. Both lists are sorted, so the match is a linear merge; no
// hash map, and nothing in the step loop. The periodic wrap renames no particle, so a pair
// that crosses the boundary keeps its key and its ξ_s (a vector, independent of the image).
// Floor contacts: one ξ_s per particle (Simulation::floor_history_), same life cycle.
#pragma once
#include <cstdint>
#include <vector>

#include "forces/contact_geometry.hpp"

namespace packsim {

// new_history[k] = old_history of the pair with the same (i, j), or zero.
inline void carry_history(const std::vector<std::int32_t>& old_i, const std::vector<std::int32_t>& old_j,
                          const std::vector<Vec3>& old_history,
                          const std::vector<std::int32_t>& new_i, const std::vector<std::int32_t>& new_j,
                          std::vector<Vec3>& new_history) {
  new_history.assign(new_i.size(), Vec3::Zero());
  std::size_t a = 0;
  for (std::size_t b = 0; b < new_i.size(); ++b) {
    while (a < old_i.size() && (old_i[a] < new_i[b] || (old_i[a] == new_i[b] && old_j[a] < new_j[b]))) ++a;
    if (a < old_i.size() && old_i[a] == new_i[b] && old_j[a] == new_j[b]) new_history[b] = old_history[a];
  }
}

}  // namespace packsim

// Validation of a state read back from a checkpoint: the numbers a run would continue from.
//
// The checksum (file_integrity.hpp) finds damage after the write; this finds states no run
// could have reached (a file edited and resealed, or written by a faulty build): every value
// finite, radius, mass, 1/m and 1/I as Particles::add makes them from the radius and the
// scene's density (bit for bit), centres in the box (laterally within one box length of it,
// not below the floor by more than a radius), each within skin/2 of its position at the last
// list build (else the list would have been rebuilt), ξ_s, the floor's ξ_s and the records
// finite, time series times in [0, t], energies and speeds >= 0.
#pragma once
#include "scene.hpp"
#include "simulation.hpp"

namespace packsim {

// Throws std::runtime_error naming the dataset and the particle (or row) that is wrong.
void check_restored_state(const Simulation& sim, const Scene& scene);

}  // namespace packsim

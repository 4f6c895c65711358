// Validation of a state read back from a checkpoint: the numbers a run would continue from.
//
// The checksum (file_integrity.hpp) finds damage after the write; this finds states no run
// could have reached (a file edited and resealed, or written by a faulty build): every value
// finite; the radii those of the scene's initial state (regenerated from its seed, bit for
// bit: a size sampled from the seed is checked as a fixed one), mass, 1/m and 1/I as
// Particles::add makes them from the radius and the scene's density (bit for bit); centres
// in the box (laterally within one box length of it, not below the floor by more than a
// radius), no higher than the run's energy can lift them (its kinetic and potential energy
// at most the energy guard's 1.5 × bound; without a floor, no lower than a fall from the
// column), each within skin/2 of its position at the last list build (else the list would
// have been rebuilt); the near pairs' shifts −L, 0 or L, the CSR index listing each pair in
// the rows of its own two particles in order; ξ_s, the floor's ξ_s and the records finite,
// time series times in [0, t], energies and speeds >= 0, the snapshots' radii the scene's.
#pragma once
#include "scene/scene.hpp"
#include "run/simulation.hpp"

namespace packsim {

// Throws std::runtime_error naming the dataset and the particle (or row) that is wrong.
void check_restored_state(const Simulation& sim, const Scene& scene);

}  // namespace packsim

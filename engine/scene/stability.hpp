// Numerical-instability error (packsim exits with status 3) and the diagnosis its message
// gives: the true cause of an overlap beyond the guard or a non-finite state, and its remedy.
#pragma once
#include <stdexcept>
#include <string>

#include "scene/scene.hpp"

namespace packsim {

class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The deepest overlap the scene's physics implies, whatever the step: an impact (the fall
// over the initial column, the van der Waals well and initial.random_speed_m_s) or a static
// load (van der Waals at h_min plus the bed's weight on its lowest sphere), on a pair or a
// floor contact, by the scene's normal law. `fraction` is δ/R; `cause` says which, with
// its numbers.
struct PhysicalOverlap {
  double fraction = 0.0;
  std::string cause;
};
PhysicalOverlap physical_overlap(const Scene& resolved_scene);

// The cause of a stop and what would help: a normal force switched off; overlapping initial
// positions (`first_step`); an overlap the physics itself implies near or beyond
// time_step.max_overlap_fraction (a soft material leaving Hertz's small-strain validity: no
// step helps; a stiffer material, a gentler start or another law does); else the step, with
// the limit that set it.
std::string instability_remedy(const Scene& resolved_scene, bool first_step);

}  // namespace packsim

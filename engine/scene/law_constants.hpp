// The normal laws' constants of a scene (forces/normal_law.hpp): what the kernels and the
// time-step limits evaluate the scene's normal law with, filled in one place.
#pragma once
#include "forces/dmt_normal.hpp"
#include "forces/normal_law.hpp"
#include "scene/scene.hpp"

namespace packsim {

inline NormalConstants normal_constants(const Scene& s) {
  const Material& m = s.material;
  return {m.contact_modulus_pa(), m.normal_damping_s, s.linear_normal_stiffness_n_m, s.linear_normal_damping_n_s_m,
          dmt_pull_off_per_radius(m.hamaker_j, m.min_separation_m)};
}

}  // namespace packsim

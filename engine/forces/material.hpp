// Material constants of the paper's Table I and the derived contact modulus E.
#pragma once

namespace packsim {

struct Material {
  double density_kg_m3 = 2500.0;      // ρ
  double youngs_modulus_pa = 1.0e7;   // Y
  double poisson_ratio = 0.29;        // σ
  double sliding_friction = 0.3;      // μ
  double rolling_friction = 0.002;    // μ_r (torque arm μ_r R_i)
  double normal_damping_s = 2.0e-5;   // γ_n
  double hamaker_j = 6.5e-20;         // H_a
  double min_separation_m = 1.0e-9;   // h_min

  // E = Y/(1 − σ²), the modulus of Eq. 5 (the paper's definition, not the usual E*).
  double contact_modulus_pa() const {
    return youngs_modulus_pa / (1.0 - poisson_ratio * poisson_ratio);
  }
};

}  // namespace packsim

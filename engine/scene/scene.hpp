// Scene definition: every key of a scene YAML as a plain struct, its parser and validator.
//
// scene.cpp is the only file that includes yaml-cpp. Every key is optional and takes the
// default written here (the paper's Table I scene, scenes/paper.yaml); unknown keys, wrong
// types and out-of-range values are errors naming the full key path. Keys whose value may be
// `auto` are std::optional: empty until resolve_scene() (resolve.cpp) fills them in.
#pragma once
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "forces/friction_load.hpp"
#include "forces/material.hpp"
#include "forces/normal_law.hpp"  // NormalLaw

namespace packsim {

// Bad input: the message names the key path (or the file). packsim exits with status 2.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which force laws act between two particles, or between a particle and the floor.
struct ForceSwitches {
  bool normal = true;         // Hertz + dashpot, Eq. 5
  bool tangential = true;     // partial-slip spring, Eq. 6
  bool rolling = true;        // rolling friction, Eq. 7
  bool van_der_waals = true;  // Eq. 8
};

// forces.tangential_law: Eq. 6 (partial slip) or a linear spring capped at μ|F_n|.
enum class TangentialLaw { partial_slip, linear_spring };

// particles.size_distribution: every particle of diameter d, a truncated lognormal of median
// d, or a list of diameters (in d) with their number fractions (size_distribution.hpp).
enum class SizeDistribution { monosized, lognormal, discrete };

// integrator.scheme: explicit (the paper's) | implicit_dashpot (dashpot_implicit.hpp).
enum class IntegratorScheme { explicit_dashpot, implicit_dashpot };
// integrator.contact_velocity: the velocity the dashpot sees (integrator.hpp).
enum class ContactVelocity { predicted, half_step, predicted_with_dashpot };
// integrator.dashpot_solver (implicit_dashpot only).
enum class DashpotSolver { gauss_seidel, conjugate_gradient };

struct Scene {
  Material material;                   // material.* (Table I)
  double diameter_m = 1.0e-3;          // particles.diameter_m, d (the lognormal's median, the
                                       // unit of the discrete list; the d of every *_diameters key)
  std::int64_t count = 1024;           // particles.count, N
  SizeDistribution size_distribution = SizeDistribution::monosized;  // particles.size_distribution
  double lognormal_geometric_std = 1.5;      // particles.lognormal.geometric_std, σ_g = exp(std of ln D)
  double lognormal_truncation_std = 2.0;     // particles.lognormal.truncation_std: |ln(D/d)| ≤ t ln σ_g
  std::vector<double> discrete_diameter_ratios{1.0};  // particles.discrete.diameter_ratios, D_k/d
  std::vector<double> discrete_number_fractions{1.0}; // particles.discrete.number_fractions, f_k
  double width_diameters = 10.0;       // box.width_diameters: L = width * d
  bool floor = true;                   // box.floor: flat floor at z = 0
  double initial_porosity = 0.94;      // initial.porosity
  double initial_random_speed_m_s = 0.0;  // initial.random_speed_m_s: each particle starts at
                                          // this speed in a random direction (0: at rest)
  bool gravity = true;                 // forces.gravity
  double gravity_m_s2 = 9.81;          // forces.gravity_m_s2, g (also the scale of the end criterion)
  ForceSwitches particle;              // forces.particle.*
  ForceSwitches floor_forces;          // forces.floor.*
  bool dashpot_clip = false;           // forces.dashpot_tension: allow (false) | clip (true)
  FrictionLoad friction_load = FrictionLoad::eq5;  // forces.friction_load: the |F_n| of Eqs. 6–7
  TangentialLaw tangential_law = TangentialLaw::partial_slip;  // forces.tangential_law
  NormalLaw normal_law = NormalLaw::hertz;                     // forces.normal_law
  double linear_normal_stiffness_n_m = 1.0e3;   // forces.linear_normal.stiffness_n_m, k_n (linear only)
  double linear_normal_damping_n_s_m = 0.0;     // forces.linear_normal.damping_n_s_m, c_n (linear only)
  std::optional<double> vdw_cutoff_gap_m;     // van_der_waals.cutoff_gap_m (auto: empty)
  double vdw_cutoff_force_tolerance = 1.0e-3; // van_der_waals.cutoff_force_tolerance
  std::int64_t vdw_far_interval_steps = 1;    // van_der_waals.far_update_interval_steps: far
                                              // pairs' Eq. 8 re-evaluated every this many
                                              // steps and held between (1: every step, exact)
  std::optional<double> time_step_s;          // time_step.value_s (auto: empty)
  double safety_factor = 0.05;                // time_step.safety_factor
  double max_overlap_fraction = 0.3;          // time_step.max_overlap_fraction (guard)
  IntegratorScheme scheme = IntegratorScheme::explicit_dashpot;  // integrator.scheme
  ContactVelocity contact_velocity = ContactVelocity::predicted;  // integrator.contact_velocity
  DashpotSolver dashpot_solver = DashpotSolver::gauss_seidel;     // integrator.dashpot_solver
  double dashpot_tolerance = 1e-6;            // integrator.dashpot_tolerance: implicit dashpot
                                              // sweeps stop below this × the first correction
  bool dashpot_warm_start = true;             // integrator.dashpot_warm_start: conjugate
                                              // gradients start from the last impulses
  double skin_diameters = 0.1;                // neighbour.skin_diameters
  std::optional<double> window_s;             // end.window_s (auto: empty)
  double window_sqrt_d_over_g = 5.0;          // end.window_sqrt_d_over_g: the auto window, in √(d/g)
  double displacement_tolerance_diameters = 1.0e-3;  // end.displacement_tolerance_diameters
  double speed_tolerance = 1.0e-3;            // end.speed_tolerance (times sqrt(g d))
  double max_time_s = 5.0;                    // end.max_time_s
  std::vector<double> snapshot_times_s;       // output.snapshot_times_s
  std::optional<double> timeseries_interval_s;  // output.timeseries_interval_s (auto: empty)
  std::uint64_t seed = 1;                     // run.seed
  int threads = 1;                            // run.threads
  double progress_interval_wall_s = 10.0;     // run.progress_interval_wall_s
  double checkpoint_interval_wall_s = 300.0;  // run.checkpoint_interval_wall_s (0: none periodic)
  bool allow_huge = false;                    // run.allow_huge: skip the resource guard

  std::string given_yaml;  // the scene text as read (plus the --set overrides as comments)
};

// One "--set key.path=value" override, already split at the first '='.
using Override = std::pair<std::string, std::string>;

// Splits "key.path=value"; throws SceneError naming the argument when there is no '='.
Override parse_override(const std::string& argument);

// Parses a scene from YAML text (`source` names it in messages) with overrides applied on
// top. Throws SceneError with the full key path on any bad key or value.
Scene parse_scene(const std::string& yaml_text, const std::vector<Override>& overrides = {},
                  const std::string& source = "scene");
Scene load_scene(const std::string& path, const std::vector<Override>& overrides = {});

// The scene as YAML text, every key; autos as resolved (or "auto" where still empty).
std::string scene_to_yaml(const Scene& scene);

// Shortest decimal text that reads back as the same double.
std::string format_double(double value);

// One key of the scene as `packsim keys` and engine/README.md's key table show it, from the
// table the parser reads with: its path, unit ("" for none), default (as YAML), the values
// it takes, and its meaning.
struct SceneKey {
  std::string path, unit, default_value, values, doc;
};
std::vector<SceneKey> scene_keys();

}  // namespace packsim

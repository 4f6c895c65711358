// One DEM run: state, step loop (stages of integrator.hpp), guards, end criterion, records.
//
//   step():  first_half ─▶ [rebuild if max displacement > skin/2] ─▶ pair kernel ─▶
//            sum kernel (floor + gravity + CSR sum) ─▶ second_half ─▶ guards
//   run():   step() until "at rest" (end criterion, engine/README.md) or end.max_time_s,
//            sampling the time series, snapshots and progress on the way.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "integrate/dashpot_implicit.hpp"
#include "integrate/integrator.hpp"
#include "kernels/interactions.hpp"
#include "neighbour/neighbour_list.hpp"
#include "core/particles.hpp"
#include "scene/scene.hpp"

namespace packsim {

struct TimeseriesSample {
  double time_s;
  double kinetic_energy_j;  // translational + rotational, whole system
  double max_speed_m_s;
  std::int64_t contacts;    // pairs and floor contacts with overlap > 0
};

struct Snapshot {
  double time_s;
  std::vector<Vec3> position;
  std::vector<double> radius;
};

// What run() keeps between steps besides the physical state (saved in checkpoints, so
// that a resumed run continues the same end-criterion window and records).
struct RunLoopState {
  bool started = false;            // run() has taken its first sample
  std::int64_t first_step = 0;     // steps_ when run() started (end.max_time_s counts from it)
  std::vector<Vec3> window_start;  // unwrapped positions at the current window's start
  double disp_ratio = 0.0, last_disp = 0.0;  // last window's displacement / tolerance, and in m
  std::size_t next_snap = 0;       // next output.snapshot_times_s index
  double wall_s = 0.0;             // wall time of the run so far, s (set before at_boundary)
  // implicit_dashpot only: the most Gauss–Seidel sweeps one application needed, and how
  // many applications stopped at the cap (dashpot_implicit.hpp) without converging, and the
  // sweeps of all applications (two per step).
  std::int64_t dashpot_max_sweeps = 0, dashpot_capped = 0, dashpot_sweeps = 0;
};

struct ProgressInfo {
  double time_s, max_time_s, wall_s;
  std::int64_t steps;
  double steps_per_s, particle_steps_per_s, kinetic_energy_j;
  double displacement_ratio;  // last window's max displacement / tolerance (< 1 needed)
  double speed_ratio;         // current max speed / tolerance (< 1 needed)
  double eta_s;               // wall time left to end.max_time_s at the current rate (upper bound)
  double min_eta_s;           // wall time left to earliest_rest_time_s at that rate (0 once past)
};

struct RunSummary {
  std::string stop_reason;  // settled | max_time
  std::int64_t steps = 0;
  double simulated_time_s = 0.0, wall_time_s = 0.0;  // wall: the whole run() (all segments)
  double particle_steps_per_s = 0.0;  // over the step loop (the closing rebuild not counted)
  // Processor time of this process over the same step loop, s (this segment only): beside
  // other work on the same cores the wall time also counts the time the run waited.
  double loop_cpu_s = 0.0;
  double final_kinetic_energy_per_particle_mgd = 0.0;  // KE / (N m g d) at the end
  double last_window_displacement_d = 0.0;             // max displacement over the last window, d
  double final_speed_ratio = 0.0;                      // max speed / √(g d) at the end
  std::int64_t list_builds = 0;
  std::int64_t dashpot_max_sweeps = 0, dashpot_capped = 0;  // see RunLoopState
  double dashpot_mean_sweeps = 0.0;  // per application (0 in the explicit scheme)
};

struct ContactRecord {
  std::int64_t i, j;  // j = −1: the floor
  Vec3 normal_force, tangential_force;  // on i from j, N
};

// Forces of the current state, per contact and per particle (output time only).
struct Diagnostics {
  std::vector<ContactRecord> contacts;
  std::vector<double> vdw_net, vdw_sum, contact_net, contact_sum;  // N, per particle
};

class Simulation {
 public:
  // `scene` must be resolved (resolve_scene); `particles` is the initial state.
  Simulation(const Scene& scene, Particles particles);

  void step();     // one velocity Verlet step; throws InstabilityError
  void rebuild();  // wrap positions and rebuild the pair list now (history carried)
  // `at_boundary` is called after every step that does not end the run, once the step's
  // records are taken (a consistent state: checkpoints are written there). It may throw to
  // stop the run. A run restored from a checkpoint continues where it stopped.
  RunSummary run(const std::function<void(const ProgressInfo&)>& progress = {},
                 const std::function<void(const Simulation&)>& at_boundary = {});

  double time_s() const { return static_cast<double>(steps_) * dt_; }
  std::int64_t steps() const { return steps_; }
  // The energy guard's bound at the start, J (simulation.cpp: initial kinetic and potential
  // energy plus van der Waals wells).
  double energy_bound_j() const { return energy_bound_j_; }
  double time_step_s() const { return dt_; }
  int threads() const { return threads_; }
  Particles& particles() {  // (a caller may change the state: the next step then predicts afresh)
    next_.valid = false;
    return p_;
  }
  const Particles& particles() const { return p_; }
  const PairList& pairs() const { return list_; }
  // v*, the velocity the contacts of the last force evaluation saw (integrator.hpp), m/s.
  const std::vector<Vec3>& contact_velocity() const { return v_pred_; }
  const Vec3* pair_history(std::int32_t i, std::int32_t j) const;  // nullptr if not a near pair
  bool pair_listed(std::int32_t i, std::int32_t j) const;          // near or far
  const Vec3& floor_history(std::int32_t i) const { return floor_history_[i]; }
  const ForceStats& last_stats() const { return stats_; }
  // Steps taken as one pass over the particles (the step wave, step()). Which steps may be:
  // automatic, those of one thread in the explicit scheme from kStepWaveMinParticles on
  // (below, a step's arrays stay in the caches between its stages, and the wave's prediction
  // costs more than it saves); always, at any N (the tests); never. The same bits in each.
  enum class StepWave { automatic, always, never };
  static constexpr std::size_t kStepWaveMinParticles = 32768;
  std::int64_t wave_steps() const { return wave_steps_; }
  void set_step_wave(StepWave mode) {
    step_wave_ = mode;
    next_.valid = false;
  }

  double kinetic_energy_j() const;
  double max_speed_m_s() const;
  Vec3 unwrapped_position(std::size_t i) const;
  Diagnostics diagnostics() const;
  std::uint64_t state_hash() const;  // FNV-1a 64 of position, velocity, angular velocity bytes

  const std::vector<TimeseriesSample>& timeseries() const { return timeseries_; }
  const std::vector<Snapshot>& snapshots() const { return snapshots_; }
  const Scene& scene() const { return scene_; }

  // The state a resumed run needs (checkpoint.hpp lists it), written into and read from an
  // open HDF5 file (`file`: its hid_t): this class's own members in simulation_state.cpp,
  // each part's by its own state functions (state_hdf5.hpp). load_state throws
  // std::runtime_error naming the dataset; it checks shapes and indices, not physics
  // (check_restored_state does).
  void save_state(std::int64_t file) const;
  static Simulation load_state(std::int64_t file, const Scene& scene);

 private:
  void evaluate_forces(double dt_history);
  ForceInputs force_inputs(double dt_history);
  bool wave_allowed() const;   // by the mode, the threads, the scheme and N
  bool wave_possible() const;  // this step may be the step wave (next_ says so)
  void wave_step();
  void second_half_and_predict();
  class Wave;
  void sample();
  void note_dashpot_sweeps();  // loop_.dashpot_max_sweeps, dashpot_capped after an apply()
  void check_energy(double ke) const;

  Scene scene_;
  Particles p_;
  PairList list_;
  std::vector<Vec3> floor_history_;
  PairResults pair_results_;
  // Σ Eq. 8 over each particle's far pairs, N: re-evaluated every
  // van_der_waals.far_update_interval_steps steps and after every list build, held between.
  std::vector<Vec3> far_force_;
  bool far_due_ = true;  // the list was rebuilt since far_force_ was evaluated
  std::vector<Vec3> v_pred_, w_pred_;
  Laws laws_;
  bool implicit_dashpot_ = false;  // integrator.scheme: implicit_dashpot
  ImplicitDashpot dashpot_;
  bool predict_with_dashpot_ = false;    // integrator.contact_velocity: predicted_with_dashpot
  std::vector<Vec3> v_before_dashpot_;  // its scratch: v(t+dt/2) before the first impulses
  std::int64_t force_evaluations_ = 0;  // numbers evaluate_forces' results for dashpot_.apply's reuse
  unsigned pair_flags_ = 0, floor_flags_ = 0;
  PairKernel pair_kernel_ = nullptr;
  SumKernel sum_kernel_ = nullptr;
  PairWave pair_wave_ = nullptr;
  SumRangeKernel sum_range_kernel_ = nullptr;
  // What the next step's stage 1 will find (integrator.hpp), from the last stage 3; valid
  // only right after a step that computed it (one thread, explicit scheme).
  struct {
    NextDrift drift;
    bool valid = false;
  } next_;
  StepWave step_wave_ = StepWave::automatic;
  std::int64_t wave_steps_ = 0;
  Vec3 gravity_ = Vec3::Zero();
  double dt_ = 0.0, box_ = 0.0, reach_ = 0.0, skin_ = 0.0, prediction_ = 1.0;
  double energy_bound_j_ = 0.0;
  int threads_ = 1;
  std::int64_t steps_ = 0;
  ForceStats stats_;
  std::vector<TimeseriesSample> timeseries_;
  std::vector<Snapshot> snapshots_;
  RunLoopState loop_;
};

// The FNV-1a 64-bit hash as 16 hex digits.
std::string hash_hex(std::uint64_t hash);

}  // namespace packsim

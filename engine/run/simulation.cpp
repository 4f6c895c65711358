// The run loop, guards and end criterion (see simulation.hpp).
#include "run/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <stdexcept>

#include "integrate/dashpot_implicit.hpp"
#include "scene/initial_state.hpp"
#include "integrate/integrator.hpp"
#include "scene/resolve.hpp"
#include "scene/stability.hpp"

namespace packsim {
namespace {

// The likely cause of an overlap beyond the guard or a non-finite position, and its remedy
// (stability.hpp). `first_step`: the state before it was the initial one.
std::string remedy(const Scene& s, bool first_step) { return instability_remedy(s, first_step); }

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// Processor time of the whole process, s (all its threads).
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

std::string hash_hex(std::uint64_t h) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

Simulation::Simulation(const Scene& scene, Particles particles) : scene_(scene), p_(std::move(particles)) {
  if (!scene_.time_step_s || !scene_.window_s || !scene_.timeseries_interval_s || !scene_.vdw_cutoff_gap_m)
    throw SceneError("scene: internal: Simulation needs a resolved scene (resolve_scene)");
  dt_ = *scene_.time_step_s;
  box_ = scene_.width_diameters * scene_.diameter_m;
  reach_ = neighbour_reach_m(scene_);
  skin_ = scene_.skin_diameters * scene_.diameter_m;
  prediction_ = scene_.contact_velocity == ContactVelocity::half_step ? 0.0 : 1.0;
  predict_with_dashpot_ = scene_.contact_velocity == ContactVelocity::predicted_with_dashpot &&
                          scene_.scheme == IntegratorScheme::implicit_dashpot;
  threads_ = scene_.threads;
  gravity_ = scene_.gravity ? Vec3(0.0, 0.0, -scene_.gravity_m_s2) : Vec3::Zero();
  laws_ = make_laws(scene_);
  implicit_dashpot_ = scene_.scheme == IntegratorScheme::implicit_dashpot;
  pair_flags_ = law_flags(scene_.particle, scene_.dashpot_clip, true, implicit_dashpot_);
  floor_flags_ = law_flags(scene_.floor_forces, scene_.dashpot_clip, scene_.floor, implicit_dashpot_);
  dashpot_ = ImplicitDashpot{laws_.hertz(), scene_.particle.normal, scene_.floor && scene_.floor_forces.normal};
  dashpot_.tolerance = scene_.dashpot_tolerance;
  dashpot_.warm_start = scene_.dashpot_warm_start;
  dashpot_.solver = scene_.dashpot_solver == DashpotSolver::conjugate_gradient ? ImplicitDashpot::Solver::kConjugateGradient
                                                                   : ImplicitDashpot::Solver::kGaussSeidel;
  pair_kernel_ = pair_kernel(pair_flags_);
  sum_kernel_ = sum_kernel(floor_flags_);
  pair_wave_ = pair_wave(pair_flags_);
  sum_range_kernel_ = sum_range_kernel(floor_flags_);
  const std::size_t n = p_.size();
  floor_history_.assign(n, Vec3::Zero());
  v_pred_.assign(n, Vec3::Zero());
  w_pred_.assign(n, Vec3::Zero());

  // Energy guard: the kinetic energy can never exceed what gravity and van der Waals can
  // supply: the initial kinetic and potential energy (above z = R) plus a well depth
  // H_a R/(6 h_min) (the floor's, the deepest) for up to 7 contacts per particle (6 pair
  // contacts per particle at 12 neighbours, plus the floor).
  double bound = kinetic_energy_j();
  double well = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (scene_.gravity) bound += p_.mass[i] * scene_.gravity_m_s2 * std::max(0.0, p_.position[i].z() - p_.radius[i]);
    well = std::max(well, scene_.material.hamaker_j * p_.radius[i] / (6.0 * scene_.material.min_separation_m));
  }
  if (scene_.particle.van_der_waals || scene_.floor_forces.van_der_waals) bound += 7.0 * static_cast<double>(n) * well;
  energy_bound_j_ = bound;

  rebuild();
  evaluate_forces(0.0);  // F(0): no history increment (nothing has moved yet)
}

void Simulation::rebuild() {
  next_.valid = false;  // a new reference
  rebuild_pair_list(list_, p_, box_, reach_, skin_, (pair_flags_ & kVanDerWaals) != 0u);
  far_due_ = true;  // a pair may have moved between the near and far lists: never count it twice
}

const Vec3* Simulation::pair_history(std::int32_t i, std::int32_t j) const {
  if (i > j) std::swap(i, j);
  for (std::int32_t q = list_.start[i]; q < list_.start[i + 1]; ++q) {
    const std::int32_t k = list_.entry[q];
    if (list_.i[k] == i && list_.j[k] == j) return &list_.history[k];
  }
  return nullptr;
}

bool Simulation::pair_listed(std::int32_t i, std::int32_t j) const {
  if (pair_history(i, j) != nullptr) return true;
  const auto first = list_.far_j.begin() + list_.far_start[i], last = list_.far_j.begin() + list_.far_start[i + 1];
  return std::binary_search(first, last, j);  // sorted by index
}

ForceInputs Simulation::force_inputs(double dt_history) {
  const bool at_start = dt_history == 0.0;
  return ForceInputs{&p_, at_start ? p_.velocity.data() : v_pred_.data(),
                     at_start ? p_.angular_velocity.data() : w_pred_.data(), gravity_, dt_history,
                     (pair_flags_ & kVanDerWaals) == 0u || laws_.vdw.cutoff_gap_m < skin_};
}

void Simulation::evaluate_forces(double dt_history) {
  ++force_evaluations_;
  const ForceInputs in = force_inputs(dt_history);
  stats_ = ForceStats{};
  pair_kernel_(laws_, in, list_, pair_results_, stats_, threads_);
  sum_kernel_(laws_, in, list_, pair_results_, floor_history_, p_, stats_, threads_);
  if ((pair_flags_ & kVanDerWaals) == 0u) return;
  // Far pairs (gap > skin at the build, so never touching) vary slowly: with an interval k > 1
  // their sum is re-evaluated on steps that are multiples of k and after a list build, and
  // held between (a zeroth-order multiple-time-step split: an O(k dt v / h) force error,
  // priced at 1 µm by bench/reference_1um.sh, docs/workflow.md). k = 1 is the exact,
  // every-step sum.
  if (far_due_ || steps_ % scene_.vdw_far_interval_steps == 0) {
    far_van_der_waals(laws_.vdw, list_, p_, threads_, far_force_);
    far_due_ = false;
  }
  Vec3* force = p_.force.data();
  const Vec3* far = far_force_.data();
  for (std::size_t a = 0; a < p_.size(); ++a) force[a] += far[a];
}

// The step wave's stages over ranges of particles (interactions.hpp): stage 1, and behind
// the pairs the sum kernel's floor and gravity, the held far forces and stage 3.
class Simulation::Wave final : public WaveStages {
 public:
  Wave(Simulation& s, const ForceInputs& in) : s_(s), in_(in) {}
  void drift(std::int64_t lo, std::int64_t hi) override {
    const FirstHalfResult r = first_half_range(s_.p_, s_.list_.reference_position.data(), s_.dt_, s_.prediction_,
                                               s_.v_pred_.data(), s_.w_pred_.data(), lo, hi);
    max_displacement2 = std::max(max_displacement2, r.max_displacement2);
    finite = finite && r.finite;
  }
  void finish(std::int64_t lo, std::int64_t hi) override {
    s_.sum_range_kernel_(s_.laws_, in_, s_.pair_results_, s_.floor_history_, s_.p_, s_.stats_, lo, hi);
    if ((s_.pair_flags_ & kVanDerWaals) != 0u) {
      Vec3* force = s_.p_.force.data();
      const Vec3* far = s_.far_force_.data();
      for (std::int64_t a = lo; a < hi; ++a) force[a] += far[a];
    }
    const ClosePairs& close = s_.pair_results_.close;
    packsim::second_half_and_predict(s_.p_, s_.dt_, s_.list_.reference_position.data(),
                            close.reference.size() == 3 * s_.p_.size() ? close.reference.data() : nullptr, lo, hi,
                            s_.next_.drift);
  }
  double max_displacement2 = 0.0;
  bool finite = true;

 private:
  Simulation& s_;
  const ForceInputs& in_;
};

bool Simulation::wave_allowed() const {
  if (step_wave_ == StepWave::never || threads_ != 1 || implicit_dashpot_) return false;
  return step_wave_ == StepWave::always || p_.size() >= kStepWaveMinParticles;
}

bool Simulation::wave_possible() const {
  if (!next_.valid || !wave_allowed()) return false;
  const NextDrift& d = next_.drift;
  if (!d.finite || 4.0 * d.max_displacement2 > skin_ * skin_) return false;  // stage 1 would build a list
  // Far pairs due in this step read every position: the stages before them must be complete.
  if ((pair_flags_ & kVanDerWaals) != 0u && (far_due_ || (steps_ + 1) % scene_.vdw_far_interval_steps == 0))
    return false;
  const bool range_first = (pair_flags_ & kVanDerWaals) == 0u || laws_.vdw.cutoff_gap_m < skin_;
  return !range_first || close_pairs_will_hold(pair_results_.close, list_, static_cast<std::int64_t>(p_.size()),
                                               d.close_lanes);
}

void Simulation::second_half_and_predict() {
  next_.drift = NextDrift{};
  const ClosePairs& close = pair_results_.close;
  packsim::second_half_and_predict(p_, dt_, list_.reference_position.data(),
                                   close.reference.size() == 3 * p_.size() ? close.reference.data() : nullptr, 0,
                                   static_cast<std::int64_t>(p_.size()), next_.drift);
  next_.valid = true;
}

void Simulation::wave_step() {
  ++steps_;
  ++force_evaluations_;
  const ForceInputs in = force_inputs(dt_);
  stats_ = ForceStats{};
  next_.valid = false;
  const NextDrift predicted = next_.drift;
  next_.drift = NextDrift{};
  Wave wave(*this, in);
  pair_wave_(laws_, in, list_, pair_results_, stats_, wave);
  // Stage 1 found what the step before predicted (the same operations): no list was due.
  if (!wave.finite || wave.max_displacement2 != predicted.max_displacement2)
    throw std::logic_error("internal: the step wave's drift differs from its prediction");
  next_.valid = true;
  ++wave_steps_;
  if (stats_.max_overlap_fraction > scene_.max_overlap_fraction)
    throw InstabilityError("an overlap reached " + num(stats_.max_overlap_fraction) +
                           " R at t = " + num(time_s()) + " s (time_step.max_overlap_fraction = " +
                           num(scene_.max_overlap_fraction) + "): " + remedy(scene_, steps_ == 1));
}

void Simulation::step() {
  if (wave_possible()) {
    wave_step();
    return;
  }
  next_.valid = false;
  // Implicit dashpot: half of it after each half kick, so that the velocity of the drift is
  // damped too (overdamped contacts then creep at the force-balance speed f/c; a full-step
  // impulse after the second kick alone lets the undamped half kick drive the drift).
  FirstHalfResult drift;
  if (implicit_dashpot_) {
    kick_half(p_, dt_, threads_);
    if (predict_with_dashpot_) v_before_dashpot_.assign(p_.velocity.begin(), p_.velocity.end());
    dashpot_.apply(list_, p_, 0.5 * dt_, force_evaluations_);
    note_dashpot_sweeps();
    drift = drift_and_predict(p_, list_.reference_position.data(), dt_, prediction_, v_pred_.data(),
                              w_pred_.data(), threads_);
    // v* = v(t+dt/2) + (v(t+dt/2) − v(t)): the whole change of the first half step, the
    // dashpot's impulses with the kick, as the explicit scheme's a(t) includes its dashpot.
    if (predict_with_dashpot_)
      for (std::size_t a = 0; a < p_.size(); ++a) v_pred_[a] += p_.velocity[a] - v_before_dashpot_[a];
  } else {
    drift = first_half(p_, list_.reference_position.data(), dt_, prediction_, v_pred_.data(), w_pred_.data(),
                       threads_);
  }
  ++steps_;
  if (!drift.finite)
    throw InstabilityError("non-finite position at t = " + num(time_s()) + " s: " + remedy(scene_, steps_ == 1));
  if (4.0 * drift.max_displacement2 > skin_ * skin_) rebuild();
  evaluate_forces(dt_);
  if (wave_allowed())
    second_half_and_predict();  // stage 3, and whether the next step may be the step wave
  else
    second_half(p_, dt_, threads_);
  if (implicit_dashpot_) {
    dashpot_.apply(list_, p_, 0.5 * dt_, force_evaluations_);
    note_dashpot_sweeps();
  }
  if (stats_.max_overlap_fraction > scene_.max_overlap_fraction)
    throw InstabilityError("an overlap reached " + num(stats_.max_overlap_fraction) +
                           " R at t = " + num(time_s()) + " s (time_step.max_overlap_fraction = " +
                           num(scene_.max_overlap_fraction) + "): " + remedy(scene_, steps_ == 1));
}

void Simulation::note_dashpot_sweeps() {
  const std::int64_t used = dashpot_.last_sweeps;
  loop_.dashpot_max_sweeps = std::max(loop_.dashpot_max_sweeps, used);
  if (!dashpot_.last_converged) ++loop_.dashpot_capped;
  loop_.dashpot_sweeps += used;
}

double Simulation::kinetic_energy_j() const {
  double e = 0.0;  // serial, index order: the same bits for any thread count
  for (std::size_t i = 0; i < p_.size(); ++i)
    e += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm() +
         0.5 / p_.inv_inertia[i] * p_.angular_velocity[i].squaredNorm();
  return e;
}

double Simulation::max_speed_m_s() const {
  double m = 0.0;
  for (const Vec3& v : p_.velocity) m = std::max(m, v.squaredNorm());
  return std::sqrt(m);
}

Vec3 Simulation::unwrapped_position(std::size_t i) const {
  return p_.position[i] + Vec3(p_.image_x[i] * box_, p_.image_y[i] * box_, 0.0);
}

void Simulation::check_energy(double ke) const {
  if (!std::isfinite(ke))
    throw InstabilityError("non-finite kinetic energy at t = " + num(time_s()) + " s: " + remedy(scene_, steps_ == 1));
  if (ke <= 1.5 * energy_bound_j_ + std::numeric_limits<double>::min()) return;
  // Without a floor nothing stops the fall at z = R: what the spheres have fallen below it
  // is energy gravity supplied too (computed only here, past the bound).
  double fallen_j = 0.0;
  if (!scene_.floor && scene_.gravity)
    for (std::size_t i = 0; i < p_.size(); ++i)
      fallen_j += p_.mass[i] * scene_.gravity_m_s2 * std::max(0.0, p_.radius[i] - p_.position[i].z());
  const double bound = energy_bound_j_ + fallen_j;
  if (ke > 1.5 * bound + std::numeric_limits<double>::min())
    throw InstabilityError("kinetic energy " + num(ke) + " J at t = " + num(time_s()) +
                           " s exceeds what gravity and van der Waals can supply (" + num(bound) + " J" +
                           (fallen_j > 0.0 ? ", the fall below the column's start included" : "") +
                           "): " + remedy(scene_, steps_ == 1));
}

void Simulation::sample() {
  const double ke = kinetic_energy_j();
  check_energy(ke);
  timeseries_.push_back({time_s(), ke, max_speed_m_s(), stats_.contacts});
}

RunSummary Simulation::run(const std::function<void(const ProgressInfo&)>& progress,
                           const std::function<void(const Simulation&)>& at_boundary) {
  using clock = std::chrono::steady_clock;
  const auto wall0 = clock::now();
  const double cpu0 = process_cpu_s();
  // The rest criterion's diameter: the smallest of the size distribution (d if monosized).
  const double d = rest_diameter_m(scene_), g = scene_.gravity_m_s2;
  const double disp_tol = scene_.displacement_tolerance_diameters * d;
  const double speed_tol = scene_.speed_tolerance * std::sqrt(g * d);
  const auto per = [this](double interval) {
    return std::max<std::int64_t>(1, std::llround(interval / dt_));
  };
  const std::int64_t sample_every = per(*scene_.timeseries_interval_s);
  const std::int64_t window_every = per(*scene_.window_s);
  if (!loop_.started) loop_.first_step = steps_;
  const std::int64_t max_steps = loop_.first_step + std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil(scene_.max_time_s / dt_ - 1e-9)));
  const double earliest_rest_s = earliest_rest_time_s(scene_);
  const auto& snap_times = scene_.snapshot_times_s;
  std::size_t& next_snap = loop_.next_snap;
  auto take_snapshots = [&] {
    while (next_snap < snap_times.size() && time_s() >= snap_times[next_snap] - 0.5 * dt_) {
      Snapshot s{time_s(), {}, p_.radius};
      s.position.reserve(p_.size());
      for (const Vec3& x : p_.position) {
        Vec3 y = x;
        y.x() -= box_ * std::floor(y.x() / box_);
        y.y() -= box_ * std::floor(y.y() / box_);
        s.position.push_back(y);
      }
      snapshots_.push_back(std::move(s));
      ++next_snap;
    }
  };

  // The loop's own state lives in loop_ so that a checkpoint carries it (checkpoint.hpp).
  std::vector<Vec3>& window_start = loop_.window_start;
  double& disp_ratio = loop_.disp_ratio;
  double& last_disp = loop_.last_disp;
  if (!loop_.started) {
    loop_.started = true;
    window_start.resize(p_.size());
    for (std::size_t i = 0; i < p_.size(); ++i) window_start[i] = unwrapped_position(i);
    disp_ratio = std::numeric_limits<double>::infinity();
    last_disp = std::numeric_limits<double>::infinity();
    next_snap = 0;
    loop_.wall_s = 0.0;
    sample();
    take_snapshots();
  }
  RunSummary out;
  out.stop_reason = "max_time";
  auto last_report = wall0;
  const std::int64_t first_step = loop_.first_step, segment_first_step = steps_;
  const double wall_base = loop_.wall_s;  // earlier parts of a resumed run

  while (true) {
    step();
    take_snapshots();
    const bool at_sample = steps_ % sample_every == 0;
    if (at_sample) sample();
    if (steps_ % window_every == 0) {
      double m2 = 0.0;
      for (std::size_t i = 0; i < p_.size(); ++i) {
        const Vec3 u = unwrapped_position(i);
        m2 = std::max(m2, (u - window_start[i]).squaredNorm());
        window_start[i] = u;
      }
      last_disp = std::sqrt(m2);
      disp_ratio = last_disp / disp_tol;
      if (last_disp < disp_tol && max_speed_m_s() < speed_tol) {
        out.stop_reason = "settled";
        if (!at_sample) sample();
        break;
      }
    }
    if (steps_ >= max_steps) {
      if (!at_sample) sample();
      break;
    }
    if (progress && (steps_ & 1023) == 0) {
      const auto now = clock::now();
      if (std::chrono::duration<double>(now - last_report).count() >= scene_.progress_interval_wall_s) {
        last_report = now;
        const double wall = std::chrono::duration<double>(now - wall0).count();
        const double rate = static_cast<double>(steps_ - segment_first_step) / wall;
        progress({time_s(), scene_.max_time_s, wall, steps_, rate, rate * static_cast<double>(p_.size()),
                  kinetic_energy_j(), disp_ratio, max_speed_m_s() / speed_tol,
                  static_cast<double>(max_steps - steps_) / rate,
                  std::max(0.0, (earliest_rest_s - time_s()) / dt_) / rate});
      }
    }
    if (at_boundary) {
      loop_.wall_s = wall_base + std::chrono::duration<double>(clock::now() - wall0).count();
      at_boundary(*this);
    }
  }
  loop_.started = false;  // a later run() starts afresh, as before checkpoints existed
  const double loop_wall = wall_base + std::chrono::duration<double>(clock::now() - wall0).count();
  out.loop_cpu_s = process_cpu_s() - cpu0;
  rebuild();  // wrap x, y into [0, L) for the output (history carried, nothing else changes)
  const double wall = wall_base + std::chrono::duration<double>(clock::now() - wall0).count();
  out.steps = steps_ - first_step;
  out.simulated_time_s = time_s();
  out.wall_time_s = wall;
  // The rate of the steps: without the closing rebuild, which at 1 µm and N = 8192 costs as
  // much as ≈ 200 steps and would bias a short benchmark.
  out.particle_steps_per_s =
      loop_wall > 0.0 ? static_cast<double>(out.steps) * static_cast<double>(p_.size()) / loop_wall : 0.0;
  const double m0 = p_.mass.empty() ? 0.0 : p_.mass[0];
  out.final_kinetic_energy_per_particle_mgd =
      p_.size() ? kinetic_energy_j() / (static_cast<double>(p_.size()) * m0 * g * d) : 0.0;
  out.last_window_displacement_d = last_disp / d;
  out.final_speed_ratio = max_speed_m_s() / std::sqrt(g * d);
  out.list_builds = list_.builds;
  out.dashpot_max_sweeps = loop_.dashpot_max_sweeps;
  out.dashpot_capped = loop_.dashpot_capped;
  if (implicit_dashpot_ && steps_ > 0)
    out.dashpot_mean_sweeps = static_cast<double>(loop_.dashpot_sweeps) / (2.0 * static_cast<double>(steps_));
  return out;
}

Diagnostics Simulation::diagnostics() const {
  const std::size_t n = p_.size();
  Diagnostics dg;
  std::vector<Vec3> vnet(n, Vec3::Zero()), cnet(n, Vec3::Zero());
  dg.vdw_sum.assign(n, 0.0);
  dg.contact_sum.assign(n, 0.0);
  const Vec3* v = p_.velocity.data();
  const Vec3* w = p_.angular_velocity.data();
  for (std::size_t k = 0; k < list_.size(); ++k) {
    const std::int32_t a = list_.i[k], b = list_.j[k];
    const ContactGeometry g = pair_geometry(p_, v, w, a, b, list_.shift_x[k], list_.shift_y[k]);
    if (g.gap_m > laws_.vdw.cutoff_gap_m && g.overlap_m <= 0.0) continue;
    Vec3 h = list_.history[k];  // a copy: diagnostics do not advance the history
    const PairForces f = pair_forces(pair_flags_, false, laws_, g, h, 0.0);
    const Vec3 fc = f.normal + f.tangential;
    vnet[a] += f.vdw;
    vnet[b] -= f.vdw;
    cnet[a] += fc;
    cnet[b] -= fc;
    dg.vdw_sum[a] += f.vdw.norm();
    dg.vdw_sum[b] += f.vdw.norm();
    dg.contact_sum[a] += fc.norm();
    dg.contact_sum[b] += fc.norm();
    if (f.contact) dg.contacts.push_back({a, b, f.normal, f.tangential});
  }
  // Far pairs (van der Waals only) are listed from both ends: each entry adds to its own particle.
  if ((pair_flags_ & kVanDerWaals) != 0u) {
    const auto shift = list_.far_shift_table();
    for (std::size_t a = 0; a < n; ++a) {
      for (std::int32_t q = list_.far_start[a]; q < list_.far_start[a + 1]; ++q) {
        const PairList::FarShift& sh = shift[list_.far_image[q]];
        const ContactGeometry g =
            pair_geometry(p_, v, w, static_cast<std::int32_t>(a), list_.far_j[q], sh.x, sh.y);
        if (g.gap_m > laws_.vdw.cutoff_gap_m) continue;
        const Vec3 f = -laws_.vdw.pair(g.radius_i_m, g.radius_j_m, g.gap_m) * g.normal;
        vnet[a] += f;
        dg.vdw_sum[a] += f.norm();
      }
    }
  }
  if (floor_flags_ != 0u) {
    for (std::size_t a = 0; a < n; ++a) {
      const ContactGeometry g = floor_geometry(p_, v, w, static_cast<std::int32_t>(a));
      if (g.gap_m > laws_.vdw.cutoff_gap_m && g.overlap_m <= 0.0) continue;
      Vec3 h = floor_history_[a];
      const PairForces f = pair_forces(floor_flags_, true, laws_, g, h, 0.0);
      const Vec3 fc = f.normal + f.tangential;
      vnet[a] += f.vdw;
      cnet[a] += fc;
      dg.vdw_sum[a] += f.vdw.norm();
      dg.contact_sum[a] += fc.norm();
      if (f.contact) dg.contacts.push_back({static_cast<std::int64_t>(a), -1, f.normal, f.tangential});
    }
  }
  dg.vdw_net.resize(n);
  dg.contact_net.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    dg.vdw_net[a] = vnet[a].norm();
    dg.contact_net[a] = cnet[a].norm();
  }
  // Contacts sorted by (i, j) with the floor (j = −1) first for each i.
  std::sort(dg.contacts.begin(), dg.contacts.end(), [](const ContactRecord& x, const ContactRecord& y) {
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });
  return dg;
}

std::uint64_t Simulation::state_hash() const {
  std::uint64_t h = 14695981039346656037ull;
  auto eat = [&h](const void* data, std::size_t bytes) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) {
      h ^= c[k];
      h *= 1099511628211ull;
    }
  };
  eat(p_.position.data(), p_.size() * sizeof(Vec3));
  eat(p_.velocity.data(), p_.size() * sizeof(Vec3));
  eat(p_.angular_velocity.data(), p_.size() * sizeof(Vec3));
  return h;
}

}  // namespace packsim

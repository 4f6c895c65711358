// Simulation's checkpoint state: its own members here, each part's through its state
// functions (state_hdf5.hpp); the layout is checkpoint.cpp's.
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>

#include "run/simulation.hpp"
#include "io/state_hdf5.hpp"

namespace packsim {

using namespace state;
static_assert(std::is_same_v<hid_t, std::int64_t>, "Simulation::save_state takes an HDF5 hid_t as std::int64_t");

void Simulation::save_state(std::int64_t file) const {
  {
    Group g(file, "particles", true);
    save_particles(g.id, p_);
  }
  {
    Group g(file, "pairs", true);
    save_pair_list(g.id, list_);
  }
  write_dataset(file, "floor_history", floor_history_);
  write_dataset(file, "far_force", far_force_);
  {
    Group g(file, "dashpot_warm", true);
    save_dashpot_warm(g.id, dashpot_);
  }
  {
    Group g(file, "run", true);
    write_attr(g.id, "steps", steps_);
    write_attr(g.id, "energy_bound_j", energy_bound_j_);
    write_attr(g.id, "max_overlap_fraction", stats_.max_overlap_fraction);
    write_attr(g.id, "contacts", stats_.contacts);
    const RunLoopState& r = loop_;
    write_attr(g.id, "started", std::int64_t{r.started ? 1 : 0});
    write_attr(g.id, "first_step", r.first_step);
    write_attr(g.id, "disp_ratio", r.disp_ratio);
    write_attr(g.id, "last_disp", r.last_disp);
    write_attr(g.id, "next_snap", static_cast<std::int64_t>(r.next_snap));
    write_attr(g.id, "wall_s", r.wall_s);
    write_attr(g.id, "dashpot_max_sweeps", r.dashpot_max_sweeps);
    write_attr(g.id, "dashpot_capped", r.dashpot_capped);
    write_attr(g.id, "dashpot_sweeps", r.dashpot_sweeps);
    write_attr(g.id, "far_due", std::int64_t{far_due_ ? 1 : 0});
    // Only a running loop's window counts (a finished run() leaves its last one behind,
    // and the next run() starts a new window): what the reader expects, N rows or none.
    write_dataset(g.id, "window_start", r.started ? r.window_start : std::vector<Vec3>{});
  }
  h5::write_timeseries(file, timeseries_);
  {
    Group g(file, "snapshots", true);
    for (std::size_t k = 0; k < snapshots_.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "%04zu", k);
      Group one(g.id, name, true);
      write_dataset(one.id, "position", snapshots_[k].position);
      write_dataset(one.id, "radius", snapshots_[k].radius);
      write_attr(one.id, "time", snapshots_[k].time_s);
    }
  }
}

Simulation Simulation::load_state(std::int64_t file, const Scene& scene) {
  hsize_t n = 0;
  Particles p;
  {
    Group g(file, "particles", false);
    n = Reader(g.id, "/particles").rows("radius");
    if (static_cast<std::int64_t>(n) != scene.count)
      fail("/particles has " + std::to_string(n) + " particles, the scene " + std::to_string(scene.count));
    p = load_particles(g.id, n);
  }
  PairList l;
  {
    Group g(file, "pairs", false);
    l = load_pair_list(g.id, n, scene.width_diameters * scene.diameter_m);  // as box_
  }
  Group gr(file, "run", false);
  const Reader run(gr.id, "/run");
  const std::int64_t steps = run.attr_int("steps");
  if (steps < 0) fail("/run@steps is negative");
  RunLoopState loop;
  loop.started = run.attr_int("started") != 0;
  loop.first_step = run.attr_int("first_step");
  loop.disp_ratio = run.attr_double("disp_ratio");
  loop.last_disp = run.attr_double("last_disp");
  const std::int64_t next_snap = run.attr_int("next_snap");
  loop.wall_s = run.attr_double("wall_s");
  loop.dashpot_max_sweeps = run.attr_int("dashpot_max_sweeps");
  loop.dashpot_capped = run.attr_int("dashpot_capped");
  loop.dashpot_sweeps = run.attr_int("dashpot_sweeps");
  loop.window_start = run.read<Vec3>("window_start", loop.started ? n : 0);
  if (next_snap < 0 || next_snap > static_cast<std::int64_t>(scene.snapshot_times_s.size()))
    fail("/run@next_snap is out of range");
  loop.next_snap = static_cast<std::size_t>(next_snap);

  std::vector<TimeseriesSample> ts;
  {
    Group g(file, "timeseries", false);
    const Reader r(g.id, "/timeseries");
    const hsize_t t = r.rows("time");
    const auto time = r.read<double>("time", t);
    const auto ke = r.read<double>("kinetic_energy", t);
    const auto vmax = r.read<double>("max_speed", t);
    const auto nc = r.read<std::int64_t>("contacts", t);
    for (hsize_t k = 0; k < t; ++k) ts.push_back({time[k], ke[k], vmax[k], nc[k]});
  }
  std::vector<Snapshot> snaps;
  {
    Group g(file, "snapshots", false);
    for (std::size_t k = 0; k < loop.next_snap; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "%04zu", k);
      Group one(g.id, name, false);
      const Reader r(one.id, std::string("/snapshots/") + name);
      snaps.push_back({r.attr_double("time"), r.read<Vec3>("position", n), r.read<double>("radius", n)});
    }
  }

  // The constructor sets up the laws, kernels and work arrays for `scene` (its own list
  // build and force evaluation are overwritten below by the saved state).
  Simulation sim(scene, p);
  sim.p_ = std::move(p);
  sim.list_ = std::move(l);
  const Reader root(file, "");
  sim.floor_history_ = root.read<Vec3>("floor_history", n);
  // The held far force: a run with van_der_waals.far_update_interval_steps > 1 continues
  // from the value it held, not from one evaluated at the restored positions.
  sim.far_force_ = root.read_empty_or<Vec3>("far_force", n);
  sim.far_due_ = run.attr_int("far_due") != 0;
  if (sim.far_force_.empty() && !sim.far_due_ && (sim.pair_flags_ & kVanDerWaals) != 0u)
    fail("dataset /far_force is empty but the scene has particle van der Waals on");
  // The warm start's impulses: without them the next solve would start from zero and the
  // run would leave its own bits.
  {
    Group g(file, "dashpot_warm", false);
    load_dashpot_warm(g.id, sim.dashpot_, sim.list_.size(), n);
  }
  sim.steps_ = steps;
  sim.energy_bound_j_ = run.attr_double("energy_bound_j");
  sim.stats_.max_overlap_fraction = run.attr_double("max_overlap_fraction");
  sim.stats_.contacts = run.attr_int("contacts");
  sim.timeseries_ = std::move(ts);
  sim.snapshots_ = std::move(snaps);
  sim.loop_ = std::move(loop);
  // The state check_restored_state cannot see: finite, or a resumed run would carry it on.
  const auto finite = [](const char* what, const auto& v) {
    for (const auto& x : v)
      if (!std::isfinite(static_cast<double>(x.squaredNorm()))) fail(std::string("dataset ") + what + " holds a non-finite value");
  };
  finite("/far_force", sim.far_force_);
  finite("/run/window_start", sim.loop_.window_start);
  // (The energy bound and the window ratios are infinite until first set.)
  for (const auto& [name, v] : {std::pair{"energy_bound_j", sim.energy_bound_j_}, std::pair{"disp_ratio", sim.loop_.disp_ratio},
                                std::pair{"last_disp", sim.loop_.last_disp}})
    if (std::isnan(v) || v < 0.0) fail(std::string("attribute /run@") + name + " is NaN or negative");
  for (const auto& [name, v] : {std::pair{"max_overlap_fraction", sim.stats_.max_overlap_fraction}, std::pair{"wall_s", sim.loop_.wall_s}})
    if (!(std::isfinite(v) && v >= 0.0)) fail(std::string("attribute /run@") + name + " is not finite and >= 0");
  return sim;
}

}  // namespace packsim

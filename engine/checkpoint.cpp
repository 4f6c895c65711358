// Checkpoint file (see checkpoint.hpp) through the HDF5 C API.
//
// Layout (format = "packsim-checkpoint", format_version = 5; 2 added the far pairs, 3 dashpot_sweeps,
// 4 the held far force, 5 the dashpot warm start):
//   /            attributes format, format_version, build, scene_identity, scene_resolved,
//                scene_given
//   /particles   position, velocity, angular_velocity, force, torque (N,3); rolling_torque,
//                radius, mass, inv_mass, inv_inertia (N); image_x, image_y (N, i32)
//   /pairs       i, j (M, i32); shift_x, shift_y (M); history (M,3); start (N+1, i32);
//                middle (N, i32); entry (2M, i32); reference_position (N,3);
//                dashpot_coefficient (M or 0); contact_normal (M or 0, 3);
//                far_start (N+1, i32); far_j (F, i32); far_shift_x, far_shift_y (F);
//                attributes reach_m, builds
//   /floor_history (N,3)
//   /far_force   (N or 0, 3): Σ Eq. 8 over far pairs as last evaluated (held between updates)
//   /dashpot_warm pair (M or 0), floor (N or 0): the last conjugate-gradient impulses, N s
//                (integrator.dashpot_warm_start); attribute builds (the list build they index)
//   /run         attributes steps, energy_bound_j, max_overlap_fraction, contacts, started,
//                first_step, disp_ratio, last_disp, next_snap, wall_s, dashpot_max_sweeps,
//                dashpot_capped, dashpot_sweeps, far_due; window_start (N,3)
//   /timeseries  time, kinetic_energy, max_speed, contacts (T)
//   /snapshots/NNNN  position (N,3), radius (N), attribute time
#include "checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "build_info.hpp"
#include "file_integrity.hpp"
#include "hdf5_write.hpp"
#include "pending_file.hpp"
#include "restored_state.hpp"

namespace packsim {

// ---- HDF5 helpers (errors become exceptions with our messages) ----
namespace {

using h5::write_attr;
using h5::write_dataset;

// A group handle closed on scope exit.
struct Group {
  hid_t id;
  Group(hid_t parent, const char* name, bool create)
      : id(create ? H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)
                  : H5Gopen2(parent, name, H5P_DEFAULT)) {
    if (id < 0) throw std::runtime_error(std::string(create ? "cannot create " : "no group ") + name);
  }
  ~Group() { H5Gclose(id); }
  Group(const Group&) = delete;
  Group& operator=(const Group&) = delete;
};

// Reading: each failure names the dataset; read_checkpoint adds the file name.
template <class T>
std::vector<T> get(hid_t parent, const std::string& where, const char* name, hid_t type, hsize_t rows,
                   hsize_t cols = 0) {
  const std::string what = where + "/" + name;
  const hid_t set = H5Dopen2(parent, name, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("no dataset " + what);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  const int rank = space >= 0 && H5Sget_simple_extent_ndims(space) <= 2
                       ? H5Sget_simple_extent_dims(space, dims, nullptr) : -1;
  if (space >= 0) H5Sclose(space);
  if (rank != (cols ? 2 : 1) || dims[0] != rows || (cols && dims[1] != cols)) {
    H5Dclose(set);
    throw std::runtime_error("dataset " + what + " has the wrong shape (expected " + std::to_string(rows) +
                             (cols ? " x " + std::to_string(cols) : std::string()) + ")");
  }
  std::vector<T> v(rows * (cols ? cols : 1));
  const herr_t st = v.empty() ? 0 : H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  if (st < 0) throw std::runtime_error("cannot read " + what);
  return v;
}
std::vector<double> get_doubles(hid_t g, const std::string& w, const char* name, hsize_t rows) {
  return get<double>(g, w, name, H5T_NATIVE_DOUBLE, rows);
}
std::vector<std::int32_t> get_ints(hid_t g, const std::string& w, const char* name, hsize_t rows) {
  return get<std::int32_t>(g, w, name, H5T_NATIVE_INT32, rows);
}
std::vector<Vec3> get_vec3(hid_t g, const std::string& w, const char* name, hsize_t rows) {
  const std::vector<double> raw = get<double>(g, w, name, H5T_NATIVE_DOUBLE, rows, 3);
  std::vector<Vec3> v(rows);
  for (hsize_t k = 0; k < rows; ++k) v[k] = Vec3(raw[3 * k], raw[3 * k + 1], raw[3 * k + 2]);
  return v;
}
// Length of a 1-D (or first dimension of a 2-D) dataset.
hsize_t rows_of(hid_t parent, const std::string& where, const char* name) {
  const hid_t set = H5Dopen2(parent, name, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("no dataset " + where + "/" + name);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  const int rank = space >= 0 && H5Sget_simple_extent_ndims(space) <= 2
                       ? H5Sget_simple_extent_dims(space, dims, nullptr) : -1;
  if (space >= 0) H5Sclose(space);
  H5Dclose(set);
  if (rank < 1) throw std::runtime_error("dataset " + where + "/" + name + " has the wrong shape");
  return dims[0];
}

template <class T>
T get_attr(hid_t obj, const std::string& where, const char* name, hid_t type) {
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("no attribute " + where + "@" + name);
  T v{};
  const hid_t space = H5Aget_space(a);
  const bool scalar = space >= 0 && H5Sget_simple_extent_npoints(space) == 1;
  if (space >= 0) H5Sclose(space);
  const herr_t st = scalar ? H5Aread(a, type, &v) : -1;
  H5Aclose(a);
  if (st < 0) throw std::runtime_error("cannot read attribute " + where + "@" + name);
  return v;
}
double attr_double(hid_t o, const std::string& w, const char* n) { return get_attr<double>(o, w, n, H5T_NATIVE_DOUBLE); }
std::int64_t attr_int(hid_t o, const std::string& w, const char* n) {
  return get_attr<std::int64_t>(o, w, n, H5T_NATIVE_INT64);
}
std::string attr_string(hid_t obj, const std::string& where, const char* name) {
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("no attribute " + where + "@" + name);
  const hid_t type = H5Aget_type(a);
  const bool ok = type >= 0 && H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0;
  char* value = nullptr;
  herr_t st = -1;
  if (ok) {
    const hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, H5T_VARIABLE);
    H5Tset_cset(mem, H5T_CSET_UTF8);
    st = H5Aread(a, mem, &value);
    H5Tclose(mem);
  }
  if (type >= 0) H5Tclose(type);
  H5Aclose(a);
  if (st < 0) throw std::runtime_error("cannot read attribute " + where + "@" + name + " as text");
  std::string s = value ? value : "";
  H5free_memory(value);
  return s;
}

std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = 14695981039346656037ull) {
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 1099511628211ull;
  }
  return h;
}

// First line where the two YAML texts differ, with its section, for the refusal message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string la, lb, section;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(ia, la)), gb = static_cast<bool>(std::getline(ib, lb));
    if (!ga && !gb) return "(no difference)";
    if (!ga) la = "(end)";
    if (!gb) lb = "(end)";
    if (la != lb) {
      const auto trim = [](std::string s) { return s.erase(0, s.find_first_not_of(' ')); };
      return (section.empty() ? "" : "in " + section + ": ") + "the checkpoint has '" + trim(la) +
             "', this run has '" + trim(lb) + "'";
    }
    if (!la.empty() && la[0] != ' ') section = la.substr(0, la.find(':'));
  }
}

volatile std::sig_atomic_t g_interrupt = 0;
volatile std::sig_atomic_t g_interrupt_at_s = 0;  // CLOCK_MONOTONIC seconds of the first signal

// One request to stop often arrives twice: timeout(1) signals its child and then its whole
// process group, which holds the child again; a shell or scheduler may do the same. So a
// repeat within about a second is the same request and is ignored; a later one (a user who
// will not wait for the checkpoint) ends the process at once, with the signal's default action.
// Only async-signal-safe calls here: clock_gettime, signal, raise.
extern "C" void on_interrupt(int signal) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  const auto now_s = static_cast<std::sig_atomic_t>(now.tv_sec);
  if (g_interrupt == 0) {
    g_interrupt_at_s = now_s;
    g_interrupt = signal;
    return;
  }
  if (now_s - g_interrupt_at_s <= 1) return;
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

// ---- the parts of Simulation a checkpoint holds ----
struct CheckpointAccess {
  static void save(hid_t file, const Simulation& s) {
    const Particles& p = s.p_;
    const std::size_t n = p.size();
    {
      Group g(file, "particles", true);
      write_dataset(g.id, "position", p.position);
      write_dataset(g.id, "velocity", p.velocity);
      write_dataset(g.id, "angular_velocity", p.angular_velocity);
      write_dataset(g.id, "force", p.force);
      write_dataset(g.id, "torque", p.torque);
      write_dataset(g.id, "rolling_torque", p.rolling_torque);
      write_dataset(g.id, "radius", p.radius);
      write_dataset(g.id, "mass", p.mass);
      write_dataset(g.id, "inv_mass", p.inv_mass);
      write_dataset(g.id, "inv_inertia", p.inv_inertia);
      write_dataset(g.id, "image_x", p.image_x);
      write_dataset(g.id, "image_y", p.image_y);
    }
    {
      const PairList& l = s.list_;
      Group g(file, "pairs", true);
      write_dataset(g.id, "i", l.i);
      write_dataset(g.id, "j", l.j);
      write_dataset(g.id, "shift_x", l.shift_x);
      write_dataset(g.id, "shift_y", l.shift_y);
      write_dataset(g.id, "history", l.history);
      write_dataset(g.id, "start", l.start);
      write_dataset(g.id, "middle", l.middle);
      write_dataset(g.id, "entry", l.entry);
      write_dataset(g.id, "reference_position", l.reference_position);
      write_dataset(g.id, "dashpot_coefficient", l.dashpot_coefficient);
      write_dataset(g.id, "contact_normal", l.contact_normal);
      write_dataset(g.id, "far_start", l.far_start);
      write_dataset(g.id, "far_j", l.far_j);
      // The far shifts as metres (the documented layout), decoded from their image codes.
      const auto shift = l.far_shift_table();
      std::vector<double> far_sx(l.far_j.size()), far_sy(l.far_j.size());
      for (std::size_t q = 0; q < l.far_j.size(); ++q) {
        far_sx[q] = shift[l.far_image[q]].x;
        far_sy[q] = shift[l.far_image[q]].y;
      }
      write_dataset(g.id, "far_shift_x", far_sx);
      write_dataset(g.id, "far_shift_y", far_sy);
      write_attr(g.id, "reach_m", l.reach_m);
      write_attr(g.id, "builds", l.builds);
    }
    write_dataset(file, "floor_history", s.floor_history_);
    write_dataset(file, "far_force", s.far_force_);
    {
      Group g(file, "dashpot_warm", true);
      write_dataset(g.id, "pair", s.dashpot_.warm_pair_);
      write_dataset(g.id, "floor", s.dashpot_.warm_floor_);
      write_attr(g.id, "builds", s.dashpot_.warm_builds_);
    }
    {
      Group g(file, "run", true);
      write_attr(g.id, "steps", s.steps_);
      write_attr(g.id, "energy_bound_j", s.energy_bound_j_);
      write_attr(g.id, "max_overlap_fraction", s.stats_.max_overlap_fraction);
      write_attr(g.id, "contacts", s.stats_.contacts);
      const RunLoopState& r = s.loop_;
      write_attr(g.id, "started", std::int64_t{r.started ? 1 : 0});
      write_attr(g.id, "first_step", r.first_step);
      write_attr(g.id, "disp_ratio", r.disp_ratio);
      write_attr(g.id, "last_disp", r.last_disp);
      write_attr(g.id, "next_snap", static_cast<std::int64_t>(r.next_snap));
      write_attr(g.id, "wall_s", r.wall_s);
      write_attr(g.id, "dashpot_max_sweeps", r.dashpot_max_sweeps);
      write_attr(g.id, "dashpot_capped", r.dashpot_capped);
      write_attr(g.id, "dashpot_sweeps", r.dashpot_sweeps);
      write_attr(g.id, "far_due", std::int64_t{s.far_due_ ? 1 : 0});
      // Only a running loop's window counts (a finished run() leaves its last one behind,
      // and the next run() starts a new window): what the reader expects, N rows or none.
      write_dataset(g.id, "window_start", r.started ? r.window_start : std::vector<Vec3>{});
    }
    h5::write_timeseries(file, s.timeseries_);
    {
      Group g(file, "snapshots", true);
      for (std::size_t k = 0; k < s.snapshots_.size(); ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "%04zu", k);
        Group one(g.id, name, true);
        write_dataset(one.id, "position", s.snapshots_[k].position);
        write_dataset(one.id, "radius", s.snapshots_[k].radius);
        write_attr(one.id, "time", s.snapshots_[k].time_s);
      }
    }
    (void)n;
  }

  static const Scene& scene(const Simulation& s) { return s.scene_; }

  // Reads the state into a Simulation built for `scene`. Shapes and index ranges are
  // checked, so a damaged file is an error rather than an out-of-bounds access.
  static Simulation load(hid_t file, const Scene& scene) {
    const auto fail = [](const std::string& what) { throw std::runtime_error(what); };
    Particles p;
    hsize_t n = 0;
    {
      Group g(file, "particles", false);
      n = rows_of(g.id, "/particles", "radius");
      if (static_cast<std::int64_t>(n) != scene.count)
        fail("/particles has " + std::to_string(n) + " particles, the scene " + std::to_string(scene.count));
      p.position = get_vec3(g.id, "/particles", "position", n);
      p.velocity = get_vec3(g.id, "/particles", "velocity", n);
      p.angular_velocity = get_vec3(g.id, "/particles", "angular_velocity", n);
      p.force = get_vec3(g.id, "/particles", "force", n);
      p.torque = get_vec3(g.id, "/particles", "torque", n);
      p.rolling_torque = get_doubles(g.id, "/particles", "rolling_torque", n);
      p.radius = get_doubles(g.id, "/particles", "radius", n);
      p.mass = get_doubles(g.id, "/particles", "mass", n);
      p.inv_mass = get_doubles(g.id, "/particles", "inv_mass", n);
      p.inv_inertia = get_doubles(g.id, "/particles", "inv_inertia", n);
      p.image_x = get_ints(g.id, "/particles", "image_x", n);
      p.image_y = get_ints(g.id, "/particles", "image_y", n);
      for (hsize_t k = 0; k < n; ++k)
        if (!p.position[k].allFinite() || !(p.radius[k] > 0.0) || !(p.mass[k] > 0.0))
          fail("/particles: particle " + std::to_string(k) + " has a non-finite position or a bad radius or mass");
    }
    PairList l;
    {
      Group g(file, "pairs", false);
      const hsize_t m = rows_of(g.id, "/pairs", "i");
      l.i = get_ints(g.id, "/pairs", "i", m);
      l.j = get_ints(g.id, "/pairs", "j", m);
      l.shift_x = get_doubles(g.id, "/pairs", "shift_x", m);
      l.shift_y = get_doubles(g.id, "/pairs", "shift_y", m);
      l.history = get_vec3(g.id, "/pairs", "history", m);
      l.start = get_ints(g.id, "/pairs", "start", n + 1);
      l.middle = get_ints(g.id, "/pairs", "middle", n);
      l.entry = get_ints(g.id, "/pairs", "entry", 2 * m);
      l.reference_position = get_vec3(g.id, "/pairs", "reference_position", n);
      const hsize_t md = rows_of(g.id, "/pairs", "dashpot_coefficient");
      if (md != 0 && md != m) fail("dataset /pairs/dashpot_coefficient has the wrong length");
      l.dashpot_coefficient = get_doubles(g.id, "/pairs", "dashpot_coefficient", md);
      const hsize_t mn = rows_of(g.id, "/pairs", "contact_normal");
      if (mn != 0 && mn != m) fail("dataset /pairs/contact_normal has the wrong length");
      l.contact_normal = get_vec3(g.id, "/pairs", "contact_normal", mn);
      l.far_start = get_ints(g.id, "/pairs", "far_start", n + 1);
      const hsize_t mf = rows_of(g.id, "/pairs", "far_j");
      l.far_j = get_ints(g.id, "/pairs", "far_j", mf);
      {
        const auto far_sx = get_doubles(g.id, "/pairs", "far_shift_x", mf);
        const auto far_sy = get_doubles(g.id, "/pairs", "far_shift_y", mf);
        l.box_m = scene.width_diameters * scene.diameter_m;  // as Simulation's box_
        const double L = l.box_m;
        const auto image_of = [L](double shift) { return shift == L ? -1 : shift == -L ? 1 : shift == 0.0 ? 0 : 2; };
        l.far_image.resize(mf);
        for (hsize_t q = 0; q < mf; ++q) {
          const int kx = image_of(far_sx[q]), ky = image_of(far_sy[q]);
          if (kx == 2 || ky == 2)
            fail("/pairs/far_shift_x or far_shift_y: entry " + std::to_string(q) + " is not -L, 0 or L");
          l.far_image[q] = PairList::far_image_code(kx, ky);
        }
      }
      l.reach_m = attr_double(g.id, "/pairs", "reach_m");
      l.builds = attr_int(g.id, "/pairs", "builds");
      l.identity = next_list_identity();
      const auto in = [](std::int64_t v, std::int64_t lo, std::int64_t hi) { return v >= lo && v < hi; };
      const std::int64_t N = static_cast<std::int64_t>(n), M = static_cast<std::int64_t>(m);
      for (std::int64_t k = 0; k < M; ++k)
        if (!in(l.i[k], 0, N) || !in(l.j[k], l.i[k] + 1, N) ||
            (k > 0 && (l.i[k] < l.i[k - 1] || (l.i[k] == l.i[k - 1] && l.j[k] <= l.j[k - 1]))))
          fail("/pairs: pair " + std::to_string(k) + " is out of range or out of order");
      if (l.start[0] != 0 || l.start[N] != 2 * M) fail("/pairs/start is inconsistent with /pairs/entry");
      for (std::int64_t q = 0; q < N; ++q)
        if (l.start[q + 1] < l.start[q] || l.middle[q] < l.start[q] || l.middle[q] > l.start[q + 1])
          fail("/pairs/start or /pairs/middle is not monotonic at particle " + std::to_string(q));
      for (std::int64_t e : l.entry)
        if (!in(e, 0, M)) fail("/pairs/entry holds a pair index out of range");
      const std::int64_t MF = static_cast<std::int64_t>(mf);
      if (l.far_start[0] != 0 || l.far_start[N] != MF) fail("/pairs/far_start is inconsistent with /pairs/far_j");
      for (std::int64_t q = 0; q < N; ++q)
        if (l.far_start[q + 1] < l.far_start[q]) fail("/pairs/far_start is not monotonic at particle " + std::to_string(q));
      for (std::int64_t e : l.far_j)
        if (!in(e, 0, N)) fail("/pairs/far_j holds a particle index out of range");
      for (std::int64_t q = 0; q < N; ++q)
        for (std::int32_t e = l.far_start[q]; e < l.far_start[q + 1]; ++e)
          if (l.far_j[e] == q || (e > l.far_start[q] && l.far_j[e] <= l.far_j[e - 1]))
            fail("/pairs/far_j: the row of particle " + std::to_string(q) + " is not sorted or lists itself");
      l.index_far_rows();
    }
    Group gr(file, "run", false);
    const std::int64_t steps = attr_int(gr.id, "/run", "steps");
    if (steps < 0) fail("/run@steps is negative");
    RunLoopState loop;
    loop.started = attr_int(gr.id, "/run", "started") != 0;
    loop.first_step = attr_int(gr.id, "/run", "first_step");
    loop.disp_ratio = attr_double(gr.id, "/run", "disp_ratio");
    loop.last_disp = attr_double(gr.id, "/run", "last_disp");
    const std::int64_t next_snap = attr_int(gr.id, "/run", "next_snap");
    loop.wall_s = attr_double(gr.id, "/run", "wall_s");
    loop.dashpot_max_sweeps = attr_int(gr.id, "/run", "dashpot_max_sweeps");
    loop.dashpot_capped = attr_int(gr.id, "/run", "dashpot_capped");
    loop.dashpot_sweeps = attr_int(gr.id, "/run", "dashpot_sweeps");
    loop.window_start = get_vec3(gr.id, "/run", "window_start", loop.started ? n : 0);
    if (next_snap < 0 || next_snap > static_cast<std::int64_t>(scene.snapshot_times_s.size()))
      fail("/run@next_snap is out of range");
    loop.next_snap = static_cast<std::size_t>(next_snap);

    std::vector<TimeseriesSample> ts;
    {
      Group g(file, "timeseries", false);
      const hsize_t t = rows_of(g.id, "/timeseries", "time");
      const auto time = get_doubles(g.id, "/timeseries", "time", t);
      const auto ke = get_doubles(g.id, "/timeseries", "kinetic_energy", t);
      const auto vmax = get_doubles(g.id, "/timeseries", "max_speed", t);
      const auto nc = get<std::int64_t>(g.id, "/timeseries", "contacts", H5T_NATIVE_INT64, t);
      for (hsize_t k = 0; k < t; ++k) ts.push_back({time[k], ke[k], vmax[k], nc[k]});
    }
    std::vector<Snapshot> snaps;
    {
      Group g(file, "snapshots", false);
      for (std::size_t k = 0; k < loop.next_snap; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "%04zu", k);
        Group one(g.id, name, false);
        const std::string w = std::string("/snapshots/") + name;
        snaps.push_back({attr_double(one.id, w, "time"), get_vec3(one.id, w, "position", n),
                         get_doubles(one.id, w, "radius", n)});
      }
    }

    // The constructor sets up the laws, kernels and work arrays for `scene` (its own list
    // build and force evaluation are overwritten below by the saved state).
    Simulation sim(scene, p);
    sim.p_ = std::move(p);
    sim.list_ = std::move(l);
    sim.floor_history_ = get_vec3(file, "", "floor_history", n);
    // The held far force: a run with van_der_waals.far_update_interval_steps > 1 continues
    // from the value it held, not from one evaluated at the restored positions.
    const hsize_t nf = rows_of(file, "", "far_force");
    if (nf != 0 && nf != n) fail("dataset /far_force has the wrong length");
    sim.far_force_ = get_vec3(file, "", "far_force", nf);
    sim.far_due_ = attr_int(gr.id, "/run", "far_due") != 0;
    if (nf == 0 && !sim.far_due_ && (sim.pair_flags_ & kVanDerWaals) != 0u)
      fail("dataset /far_force is empty but the scene has particle van der Waals on");
    // The warm start's impulses: without them the next solve would start from zero and the
    // run would leave its own bits.
    {
      Group g(file, "dashpot_warm", false);
      const hsize_t nwp = rows_of(g.id, "/dashpot_warm", "pair"), nwf = rows_of(g.id, "/dashpot_warm", "floor");
      if (nwp != 0 && nwp != sim.list_.size()) fail("dataset /dashpot_warm/pair has the wrong length");
      if (nwf != 0 && nwf != n) fail("dataset /dashpot_warm/floor has the wrong length");
      sim.dashpot_.warm_pair_ = get_doubles(g.id, "/dashpot_warm", "pair", nwp);
      sim.dashpot_.warm_floor_ = get_doubles(g.id, "/dashpot_warm", "floor", nwf);
      sim.dashpot_.warm_builds_ = attr_int(g.id, "/dashpot_warm", "builds");
    }
    sim.steps_ = steps;
    sim.energy_bound_j_ = attr_double(gr.id, "/run", "energy_bound_j");
    sim.stats_.max_overlap_fraction = attr_double(gr.id, "/run", "max_overlap_fraction");
    sim.stats_.contacts = attr_int(gr.id, "/run", "contacts");
    sim.timeseries_ = std::move(ts);
    sim.snapshots_ = std::move(snaps);
    sim.loop_ = std::move(loop);
    // The state check_restored_state cannot see: finite, or a resumed run would carry it on.
    const auto finite = [&fail](const char* what, const auto& v) {
      for (const auto& x : v)
        if (!std::isfinite(static_cast<double>(x.squaredNorm()))) fail(std::string("dataset ") + what + " holds a non-finite value");
    };
    finite("/far_force", sim.far_force_);
    finite("/run/window_start", sim.loop_.window_start);
    for (const auto* warm : {&sim.dashpot_.warm_pair_, &sim.dashpot_.warm_floor_})
      for (double x : *warm)
        if (!std::isfinite(x)) fail("dataset /dashpot_warm holds a non-finite value");
    // (The energy bound and the window ratios are infinite until first set.)
    for (const auto& [name, v] : {std::pair{"energy_bound_j", sim.energy_bound_j_}, std::pair{"disp_ratio", sim.loop_.disp_ratio},
                                  std::pair{"last_disp", sim.loop_.last_disp}})
      if (std::isnan(v) || v < 0.0) fail(std::string("attribute /run@") + name + " is NaN or negative");
    for (const auto& [name, v] : {std::pair{"max_overlap_fraction", sim.stats_.max_overlap_fraction}, std::pair{"wall_s", sim.loop_.wall_s}})
      if (!(std::isfinite(v) && v >= 0.0)) fail(std::string("attribute /run@") + name + " is not finite and >= 0");
    return sim;
  }
};

std::string checkpoint_path_for(const std::string& output_path) { return output_path + ".ckpt"; }

std::string build_identity(const std::string& version, const std::string& revision, const std::string& compiler,
                           const std::string& build_type, const std::string& cxx_flags,
                           const std::string& executable) {
  std::string s = "packsim " + version + " " + revision + "; " + compiler + "; " + build_type + "; " + cxx_flags;
  const bool a_commit = !revision.empty() && revision != "unknown" &&
                        (revision.size() < 6 || revision.compare(revision.size() - 6, 6, "-dirty") != 0);
  if (a_commit) return s;
  // Uncommitted sources: the revision does not say what was compiled; the executable's own
  // bytes do (a rebuild with any change is another build).
  std::ifstream exe(executable, std::ios::binary);
  std::uint64_t h = 14695981039346656037ull;
  std::vector<char> buf(1 << 16);
  bool any = false;
  while (exe) {
    exe.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const std::streamsize got = exe.gcount();
    if (got <= 0) break;
    h = fnv1a(buf.data(), static_cast<std::size_t>(got), h);
    any = true;
  }
  if (any) s += "; executable fnv1a " + hash_hex(h);
  return s;
}

std::string build_identity() {
  static const std::string id =
      build_identity(build_info::version, build_info::git_revision, build_info::compiler, build_info::build_type,
                     build_info::cxx_flags, "/proc/self/exe");
  return id;
}

std::string scene_identity(const Scene& resolved) {
  Scene s = resolved;
  const Scene defaults;
  s.threads = defaults.threads;  // same bits for any thread count (engine/README.md)
  s.progress_interval_wall_s = defaults.progress_interval_wall_s;
  s.checkpoint_interval_wall_s = defaults.checkpoint_interval_wall_s;
  s.allow_huge = defaults.allow_huge;
  return scene_to_yaml(s);
}

void write_checkpoint(const std::string& path, const Simulation& sim) {
  std::vector<char> bytes;
  try {
    bytes = finepack::sealed_hdf5([&sim](hid_t file) {
      const Scene& scene = CheckpointAccess::scene(sim);
      write_attr(file, "format", std::string("packsim-checkpoint"));
      write_attr(file, "format_version", std::int64_t{5});
      write_attr(file, "build", build_identity());
      write_attr(file, "scene_identity", scene_identity(scene));
      write_attr(file, "scene_resolved", scene_to_yaml(scene));
      write_attr(file, "scene_given", scene.given_yaml);
      CheckpointAccess::save(file, sim);
    });
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": checkpoint not written: " + e.what());
  }
  try {
    PendingFile file(path, bytes);  // fsync'ed before the rename makes it the checkpoint
    file.commit();
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("checkpoint not written: ") + e.what());
  }
}

Simulation read_checkpoint(const std::string& path, const Scene& scene) {
  // Every byte checked before HDF5 parses any (it can crash or hang on a damaged file).
  try {
    if (finepack::verify_sealed(path) != finepack::Seal::sealed)
      throw SceneError(path + ": cannot open as an HDF5 checkpoint of this packsim: it has no integrity header "
                       "(written by an older packsim, or not a checkpoint); delete it to start over");
  } catch (const finepack::IntegrityError& e) {
    throw SceneError(path + ": damaged checkpoint: " + e.what() + " (delete it to start over)");
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw SceneError(path + ": cannot open as an HDF5 checkpoint (delete it to start over)");
  try {
    if (attr_string(file, "", "format") != "packsim-checkpoint")
      throw std::runtime_error("not a packsim checkpoint (format attribute)");
    if (attr_int(file, "", "format_version") != 5)
      throw std::runtime_error("unsupported checkpoint format_version");
    const std::string build = attr_string(file, "", "build");
    if (build != build_identity())
      throw SceneError(path + ": written by another build of packsim (checkpoint: '" + build +
                       "'; this one: '" + build_identity() +
                       "'); a resumed run would not give the same bits: delete it to start over");
    const std::string stored = attr_string(file, "", "scene_identity");
    const std::string mine = scene_identity(scene);
    if (stored != mine)
      throw SceneError(path + ": written for a different scene (" + first_difference(stored, mine) +
                       "); resume with the same scene and --set options, or delete it to start over");
    Simulation sim = CheckpointAccess::load(file, scene);
    check_restored_state(sim, scene);  // a sound checksum does not make sound numbers
    H5Fclose(file);
    return sim;
  } catch (const SceneError&) {
    H5Fclose(file);
    throw;
  } catch (const std::exception& e) {
    H5Fclose(file);
    throw SceneError(path + ": damaged checkpoint: " + e.what() + " (delete it to start over)");
  }
}

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // not SA_RESETHAND: a repeat of the same request must not kill (above)
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int pending_interrupt() { return g_interrupt; }

Checkpointer::Checkpointer(std::string path, double interval_s)
    : path_(std::move(path)), interval_s_(interval_s), last_(std::chrono::steady_clock::now()) {}

void Checkpointer::operator()(const Simulation& sim) {
  if (const int sig = pending_interrupt()) {
    write_checkpoint(path_, sim);  // a failure propagates: exit 1, the previous one intact
    ++written_;
    throw RunInterrupted(sig, "interrupted by signal " + std::to_string(sig) + " at step " +
                                  std::to_string(sim.steps()) + "; checkpoint written to " + path_);
  }
  if (interval_s_ <= 0.0) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  try {
    write_checkpoint(path_, sim);
    ++written_;
  } catch (const std::runtime_error& e) {
    // The run goes on; the previous checkpoint (if any) is intact.
    std::fprintf(stderr, "packsim: warning: %s\n", e.what());
  }
  last_ = std::chrono::steady_clock::now();  // the interval runs between writes
}

}  // namespace packsim

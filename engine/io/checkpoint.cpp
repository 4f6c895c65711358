// Checkpoint file (see checkpoint.hpp) through the HDF5 C API: the file, its seal, its
// identity and the resume; each part writes and reads its own groups below
// (Simulation::save_state/load_state, simulation_state.cpp, and the parts' *_state.cpp).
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
#include "io/checkpoint.hpp"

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
#include "io/file_integrity.hpp"
#include "io/hdf5_write.hpp"
#include "io/pending_file.hpp"
#include "io/restored_state.hpp"
#include "io/state_hdf5.hpp"

namespace packsim {

// ---- helpers ----
namespace {

using state::attr_int;
using state::attr_string;
using h5::write_attr;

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
      const Scene& scene = sim.scene();
      write_attr(file, "format", std::string("packsim-checkpoint"));
      write_attr(file, "format_version", std::int64_t{5});
      write_attr(file, "build", build_identity());
      write_attr(file, "scene_identity", scene_identity(scene));
      write_attr(file, "scene_resolved", scene_to_yaml(scene));
      write_attr(file, "scene_given", scene.given_yaml);
      sim.save_state(file);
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
  if (const std::string what = finepack::not_a_regular_file(path); !what.empty())
    throw SceneError(path + ": " + what + "; a checkpoint is a regular file packsim wrote (remove it to start over)");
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
    Simulation sim = Simulation::load_state(file, scene);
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

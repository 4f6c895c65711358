// Checkpoints: the complete state of a run in an HDF5 file, written atomically, and resume.
//
// What a checkpoint holds (everything the step loop reads; engine/README.md "Checkpoints"):
//   particles   position (as wrapped at the last list build, not re-wrapped), velocity,
//               angular velocity, force, torque, rolling torque (the next first half-kick
//               needs F(t), T(t), M_r(t)), radius, mass, 1/m, 1/I, periodic image counters
//   pair list   the complete PairList: pairs, shifts, ξ_s, CSR index, build reference
//               positions, reach, build count (so the next rebuild happens at the same step
//               and the pair order, hence every sum, is the same)
//   floor ξ_s   one per particle
//   run         step count, energy-guard bound, last force statistics, the run loop's state
//               (window start positions, last window displacement, next snapshot, wall time)
//   records     time series and snapshots so far
//   identity    the resolved scene (run-only keys normalised: threads, progress and
//               checkpoint intervals, allow_huge) and the build (version, source revision,
//               compiler, flags, build type; and, only where the sources are not a commit
//               (revision "-dirty" or unknown), an FNV-1a hash of the executable's bytes)
// There is no random state to save: the generator is used only for the initial column.
//
// Atomic: sealed (file_integrity.hpp), written to PATH.tmp-<pid>, fsync'ed, renamed over PATH,
// directory fsync'ed. A kill at any point leaves either the previous checkpoint or the new
// one, never a partial file. Reading checks the seal before HDF5 opens the file, then the
// restored state (restored_state.hpp).
// Checkpoints are taken only between steps (Simulation::run's at_boundary), where the state
// above is complete: a resumed run repeats exactly the steps the uninterrupted one takes.
#pragma once
#include <chrono>
#include <stdexcept>
#include <string>

#include "scene/scene.hpp"
#include "run/simulation.hpp"

namespace packsim {

// "OUT.h5" → "OUT.h5.ckpt".
std::string checkpoint_path_for(const std::string& output_path);

// Identity of this build (see above); a checkpoint from another build is refused. Two builds
// of one commit with the same compiler, type and flags are the same build: a checkpoint
// moves between build folders and machines with the same toolchain.
std::string build_identity();
// The same from given parts (tests): `executable` is hashed only if `revision` does not name
// a commit of the compiled sources.
std::string build_identity(const std::string& version, const std::string& revision, const std::string& compiler,
                           const std::string& build_type, const std::string& cxx_flags,
                           const std::string& executable);

// The resolved scene as YAML with the keys that cannot change the bits normalised.
std::string scene_identity(const Scene& resolved_scene);

// Writes the state of `sim` (between steps of run()) to `path` atomically.
// Throws std::runtime_error naming the file if it cannot be written (the previous checkpoint,
// if any, is then untouched).
void write_checkpoint(const std::string& path, const Simulation& sim);

// The simulation stored in `path`, ready for run() to continue. `scene` is this invocation's
// resolved scene: it must match the checkpoint's (scene_identity), and so must the build.
// Throws SceneError naming the file and the mismatch or the bad dataset.
Simulation read_checkpoint(const std::string& path, const Scene& scene);

// Thrown at a step boundary after a SIGINT/SIGTERM, once the checkpoint is written.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// SIGINT and SIGTERM set a flag (the handler does nothing else); a repeat within about a
// second is the same request delivered twice (timeout(1) does that) and is ignored; one after
// that terminates the process at once, without a checkpoint.
void install_interrupt_handlers();
int pending_interrupt();  // the signal received, or 0

// The at_boundary hook of `packsim run`: a checkpoint every `interval_s` of wall time
// (0: none) and on SIGINT/SIGTERM, after which it throws RunInterrupted.
class Checkpointer {
 public:
  Checkpointer(std::string path, double interval_s);
  void operator()(const Simulation& sim);
  int written() const { return written_; }

 private:
  std::string path_;
  double interval_s_;
  std::chrono::steady_clock::time_point last_;
  int written_ = 0;
};

}  // namespace packsim

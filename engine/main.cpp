// packsim: the command line (docs/interfaces.md §1): run, check, bench.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "io/bench_state.hpp"
#include "build_info.hpp"
#include "io/checkpoint.hpp"
#include "scene/initial_state.hpp"
#include "io/output.hpp"
#include "io/output_lock.hpp"
#include "io/output_set.hpp"
#include "io/pending_file.hpp"
#include "scene/resolve.hpp"
#include "scene/resources.hpp"
#include "scene/scene.hpp"
#include "run/simulation.hpp"
#include "scene/size_distribution.hpp"
#include "scene/stability.hpp"

namespace {

const char* kHelp = R"(packsim - DEM settling of spheres, monosized or of a size distribution (Yang, Zou & Yu, PRE 62, 3900, 2000)

usage:
  packsim --help
  packsim run SCENE.yaml -o OUT.h5 [--set key.path=value ...] [--threads N] [--quiet] [--resume]
  packsim check SCENE.yaml [--set key.path=value ...]
  packsim keys
  packsim bench SCENE.yaml [--set ...] [--threads N] [--steps N] [--from PACKING.h5 [--tile K]]

run     settle the scene; write OUT.h5 (docs/interfaces.md, every number with its unit) and
        the ParaView files beside it (OUT.pvd: the snapshots and the final OUT.vtp as a time
        series, with OUT_box.vtp), each under a temporary name first. Progress on stderr
        every run.progress_interval_wall_s, a summary line on stdout.
check   validate the scene, print it resolved (autos filled in), the time-step limits and the
        size distribution (requested, and as drawn for the seed).
keys    print every scene key with its unit, default, values and meaning (a Markdown table;
        engine/README.md's is this output).
bench   run the scene for N steps (default: to its end) and print ns per particle-step;
        --from starts from the particles of a packing file (e.g. a settled bed), scaled to
        the scene's sizes if they differ (its mean diameter to that of the diameters the scene
        draws); --tile K stacks K copies of it (bench/README.md).

--set key.path=value   override any scene key; the value is YAML (auto, true, 1e-5, [0.1, 0.2])
--threads N            OpenMP threads (overrides run.threads)
--quiet                no progress lines
--resume               run: continue from OUT.h5.ckpt if it exists (same scene, --set and
                       build, else refused); without it a run starts afresh

exit status: 0 settled or reached end.max_time_s; 2 bad input (the message names the key,
file or dataset; also a damaged checkpoint, and another packsim writing the same OUT.h5);
3 numerical instability (the message names the cause); 4 interrupted by SIGINT or SIGTERM,
checkpoint written (resume with --resume); 1 other failure, e.g. an output that cannot be
written (a full disk): OUT.h5, the ParaView files and OUT.h5.ckpt are then left as they were.
run holds an exclusive lock on OUT.lock (with its PID; one per output stem: -o OUT and
-o OUT.h5 share it) for the whole run, writes OUT.h5.ckpt every
run.checkpoint_interval_wall_s and on SIGINT/SIGTERM, and removes it once OUT.h5 is
complete. Files are written under OUT...tmp-<pid> and renamed when whole; a run removes
such files left by a writer that died, ParaView files left without their .h5, and the
snapshots of an earlier run of OUT that it did not write. It refuses, before simulating, an
output name that exists and is not a regular file (a device, FIFO, folder or link) and one
that belongs to another output beside it (docs/interfaces.md).
Scene keys, units, defaults and meanings: packsim keys (the table of engine/README.md).
)";

struct Args {
  std::string command, scene, output, from;
  std::vector<packsim::Override> sets;
  int threads = 0;
  long long steps = 0;
  bool quiet = false;
  bool resume = false;
  int tile = 1;  // bench --tile
};

long long parse_count(const std::string& flag, const char* text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text, &end, 10);
  if (errno || end == text || *end || v < lo || v > hi)
    throw packsim::SceneError(flag + ": expected an integer in [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "], got '" + text + "'");
  return v;
}

// A scene is a short regular file: a device (/dev/zero) would be read without end, a FIFO
// would block. A missing file is load_scene's to report.
void check_scene_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  if (!S_ISREG(st.st_mode))
    throw packsim::SceneError(path + ": is " + (S_ISDIR(st.st_mode) ? "a folder" : S_ISCHR(st.st_mode) ? "a character device"
                                                : S_ISFIFO(st.st_mode) ? "a FIFO" : "not a regular file") +
                              ", not a scene file (a scene is a YAML file)");
  constexpr off_t kMaxSceneBytes = off_t{16} << 20;
  if (st.st_size > kMaxSceneBytes)
    throw packsim::SceneError(path + ": " + std::to_string(st.st_size) + " bytes, more than a scene file's 16 MiB");
}

Args parse_args(int argc, char** argv) {
  Args a;
  if (argc < 2) throw packsim::SceneError("no command given (packsim --help)");
  a.command = argv[1];
  for (int k = 2; k < argc; ++k) {
    const std::string s = argv[k];
    auto value = [&](const char* flag) -> const char* {
      if (k + 1 >= argc) throw packsim::SceneError(std::string(flag) + ": missing value");
      return argv[++k];
    };
    if (s == "-o" || s == "--output") a.output = value("-o");
    else if (s == "--set") a.sets.push_back(packsim::parse_override(value("--set")));
    else if (s.rfind("--set=", 0) == 0) a.sets.push_back(packsim::parse_override(s.substr(6)));
    else if (s == "--threads") a.threads = static_cast<int>(parse_count("--threads", value("--threads"), 1, 1024));
    else if (s == "--from") a.from = value("--from");
    else if (s == "--tile") a.tile = static_cast<int>(parse_count("--tile", value("--tile"), 1, 10000));
    else if (s == "--steps") a.steps = parse_count("--steps", value("--steps"), 1, 1000000000000LL);
    else if (s == "--quiet") a.quiet = true;
    else if (s == "--resume") a.resume = true;
    else if (!s.empty() && s[0] == '-') throw packsim::SceneError(s + ": unknown option (packsim --help)");
    else if (a.scene.empty()) a.scene = s;
    else throw packsim::SceneError(s + ": unexpected argument (packsim --help)");
  }
  if (a.scene.empty()) throw packsim::SceneError(a.command + ": no scene file given");
  check_scene_file(a.scene);
  return a;
}

std::string duration(double s) {
  if (!std::isfinite(s)) return "?";
  char b[32];
  const long long t = std::llround(s);
  std::snprintf(b, sizeof b, "%lld:%02lld:%02lld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

void print_progress(const packsim::ProgressInfo& p) {
  std::fprintf(stderr,
               "packsim: t = %.4g s of %.4g, %lld steps, %.3g steps/s, %.3g particle-steps/s, "
               "KE = %.3e J, at-rest: displacement %.3g x tol, speed %.3g x tol, left: %s<= %s (time cap)\n",
               p.time_s, p.max_time_s, static_cast<long long>(p.steps), p.steps_per_s,
               p.particle_steps_per_s, p.kinetic_energy_j, p.displacement_ratio, p.speed_ratio,
               p.min_eta_s > 0.0 ? (">= " + duration(p.min_eta_s) + " (column's fall + one window), ").c_str() : "",
               duration(p.eta_s).c_str());
}

void warn_about_the_step(const packsim::Scene& scene, const packsim::TimeStepLimits& limits) {
  for (const std::string& w : packsim::given_step_warnings(scene, limits))
    std::fprintf(stderr, "packsim: warning: %s\n", w.c_str());
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat x {}, y {};
  return ::stat(a.c_str(), &x) == 0 && ::stat(b.c_str(), &y) == 0 && x.st_dev == y.st_dev && x.st_ino == y.st_ino;
}

// Before the run, not after it: an -o that cannot take a file, or would overwrite the scene.
void check_output(const std::string& path, const std::string& scene) {
  if (path.empty()) throw packsim::SceneError("run: -o OUT.h5 is required");
  if (path.back() == '/')
    throw packsim::SceneError("-o " + path + ": names a folder; give the file, e.g. -o " + path + "packing.h5");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw packsim::SceneError("-o " + path + ": is an existing folder; give the file, e.g. -o " + path + "/packing.h5");
  for (const std::string& written : {path, packsim::vtp_path_for(path), packsim::pvd_path_for(path),
                                     packsim::box_vtp_path_for(path), packsim::checkpoint_path_for(path),
                                     packsim::lock_path_for(path)})
    if (same_file(written, scene))
      throw packsim::SceneError("-o " + path + ": the run would overwrite its scene file " + scene + " (as " +
                                written + ")");
  // The snapshots' OUT_NNNN.vtp too, whatever their count: any ParaView name of OUT.h5.
  const std::string scene_name = std::filesystem::path(scene).filename().string();
  if (same_file(packsim::directory_of(scene), packsim::directory_of(path)) &&
      packsim::is_paraview_file_of(path, scene_name))
    throw packsim::SceneError("-o " + path + ": the run would overwrite its scene file " + scene +
                              " (as one of its ParaView files)");
  const std::string dir = packsim::directory_of(path);
  if (::access(dir.c_str(), W_OK) != 0)
    throw packsim::SceneError("-o " + path + ": directory '" + dir + "' does not exist or is not writable");
}

int command_run(const Args& a, const std::string& command_line) {
  check_output(a.output, a.scene);
  packsim::Scene scene = packsim::load_scene(a.scene, a.sets);
  if (a.threads > 0) scene.threads = a.threads;
  const packsim::TimeStepLimits limits = packsim::resolve_scene(scene);
  warn_about_the_step(scene, limits);
  packsim::check_resources(scene);  // before anything is allocated or written
  packsim::check_output_capacity(scene.snapshot_times_s.size());
  const std::string ckpt = packsim::checkpoint_path_for(a.output);
  // What the run would replace, before the lock file is made beside it; again with the lock
  // held, when a concurrent writer of another output has taken its own.
  packsim::check_output_files(a.output, scene.snapshot_times_s.size());
  const packsim::OutputLock lock(a.output);  // for the whole run: one writer per output stem
  packsim::check_output_files(a.output, scene.snapshot_times_s.size());
  for (const std::string& gone : packsim::remove_leftovers(a.output, ckpt))
    if (!a.quiet) std::fprintf(stderr, "packsim: removed %s, left by a writer that did not finish\n", gone.c_str());
  // The snapshots of the output as it is now: those this run does not write are removed once
  // its own files are in place.
  const std::vector<std::string> earlier_snapshots = packsim::pvd_listing(packsim::pvd_path_for(a.output));
  const bool resuming = a.resume && ::access(ckpt.c_str(), F_OK) == 0;
  if (a.resume && !resuming && !a.quiet)
    std::fprintf(stderr, "packsim: --resume: no checkpoint %s, starting from the beginning\n", ckpt.c_str());
  packsim::install_interrupt_handlers();
  packsim::Simulation sim = resuming ? packsim::read_checkpoint(ckpt, scene)
                                     : packsim::Simulation(scene, packsim::initial_column(scene));
  if (!a.quiet) {
    // The earliest rest time lets a reader of the log (workflow/scripts/run_packsim.py) say
    // how far through the column's fall a run is.
    std::fprintf(stderr, "packsim: N = %zu, d = %g m, dt = %.4g s (%s), threads = %d, "
                 "column's fall + one window at t = %.4g s\n",
                 sim.particles().size(), scene.diameter_m, sim.time_step_s(),
                 scene.time_step_s == limits.automatic_s ? limits.binding.c_str() : "given", sim.threads(),
                 packsim::earliest_rest_time_s(scene));
    if (resuming)
      std::fprintf(stderr, "packsim: resuming from %s at step %lld (t = %.6g s)\n", ckpt.c_str(),
                   static_cast<long long>(sim.steps()), sim.time_s());
  }
  packsim::Checkpointer checkpointer(ckpt, scene.checkpoint_interval_wall_s);
  packsim::RunSummary summary;
  try {
    summary = sim.run(a.quiet ? std::function<void(const packsim::ProgressInfo&)>() : print_progress,
                      [&checkpointer](const packsim::Simulation& s) { checkpointer(s); });
  } catch (const packsim::RunInterrupted& e) {
    std::fprintf(stderr, "packsim: %s; continue with: packsim run ... -o %s --resume\n", e.what(), a.output.c_str());
    return 4;
  }
  const packsim::RunRecord record{&scene, &limits, &sim, &summary, command_line};
  {
    // Every file whole under a temporary name before any is renamed: a failure (a full disk)
    // leaves the earlier OUT.h5 and ParaView files as they were. The .h5 last: its presence
    // says the run is complete.
    packsim::PendingFile h5(a.output, packsim::packing_hdf5_bytes(record));
    std::vector<std::unique_ptr<packsim::PendingFile>> paraview;
    std::vector<std::string> written;
    for (const packsim::ParaViewFile& f :
         packsim::paraview_files(a.output, sim, scene.width_diameters * scene.diameter_m)) {
      paraview.push_back(std::make_unique<packsim::PendingFile>(f.path, f.bytes));
      written.push_back(f.path);
    }
    for (auto& f : paraview) f->commit();
    h5.commit();
    for (const std::string& gone : packsim::remove_stale_snapshots(a.output, earlier_snapshots, written))
      if (!a.quiet) std::fprintf(stderr, "packsim: removed %s, a snapshot of the earlier run of this output\n", gone.c_str());
  }
  std::remove(ckpt.c_str());  // the output is complete: the checkpoint has served
  std::printf("packsim: %s after %lld steps, %.6g s simulated, %.3f s wall, %.4g particle-steps/s "
              "(%.1f ns per particle-step), state_hash %s\n",
              summary.stop_reason.c_str(), static_cast<long long>(summary.steps), summary.simulated_time_s,
              summary.wall_time_s, summary.particle_steps_per_s, 1e9 / summary.particle_steps_per_s,
              packsim::hash_hex(sim.state_hash()).c_str());
  return 0;
}

// The key table as Markdown; '|' inside a cell is escaped.
int command_keys() {
  const auto cell = [](const std::string& text) {
    std::string out;
    for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out.empty() ? std::string("–") : out;
  };
  std::cout << "| key | unit | default | values | meaning |\n|---|---|---|---|---|\n";
  for (const packsim::SceneKey& k : packsim::scene_keys())
    std::cout << "| `" << k.path << "` | " << cell(k.unit) << " | " << cell(k.default_value) << " | "
              << cell(k.values) << " | " << cell(k.doc) << " |\n";
  return 0;
}

int command_check(const Args& a) {
  packsim::Scene scene = packsim::load_scene(a.scene, a.sets);
  if (a.threads > 0) scene.threads = a.threads;
  const packsim::TimeStepLimits limits = packsim::resolve_scene(scene);
  warn_about_the_step(scene, limits);
  packsim::check_output_capacity(scene.snapshot_times_s.size());  // what run would refuse
  std::cout << "# resolved scene\n" << packsim::scene_to_yaml(scene) << "---\n# time-step limits (s)\n"
            << packsim::limits_to_yaml(limits) << "neighbour_reach_m: "
            << packsim::format_double(packsim::neighbour_reach_m(scene)) << "\n"
            << "earliest_rest_time_s: " << packsim::format_double(packsim::earliest_rest_time_s(scene)) << "\n"
            << packsim::size_distribution_yaml(scene);
  return 0;
}

int command_bench(const Args& a) {
  packsim::Scene scene = packsim::load_scene(a.scene, a.sets);
  if (a.threads > 0) scene.threads = a.threads;
  if (a.steps > 0) scene.max_time_s = 0.0;  // replaced below
  warn_about_the_step(scene, packsim::resolve_scene(scene));
  if (a.steps > 0) scene.max_time_s = static_cast<double>(a.steps) * *scene.time_step_s;
  if (a.tile > 1 && a.from.empty()) throw packsim::SceneError("--tile: needs --from PACKING.h5");
  packsim::Particles from;
  if (!a.from.empty()) {
    from = packsim::read_particles_hdf5(a.from, scene.material.density_kg_m3);
    packsim::check_bench_source(from, scene, a.from);
  }
  packsim::Simulation sim(scene, a.from.empty() ? packsim::initial_column(scene)
                                                : packsim::bench_state(from, scene, a.tile));
  const packsim::RunSummary s = sim.run();
  const double n = static_cast<double>(sim.particles().size());
  std::printf("bench: N = %zu, d = %g m, threads = %d, dt = %.4g s, %lld steps (%s), %.3f s wall, "
              "%.1f ns per particle-step; at the end %.2f listed pairs (%.2f near, %.2f far) and %.2f "
              "contacts per particle; dashpot sweeps per application %.2f (max %lld)\n",
              sim.particles().size(), scene.diameter_m, sim.threads(), sim.time_step_s(),
              static_cast<long long>(s.steps), s.stop_reason.c_str(), s.wall_time_s,
              1e9 / s.particle_steps_per_s,
              static_cast<double>(sim.pairs().size() + sim.pairs().far_size()) / n,
              static_cast<double>(sim.pairs().size()) / n, static_cast<double>(sim.pairs().far_size()) / n,
              static_cast<double>(sim.last_stats().contacts) / n, s.dashpot_mean_sweeps,
              static_cast<long long>(s.dashpot_max_sweeps));
  // Machine-readable (bench/run_bench.sh): the last line of stdout.
  // bench_cpu_ns_per_particle_step: the step loop's processor time (all threads) per
  // particle-step, which a loaded machine's waits do not inflate.
  std::printf("bench_ns_per_particle_step=%.2f bench_cpu_ns_per_particle_step=%.2f bench_list_builds=%lld bench_wave_steps=%lld "
              "bench_wall_s=%.3f bench_steps=%lld bench_particles=%zu "
              "bench_threads=%d bench_diameter_m=%g bench_stop=%s bench_state_hash=%s\n",
              1e9 / s.particle_steps_per_s, 1e9 * s.loop_cpu_s / (static_cast<double>(s.steps) * n),
              static_cast<long long>(s.list_builds), static_cast<long long>(sim.wave_steps()), s.wall_time_s, static_cast<long long>(s.steps),
              sim.particles().size(), sim.threads(), scene.diameter_m, s.stop_reason.c_str(),
              packsim::hash_hex(sim.state_hash()).c_str());
  return 0;
}

}  // namespace

namespace {

// The summary lines are the run's record for a caller: a stdout that cannot take them (a
// full disk, /dev/full, a closed pipe) is a failure, not a success with the lines lost.
int with_stdout_checked(int status) {
  std::cout.flush();
  const bool lost = std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout;
  if (!lost) return status;
  std::fprintf(stderr, "packsim: failure: cannot write to the standard output: %s\n",
               errno ? std::strerror(errno) : "write error");
  return status == 0 ? 1 : status;
}

int run_command(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  // SIGPIPE would end the process silently on a closed stdout; the write's EPIPE is reported.
  std::signal(SIGPIPE, SIG_IGN);
  return with_stdout_checked(run_command(argc, argv));
}

namespace {

int run_command(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, reported like a full disk,
  // instead of killing the process with the earlier output's temporary files left behind.
  std::signal(SIGXFSZ, SIG_IGN);
  std::string command_line;
  for (int k = 0; k < argc; ++k) command_line += (k ? " " : "") + std::string(argv[k]);
  try {
    if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
      std::cout << kHelp;
      return 0;
    }
    if (argc >= 2 && std::strcmp(argv[1], "--version") == 0) {
      std::cout << "packsim " << build_info::version << " (" << build_info::git_revision << ")\n";
      return 0;
    }
    if (argc == 2 && std::strcmp(argv[1], "keys") == 0) return command_keys();
    const Args a = parse_args(argc, argv);
    if (a.command == "run") return command_run(a, command_line);
    if (a.command == "check") return command_check(a);
    if (a.command == "bench") return command_bench(a);
    throw packsim::SceneError(a.command + ": unknown command (packsim --help)");
  } catch (const packsim::SceneError& e) {
    std::fprintf(stderr, "packsim: error: %s\n", e.what());
    return 2;
  } catch (const packsim::InstabilityError& e) {
    std::fprintf(stderr, "packsim: numerical instability: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "packsim: failure: %s\n", e.what());
    return 1;
  }
}

}  // namespace

// Checkpoints in the library: a run restored from a checkpoint gives the same bits as one
// that never stopped (state, time series, snapshots, summary), with 1 or 2 threads; a
// checkpoint of another scene or build, or a damaged one, is refused naming the file; a
// failed write leaves the previous checkpoint intact. The interrupt handler: a repeated signal
// within a second is one request, a later one kills.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "io/checkpoint.hpp"
#include "io/file_integrity.hpp"
#include "io/pending_file.hpp"
#include "scene/initial_state.hpp"
#include "scene/random.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

// A dense 1 mm column (porosity 0.7) with every law on and random velocities up to 0.9 m/s
// (as test_determinism): contacts with tangential history form and break all the time, and
// the list is rebuilt every few hundred steps. 0.006 s = 10 900 steps.
Scene dense_scene(int threads, const std::string& scheme = "explicit") {
  return testing::resolved_scene(
      "particles: {count: 300}\ninitial: {porosity: 0.7}\nend: {max_time_s: 0.006}\n"
      "output: {snapshot_times_s: [0.001, 0.004]}\n",
      {{"run.threads", std::to_string(threads)}, {"run.seed", "11"}, {"integrator.scheme", scheme}});
}

Simulation dense_simulation(const Scene& s) {
  Particles p = initial_column(s);
  std::mt19937_64 rng(3);
  for (auto& v : p.velocity) v = Vec3(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
  return Simulation(s, p);
}

std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

// Everything the output file is made of, compared bit for bit.
void expect_same_records(const Simulation& a, const Simulation& b) {
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.steps(), b.steps());
  ASSERT_EQ(a.timeseries().size(), b.timeseries().size());
  for (std::size_t k = 0; k < a.timeseries().size(); ++k) {
    const TimeseriesSample &x = a.timeseries()[k], &y = b.timeseries()[k];
    EXPECT_EQ(std::memcmp(&x.time_s, &y.time_s, sizeof(double)), 0) << k;
    EXPECT_EQ(std::memcmp(&x.kinetic_energy_j, &y.kinetic_energy_j, sizeof(double)), 0) << k;
    EXPECT_EQ(std::memcmp(&x.max_speed_m_s, &y.max_speed_m_s, sizeof(double)), 0) << k;
    EXPECT_EQ(x.contacts, y.contacts) << k;
  }
  ASSERT_EQ(a.snapshots().size(), b.snapshots().size());
  for (std::size_t k = 0; k < a.snapshots().size(); ++k) {
    EXPECT_EQ(a.snapshots()[k].time_s, b.snapshots()[k].time_s);
    EXPECT_EQ(std::memcmp(a.snapshots()[k].position.data(), b.snapshots()[k].position.data(),
                          a.snapshots()[k].position.size() * sizeof(Vec3)), 0);
  }
  ASSERT_EQ(a.pairs().size(), b.pairs().size());
  EXPECT_EQ(std::memcmp(a.pairs().history.data(), b.pairs().history.data(), a.pairs().size() * sizeof(Vec3)), 0);
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    EXPECT_EQ(a.floor_history(static_cast<std::int32_t>(i)), b.floor_history(static_cast<std::int32_t>(i)));
}

struct Reference {
  Simulation sim;
  RunSummary summary;
  std::int64_t history_pairs_at_checkpoint = 0;  // pairs with ξ_s ≠ 0 in the checkpoint
  std::int64_t builds_at_checkpoint = 0;
};

// Runs the dense scene to its end, writing checkpoints at the given steps (files ckpt-<step>).
Reference reference_run(const std::vector<std::int64_t>& at_steps, const std::string& scheme = "explicit") {
  const Scene s = dense_scene(1, scheme);
  Reference r{dense_simulation(s), {}, 0, 0};
  r.summary = r.sim.run({}, [&](const Simulation& sim) {
    for (std::int64_t k : at_steps)
      if (sim.steps() == k) {
        write_checkpoint(temp("ckpt-" + std::to_string(k)), sim);
        for (const Vec3& h : sim.pairs().history) r.history_pairs_at_checkpoint += h != Vec3::Zero();
        r.builds_at_checkpoint = sim.pairs().builds;
      }
  });
  return r;
}

TEST(Checkpoint, ResumedRunGivesTheSameBits) {
  // 3001: mid-window, mid-list; 7000: after the first snapshot and many rebuilds.
  const Reference ref = reference_run({3001, 7000});
  ASSERT_GT(ref.history_pairs_at_checkpoint, 20);  // tangential history is really carried
  ASSERT_GT(ref.builds_at_checkpoint, 5);
  for (std::int64_t k : {3001, 7000}) {
    Simulation b = read_checkpoint(temp("ckpt-" + std::to_string(k)), dense_scene(1));
    EXPECT_EQ(b.steps(), k);
    const RunSummary sb = b.run();
    expect_same_records(ref.sim, b);
    EXPECT_EQ(ref.summary.steps, sb.steps);
    EXPECT_EQ(ref.summary.stop_reason, sb.stop_reason);
    EXPECT_EQ(ref.summary.list_builds, sb.list_builds);  // rebuilt at the same steps
    EXPECT_EQ(ref.summary.last_window_displacement_d, sb.last_window_displacement_d);
  }
}

std::string refusal(const std::string& path, const Scene& s);  // below: read_checkpoint's message

// At 1 µm most listed pairs are far ones, many across the periodic faces: their list (kept
// with one-byte shift codes, stored as metres) must come back exactly, and the run with it.
TEST(Checkpoint, AFineBedsFarPairsComeBackExactly) {
  const Scene s = testing::resolved_scene(
      "particles: {diameter_m: 1.0e-6, count: 300}\nbox: {width_diameters: 6}\n"
      "initial: {porosity: 0.7}\nend: {max_time_s: 5.0e-8}\n",
      {});
  const std::string path = temp("fine.ckpt");
  PairList at_checkpoint;
  Simulation a(s, initial_column(s));
  a.run({}, [&](const Simulation& sim) {
    if (sim.steps() != 4000) return;
    write_checkpoint(path, sim);
    at_checkpoint = sim.pairs();
  });
  Simulation b = read_checkpoint(path, s);
  ASSERT_GT(at_checkpoint.far_size(), 5000u);
  EXPECT_EQ(b.pairs().far_start, at_checkpoint.far_start);
  EXPECT_EQ(b.pairs().far_j, at_checkpoint.far_j);
  EXPECT_EQ(b.pairs().far_image, at_checkpoint.far_image);
  EXPECT_EQ(b.pairs().far_middle, at_checkpoint.far_middle);  // derived at the read
  EXPECT_EQ(b.pairs().box_m, at_checkpoint.box_m);
  const auto& image = at_checkpoint.far_image;
  EXPECT_LT(std::count(image.begin(), image.end(), PairList::far_image_code(0, 0)),
            static_cast<std::ptrdiff_t>(image.size()));  // some entries cross a face
  b.run();  // the remaining ≈ 5 000 steps on those lists: the same bits as the unbroken run
  EXPECT_EQ(b.state_hash(), a.state_hash());
  // The far kernel relies on each row being sorted (a one-thread step starts a row at its
  // first partner above the particle): a row out of order is refused, naming the dataset.
  const std::string unsorted = temp("fine-unsorted.ckpt");
  std::filesystem::copy_file(path, unsorted, std::filesystem::copy_options::overwrite_existing);
  {
    const hid_t f = H5Fopen(unsorted.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t set = H5Dopen2(f, "/pairs/far_j", H5P_DEFAULT);
    std::vector<std::int32_t> j(at_checkpoint.far_j.size());
    H5Dread(set, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, j.data());
    std::swap(j[0], j[1]);  // particle 0's row has dozens of entries
    H5Dwrite(set, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, j.data());
    H5Dclose(set);
    H5Fclose(f);
  }
  finepack::reseal_file(unsorted);  // past the checksum, to the check of the rows
  const std::string m = refusal(unsorted, s);
  EXPECT_NE(m.find(": damaged checkpoint: /pairs/far_j: the row of particle 0 is not sorted"), std::string::npos) << m;
}

// A library user may checkpoint between runs, not only at a step boundary inside one.
TEST(Checkpoint, WrittenBetweenRunsItReadsBackAndContinuesAlike) {
  const Scene s = dense_scene(1);
  Simulation a = dense_simulation(s);
  a.run();
  const std::string path = temp("between-runs.ckpt");
  write_checkpoint(path, a);
  Simulation b = read_checkpoint(path, s);
  EXPECT_EQ(b.state_hash(), a.state_hash());
  a.run();  // each starts a new run of max_time_s from the same state
  b.run();
  expect_same_records(a, b);
}

// The force sums have a fixed order (engine/README.md), so a checkpoint written with one
// thread continues with two to the same bits (the last 1 600 steps: two threads are slow
// on a loaded two-core machine).
TEST(Checkpoint, ResumedWithTwoThreadsGivesTheSameBits) {
  const Reference ref = reference_run({9321});
  Simulation b = read_checkpoint(temp("ckpt-9321"), dense_scene(2));
  EXPECT_EQ(b.threads(), 2);
  b.run();
  expect_same_records(ref.sim, b);
}

// The implicit-dashpot stage reads per-pair coefficients the pair kernel leaves in the list:
// the checkpoint must carry whatever that integrator needs too.
TEST(Checkpoint, ResumedImplicitDashpotRunGivesTheSameBits) {
  const Reference ref = reference_run({5003}, "implicit_dashpot");
  Simulation b = read_checkpoint(temp("ckpt-5003"), dense_scene(1, "implicit_dashpot"));
  b.run();
  expect_same_records(ref.sim, b);
}

std::string refusal(const std::string& path, const Scene& s) {
  try {
    read_checkpoint(path, s);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string small_checkpoint(const std::string& name) {
  const Scene s = dense_scene(1);
  Simulation sim = dense_simulation(s);
  for (int k = 0; k < 50; ++k) sim.step();
  const std::string path = temp(name);
  write_checkpoint(path, sim);
  return path;
}

TEST(Checkpoint, AnotherSceneIsRefusedNamingTheKey) {
  const std::string path = small_checkpoint("other-scene.ckpt");
  const std::string m = refusal(path, testing::resolved_scene(
      "particles: {count: 300}\ninitial: {porosity: 0.7}\nend: {max_time_s: 0.006}\n"
      "output: {snapshot_times_s: [0.001, 0.004]}\n", {{"run.seed", "12"}}));
  EXPECT_NE(m.find(path + ": written for a different scene"), std::string::npos) << m;
  EXPECT_NE(m.find("seed: 11"), std::string::npos) << m;
  EXPECT_NE(m.find("seed: 12"), std::string::npos) << m;
  // Keys that cannot change the bits may differ.
  EXPECT_EQ(refusal(path, testing::resolved_scene(
                "particles: {count: 300}\ninitial: {porosity: 0.7}\nend: {max_time_s: 0.006}\n"
                "output: {snapshot_times_s: [0.001, 0.004]}\n",
                {{"run.seed", "11"}, {"run.threads", "2"}, {"run.checkpoint_interval_wall_s", "1.0"},
                 {"run.progress_interval_wall_s", "3.0"}})),
            "(accepted)");
}

void overwrite_string_attribute(const std::string& path, const char* name, const std::string& value) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Adelete(f, name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* p = value.c_str();
  H5Awrite(a, type, &p);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(f);
}

TEST(Checkpoint, AnotherBuildIsRefused) {
  const std::string path = small_checkpoint("other-build.ckpt");
  overwrite_string_attribute(path, "build", "packsim 0.0 deadbeef; gcc 1; Debug; -O0");
  finepack::reseal_file(path);  // as another build would have written it
  const std::string m = refusal(path, dense_scene(1));
  EXPECT_NE(m.find(path + ": written by another build of packsim"), std::string::npos) << m;
}

// A commit's sources, compiler, type and flags name the build: another build folder or a copy
// of the executable resumes the checkpoint. Uncommitted sources add the executable's hash.
TEST(Checkpoint, BuildIdentityIsTheCommitAndOptionsUnlessTheSourcesAreDirty) {
  const std::string exe = ::testing::TempDir() + "fake-packsim";
  { std::ofstream(exe) << "one build"; }
  const auto id = [&exe](const std::string& revision) {
    return build_identity("0.1", revision, "gcc 12", "Release", "-O3", exe);
  };
  EXPECT_EQ(id("abc1234"), "packsim 0.1 abc1234; gcc 12; Release; -O3");
  const std::string dirty = id("abc1234-dirty");
  EXPECT_NE(dirty.find("; executable fnv1a "), std::string::npos) << dirty;
  EXPECT_NE(id("unknown").find("; executable fnv1a "), std::string::npos);
  { std::ofstream(exe) << "another build"; }
  EXPECT_NE(id("abc1234-dirty"), dirty) << "dirty sources: another executable is another build";
  EXPECT_EQ(id("abc1234"), "packsim 0.1 abc1234; gcc 12; Release; -O3") << "a commit: the bytes do not matter";
  EXPECT_NE(id("abc1234"), build_identity("0.1", "abc1234", "gcc 12", "Release", "-O2", exe)) << "flags do";
}

TEST(Checkpoint, DamagedFilesAreRefusedNamingTheFileAndDataset) {
  const std::string path = small_checkpoint("damaged.ckpt");
  const Scene s = dense_scene(1);
  // 1. truncated to half its size
  const std::string cut = temp("truncated.ckpt");
  std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) / 2);
  std::string m = refusal(cut, s);
  EXPECT_EQ(m.rfind(cut + ": ", 0), 0u) << m;
  // 2. not HDF5 at all
  const std::string text = temp("text.ckpt");
  std::ofstream(text) << "particles: {count: 300}\n";
  m = refusal(text, s);
  EXPECT_NE(m.find(text + ": cannot open as an HDF5 checkpoint"), std::string::npos) << m;
  // 3. a pair index out of range
  const std::string bad = temp("bad-pair.ckpt");
  std::filesystem::copy_file(path, bad, std::filesystem::copy_options::overwrite_existing);
  {
    const hid_t f = H5Fopen(bad.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t set = H5Dopen2(f, "/pairs/j", H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    std::vector<std::int32_t> j(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    ASSERT_FALSE(j.empty());
    H5Dread(set, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, j.data());
    j.back() = 1000000;
    H5Dwrite(set, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, j.data());
    H5Sclose(space);
    H5Dclose(set);
    H5Fclose(f);
  }
  m = refusal(bad, s);  // the checksum finds the edit first
  EXPECT_NE(m.find(bad + ": damaged checkpoint: the data of dataset /pairs/j"), std::string::npos) << m;
  finepack::reseal_file(bad);  // as if written so: the structure check behind the seal
  m = refusal(bad, s);
  EXPECT_NE(m.find(bad + ": damaged checkpoint: /pairs: pair"), std::string::npos) << m;
  // 4. a dataset missing
  const std::string gone = temp("missing.ckpt");
  std::filesystem::copy_file(path, gone, std::filesystem::copy_options::overwrite_existing);
  {
    const hid_t f = H5Fopen(gone.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "/particles/torque", H5P_DEFAULT);
    H5Fclose(f);
  }
  finepack::reseal_file(gone);
  m = refusal(gone, s);
  EXPECT_NE(m.find(gone + ": damaged checkpoint: no dataset /particles/torque"), std::string::npos) << m;
}

TEST(Checkpoint, FailedWriteLeavesThePreviousOneIntact) {
  const std::string path = small_checkpoint("atomic.ckpt");
  const Scene s = dense_scene(1);
  const std::uint64_t before = read_checkpoint(path, s).state_hash();
  // A directory where the temporary file must go: the write fails before the rename.
  const std::string tmp = temporary_path_for(path);
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directory(tmp);
  Simulation sim = dense_simulation(s);
  for (int k = 0; k < 80; ++k) sim.step();
  EXPECT_THROW(write_checkpoint(path, sim), std::runtime_error);
  EXPECT_EQ(read_checkpoint(path, s).state_hash(), before);
  std::filesystem::remove_all(tmp);
  // A stale temporary file (a writer killed mid-write) is simply overwritten.
  std::ofstream(tmp) << "half a checkpoint";
  write_checkpoint(path, sim);
  EXPECT_EQ(read_checkpoint(path, s).state_hash(), sim.state_hash());
  EXPECT_FALSE(std::filesystem::exists(tmp));
}

// Each in a child process (death-test style "threadsafe": a fresh exec, no inherited state).
// Raise() delivers at once, so the repeat really arrives after the first signal was handled.
TEST(InterruptHandlerDeathTest, TheSameSignalTwiceAtOnceIsOneRequest) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        install_interrupt_handlers();
        std::raise(SIGTERM);
        std::raise(SIGTERM);  // as timeout(1) sends it: to the child, then to its group
        std::raise(SIGINT);
        std::exit(pending_interrupt() == SIGTERM ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(InterruptHandlerDeathTest, ASignalSecondsAfterTheFirstKillsAtOnce) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        install_interrupt_handlers();
        std::raise(SIGINT);
        std::this_thread::sleep_for(std::chrono::milliseconds(2100));
        std::raise(SIGINT);
        std::exit(0);
      },
      ::testing::KilledBySignal(SIGINT), "");
}

}  // namespace
}  // namespace packsim

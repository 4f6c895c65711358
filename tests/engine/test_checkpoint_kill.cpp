// The real packsim executable killed and resumed: SIGKILL at a random time after the first
// checkpoint exists, and SIGTERM (checkpoint, exit 4); the resumed run's final state_hash
// (HDF5 /provenance) equals that of a run that never stopped, the checkpoint is gone once
// the output is complete. Also: 1 and 2 threads give the same hash through the executable.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

extern char** environ;

namespace packsim {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

// 128 spheres of 1 mm, every law on, 0.05 s simulated (≈ 91 000 steps, 0.2–3 s wall on the
// machines seen), a checkpoint every 0.02 s of wall time: at 0.2 s (before) a run on a fast
// machine ended before its first checkpoint and three tests here failed.
std::vector<std::string> run_args(const std::string& out, bool resume, int threads = 1,
                                  const std::string& max_time_s = "0.05") {
  std::vector<std::string> a = {PACKSIM_EXE, "run", std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml",
                                "-o", out, "--quiet", "--set", "particles.count=128",
                                "--set", "end.max_time_s=" + max_time_s, "--set", "run.checkpoint_interval_wall_s=0.02",
                                "--threads", std::to_string(threads)};
  if (resume) a.push_back("--resume");
  return a;
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);  // summary line
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// Exit status, or 128 + signal.
int wait_for(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

int run_to_end(const std::vector<std::string>& args) { return wait_for(spawn(args)); }

std::string state_hash_of(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return "(no file " + path + ")";
  const hid_t a = H5Aopen_by_name(f, "/provenance", "state_hash", H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  char* value = nullptr;
  H5Aread(a, type, &value);
  std::string s = value ? value : "";
  H5free_memory(value);
  H5Tclose(type);
  H5Aclose(a);
  H5Fclose(f);
  return s;
}

// One folder per test process: ctest runs each test of this file in its own process, two at a
// time under -j2, and each process makes its own reference run (one output, one lock).
std::string dir() {
  const std::string d = ::testing::TempDir() + "/packsim_kill_" + std::to_string(::getpid());
  fs::create_directories(d);
  return d;
}

void remove_outputs(const std::string& out) {
  for (const std::string& p : {out, out + ".ckpt", out + ".ckpt.tmp", fs::path(out).replace_extension(".vtp").string()})
    fs::remove(p);
}

// The uninterrupted run, once for the whole file.
struct ReferenceRun {
  std::string hash;
  double wall_s = 0.0;
};
const ReferenceRun& reference() {
  static const ReferenceRun r = [] {
    ReferenceRun ref;
    const std::string out = dir() + "/reference.h5";
    remove_outputs(out);
    const auto t0 = clock_type::now();
    const int rc = run_to_end(run_args(out, false));
    ref.wall_s = std::chrono::duration<double>(clock_type::now() - t0).count();
    ref.hash = rc == 0 ? state_hash_of(out) : "(reference run failed: " + std::to_string(rc) + ")";
    return ref;
  }();
  return r;
}

// Waits (up to 60 s) until `path` exists or the process has ended; true if it exists.
bool wait_for_file(const std::string& path, pid_t pid) {
  const auto t0 = clock_type::now();
  while (!fs::exists(path)) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;  // ended (reaped) before
    if (clock_type::now() - t0 > std::chrono::seconds(60)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// A fresh run of `out`, returned once its first periodic checkpoint exists (-1 if none came).
pid_t start_until_first_checkpoint(const std::string& out) {
  remove_outputs(out);
  const pid_t pid = spawn(run_args(out, false));
  return pid > 0 && wait_for_file(out + ".ckpt", pid) ? pid : -1;
}

TEST(CheckpointKill, SigkillAtARandomTimeThenResumeGivesTheSameHash) {
  const ReferenceRun& ref = reference();
  ASSERT_EQ(ref.hash.size(), 16u) << ref.hash;
  const std::string out = dir() + "/killed.h5";
  remove_outputs(out);
  const pid_t pid = spawn(run_args(out, false));
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_file(out + ".ckpt", pid)) << "no checkpoint appeared";
  // A random point in the first 60 % of the remaining run: it may land in the middle of
  // a checkpoint write (the previous checkpoint must then be intact).
  std::random_device device;
  std::mt19937_64 rng(device());
  const double delay_s = std::uniform_real_distribution<double>(0.0, 0.6 * ref.wall_s)(rng);
  std::printf("[ killed ] after the first checkpoint + %.3f s (reference run %.2f s)\n", delay_s, ref.wall_s);
  std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  const int killed = wait_for(pid);
  if (killed != 128 + SIGKILL) {
    // Finished before the kill landed: nothing was interrupted, say so and still compare.
    std::printf("[ note   ] the run ended (status %d) before SIGKILL\n", killed);
  } else {
    EXPECT_FALSE(fs::exists(out)) << "a killed run left an output";
    EXPECT_TRUE(fs::exists(out + ".ckpt"));
  }
  ASSERT_EQ(run_to_end(run_args(out, true)), 0);
  EXPECT_EQ(state_hash_of(out), ref.hash);
  EXPECT_FALSE(fs::exists(out + ".ckpt")) << "the checkpoint outlived the output";
  EXPECT_FALSE(fs::exists(out + ".ckpt.tmp"));
}

TEST(CheckpointKill, SigtermWritesACheckpointExits4AndResumes) {
  const ReferenceRun& ref = reference();
  ASSERT_EQ(ref.hash.size(), 16u) << ref.hash;
  const std::string out = dir() + "/terminated.h5";
  const pid_t pid = start_until_first_checkpoint(out);
  ASSERT_GT(pid, 0) << "no checkpoint appeared";
  fs::remove(out + ".ckpt");  // the one left must be the signal's
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  ASSERT_EQ(wait_for(pid), 4);
  EXPECT_TRUE(fs::exists(out + ".ckpt"));
  EXPECT_FALSE(fs::exists(out));
  // Resumed twice over: interrupted again, then to the end.
  const pid_t again = spawn(run_args(out, true));
  std::this_thread::sleep_for(std::chrono::duration<double>(0.2 * ref.wall_s));
  kill(again, SIGINT);
  const int second = wait_for(again);
  EXPECT_TRUE(second == 4 || second == 0) << second;
  ASSERT_EQ(run_to_end(run_args(out, true)), 0);
  EXPECT_EQ(state_hash_of(out), ref.hash);
  EXPECT_FALSE(fs::exists(out + ".ckpt"));
}

// timeout(1) sends SIGTERM to its child and then to its process group, which holds the child:
// two signals close together. They are one request (checkpoint, exit 4), not an impatient
// second one (which would kill without a checkpoint). test_checkpoint checks the handler
// itself deterministically; this is the executable end to end.
TEST(CheckpointKill, TheSameSignalTwiceAtOnceIsOneRequest) {
  const std::string out = dir() + "/terminated_twice.h5";
  const pid_t pid = start_until_first_checkpoint(out);
  ASSERT_GT(pid, 0) << "no checkpoint appeared";
  fs::remove(out + ".ckpt");  // the one left must be the signal's
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  // 3 ms later: by then the first has been handled and the checkpoint is being written (a
  // few ms for these 128 spheres), when a handler that kills on the second signal loses it.
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  kill(pid, SIGTERM);  // may find the process already ended: then it proves nothing, harmlessly
  ASSERT_EQ(wait_for(pid), 4);
  EXPECT_TRUE(fs::exists(out + ".ckpt"));
  EXPECT_FALSE(fs::exists(out));
  ASSERT_EQ(run_to_end(run_args(out, true)), 0);
  EXPECT_EQ(state_hash_of(out), reference().hash);
}

// 0.003 s (5 500 steps): two threads are up to 20 times slower than one on a loaded two-core
// machine. (Test_checkpoint and test_determinism check the same on a dense, contact-rich bed.)
TEST(CheckpointKill, TwoThreadsGiveTheSameHashAsOne) {
  const std::string one = dir() + "/one_thread.h5", two = dir() + "/two_threads.h5";
  remove_outputs(one);
  remove_outputs(two);
  ASSERT_EQ(run_to_end(run_args(one, false, 1, "0.003")), 0);
  ASSERT_EQ(run_to_end(run_args(two, false, 2, "0.003")), 0);
  EXPECT_EQ(state_hash_of(one).size(), 16u);
  EXPECT_EQ(state_hash_of(two), state_hash_of(one));
}

TEST(CheckpointKill, ResumeRefusesAnotherSceneAndWritesNothing) {
  const std::string out = dir() + "/mismatch.h5";
  remove_outputs(out);
  const pid_t pid = spawn(run_args(out, false));
  ASSERT_TRUE(wait_for_file(out + ".ckpt", pid));
  kill(pid, SIGKILL);
  wait_for(pid);
  std::vector<std::string> args = run_args(out, true);
  args.insert(args.end(), {"--set", "run.seed=2"});
  args.insert(args.begin(), {"/bin/sh", "-c", "exec \"$0\" \"$@\" 2> " + out + ".err"});
  // posix_spawn through the shell only to catch stderr
  EXPECT_EQ(run_to_end(args), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(out + ".ckpt"));  // kept: the user decides
  std::FILE* f = std::fopen((out + ".err").c_str(), "r");
  ASSERT_NE(f, nullptr);
  char buf[4096] = {0};
  std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_NE(std::string(buf).find(out + ".ckpt: written for a different scene"), std::string::npos) << buf;
}

}  // namespace
}  // namespace packsim

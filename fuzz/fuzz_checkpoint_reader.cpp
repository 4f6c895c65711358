// Byte flips into a valid checkpoint, through packsim's read_checkpoint: a libFuzzer entry
// point, and (built without FINEPACK_LIBFUZZER, as the main build does: the engine compiles
// with GCC only) a random driver of its own: fuzz_checkpoint_reader [--runs N] [--seed S]
// [--seconds T] feeds random flip lists and prints what became of them.
//
// At start-up the target runs a small scene 300 steps and writes its checkpoint (a checkpoint
// is tied to the build that wrote it, so the seed cannot be a file from elsewhere). Each input
// is a list of flips, 5 bytes each: a 32-bit little-endian offset (modulo the file's size) and
// an XOR mask (0 is taken as 1). The contract (engine/io/checkpoint.hpp): a changed
// file is refused with a SceneError naming it; the unchanged file (flips that cancel) resumes
// to the state that was written; an accepted state passes check_restored_state and steps on
// without fault. Any other exception, a crash, a hang, a leak or an open HDF5 identifier is a
// finding.
#include <hdf5.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "scene/initial_state.hpp"
#include "scene/resolve.hpp"
#include "io/restored_state.hpp"
#include "scene/scene.hpp"

namespace {

std::string temp_path() {
  const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return std::string(dir) + "/fuzz_checkpoint_reader." + std::to_string(getpid()) + ".ckpt";
}

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_checkpoint_reader: %s\n", what.c_str());
  std::abort();
}

struct Valid {
  packsim::Scene scene;
  std::vector<char> bytes;
  std::uint64_t hash = 0;
};

Valid* g_valid = nullptr;
long long g_refused = 0, g_resumed = 0;  // for the random driver's summary

// 64 spheres of 1 mm, every law on, a snapshot and time series samples taken.
Valid make_valid() {
  Valid v;
  v.scene = packsim::parse_scene("particles: {count: 64}\ninitial: {porosity: 0.7}\nend: {max_time_s: 0.01}\n"
                                 "output: {snapshot_times_s: [0.0001]}\nrun: {seed: 3}\n",
                                 {}, "fuzz scene");
  packsim::resolve_scene(v.scene);
  packsim::Simulation sim(v.scene, packsim::initial_column(v.scene));
  const std::string path = temp_path();
  struct Stop {};
  try {
    sim.run({}, [&](const packsim::Simulation& s) {
      if (s.steps() < 300) return;
      packsim::write_checkpoint(path, s);
      v.hash = s.state_hash();
      throw Stop{};
    });
  } catch (const Stop&) {
  }
  std::ifstream in(path, std::ios::binary);
  v.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  if (v.bytes.empty()) finding("could not write the seed checkpoint");
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_valid = new Valid(make_valid());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Valid& v = *g_valid;
  std::vector<char> b = v.bytes;
  for (std::size_t k = 0; k + 5 <= size && k < 5 * 64; k += 5) {
    std::uint32_t offset;
    std::memcpy(&offset, data + k, 4);
    b[offset % b.size()] ^= static_cast<char>(data[k + 4] ? data[k + 4] : 1);
  }
  const std::string path = temp_path();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  const bool changed = b != v.bytes;
  try {
    packsim::Simulation sim = packsim::read_checkpoint(path, v.scene);
    if (changed) finding("accepted a changed checkpoint");
    if (sim.state_hash() != v.hash) finding("the unchanged checkpoint resumed to another state");
    packsim::check_restored_state(sim, v.scene);
    for (int k = 0; k < 20; ++k) sim.step();
    ++g_resumed;
  } catch (const packsim::SceneError& e) {
    if (!changed) finding(std::string("refused the unchanged checkpoint: ") + e.what());
    if (std::string(e.what()).rfind(path + ": ", 0) != 0) finding(std::string("a refusal not naming the file: ") + e.what());
    ++g_refused;
  }
  std::remove(path.c_str());
  if (H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) != 0) finding("an HDF5 identifier was left open");
  return 0;
}

#ifndef FINEPACK_LIBFUZZER
#include <chrono>
#include <random>

int main(int argc, char** argv) {
  long long runs = 1000, seconds = 0;
  std::uint64_t seed = 1;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string flag = argv[k];
    const long long v = std::atoll(argv[k + 1]);
    if (flag == "--runs") runs = v;
    else if (flag == "--seed") seed = static_cast<std::uint64_t>(v);
    else if (flag == "--seconds") seconds = v;
    else finding("usage: fuzz_checkpoint_reader [--runs N] [--seed S] [--seconds T]");
  }
  LLVMFuzzerInitialize(&argc, &argv);
  std::mt19937_64 rng(seed);
  const auto t0 = std::chrono::steady_clock::now();
  long long done = 0;
  for (; seconds > 0 ? std::chrono::steady_clock::now() - t0 < std::chrono::seconds(seconds) : done < runs; ++done) {
    // 1 to 8 flips; every 16th input repeats its first flip (the pair cancels).
    std::vector<std::uint8_t> in(5 * (1 + rng() % 8));
    for (auto& b : in) b = static_cast<std::uint8_t>(rng());
    if (done % 16 == 0) in.insert(in.end(), in.begin(), in.begin() + 5);
    LLVMFuzzerTestOneInput(in.data(), in.size());
  }
  std::printf("fuzz_checkpoint_reader: %lld flip lists, seed %llu: %lld changed files refused, %lld unchanged "
              "(flips that cancel) resumed to the state written\n",
              done, static_cast<unsigned long long>(seed), g_refused, g_resumed);
  return 0;
}
#endif

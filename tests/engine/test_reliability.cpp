// Damaged checkpoints and the causes named on a stop: byte flips anywhere in a
// checkpoint are refused (the fuzz target fuzz/fuzz_checkpoint_reader does the same without
// end), flips in a dataset's data name it, and states that pass the checksum but no run could
// reach (edited, then resealed) are refused naming the dataset; an overlap stop in a scene
// without the normal force, or from overlapping initial positions, says so.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/file_integrity.hpp"
#include "scene/initial_state.hpp"
#include "scene/stability.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

namespace fs = std::filesystem;

// 300 spheres of 1 mm (as test_checkpoint), every law on.
Scene scene() {
  return testing::resolved_scene("particles: {count: 300}\ninitial: {porosity: 0.7}\nend: {max_time_s: 0.01}\n"
                                 "output: {snapshot_times_s: [0.0001]}\n",
                                 {{"run.seed", "11"}});
}

struct Valid {
  std::string path;
  std::vector<char> bytes;
  std::uint64_t hash = 0;
};

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void write_bytes(const std::string& path, const std::vector<char>& b) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(b.data(), static_cast<std::streamsize>(b.size()));
}

// A checkpoint written by run() 3000 steps in (time series and a snapshot taken), its bytes
// and its state hash.
Valid make_valid(const std::string& name) {
  Valid c;
  const Scene s = scene();
  c.path = ::testing::TempDir() + "/" + name;
  Simulation sim(s, initial_column(s));
  struct Stop {};
  try {
    sim.run({}, [&c](const Simulation& x) {
      if (x.steps() < 3000) return;
      write_checkpoint(c.path, x);
      c.hash = x.state_hash();
      throw Stop{};
    });
  } catch (const Stop&) {
  }
  c.bytes = read_bytes(c.path);
  return c;
}

// read_checkpoint's refusal, or "(accepted)".
std::string refusal(const std::string& path) {
  try {
    read_checkpoint(path, scene());
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

// File offset of a dataset's raw data.
std::uint64_t data_offset(const std::string& path, const char* dataset) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  const haddr_t at = H5Dget_offset(d);
  H5Dclose(d);
  H5Fclose(f);
  return at;
}

TEST(DamagedCheckpoint, EveryByteFlipIsRefused) {
  const Valid c = make_valid("flips.ckpt");
  ASSERT_EQ(refusal(c.path), "(accepted)");
  const std::string work = ::testing::TempDir() + "/flipped.ckpt";
  std::mt19937_64 rng(26);
  int refused = 0, tries = 300;
  for (int k = 0; k < tries; ++k) {
    std::vector<char> b = c.bytes;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int q = 0; q < flips; ++q) b[rng() % b.size()] ^= static_cast<char>(1u << (rng() % 8));
    write_bytes(work, b);
    const std::string m = refusal(work);
    if (b == c.bytes) {  // the flips cancelled: the file is the valid one
      EXPECT_EQ(m, "(accepted)");
      continue;
    }
    EXPECT_EQ(m.rfind(work + ": damaged checkpoint: ", 0), 0u) << "try " << k << ": " << m;
    refused += m != "(accepted)";
  }
  EXPECT_GT(refused, tries / 2);
  // A truncated and an extended file.
  std::vector<char> b(c.bytes.begin(), c.bytes.end() - 1);
  write_bytes(work, b);
  EXPECT_NE(refusal(work).find("truncated or extended"), std::string::npos) << refusal(work);
  b = c.bytes;
  b.push_back('\0');
  write_bytes(work, b);
  EXPECT_NE(refusal(work).find("truncated or extended"), std::string::npos) << refusal(work);
}

// Changes confined to the top bits of two 64-bit words: version 1's checksum (FNV-1a on
// words) let every pair of bit-63 flips through, and pairs in the top byte often; every such
// pair must be refused now.
TEST(DamagedCheckpoint, TopBitFlipsInTwoWordsAreRefused) {
  const Valid c = make_valid("topbits.ckpt");
  const std::size_t userblock = std::stoul(std::string(c.bytes.data()).substr(std::string(c.bytes.data()).find("userblock ") + 10));
  const std::string work = ::testing::TempDir() + "/topbits-flipped.ckpt";
  std::mt19937_64 rng(63);
  const std::size_t words = (c.bytes.size() - userblock) / 8;
  for (int k = 0; k < 40; ++k) {
    std::vector<char> b = c.bytes;
    const std::size_t w1 = rng() % words, w2 = (w1 + 1 + rng() % (words - 1)) % words;
    const char mask = static_cast<char>(k < 20 ? 0x80 : 0x40 + 0x80 * (k % 2));
    b[userblock + 8 * w1 + 7] ^= mask;
    b[userblock + 8 * w2 + 7] ^= mask;
    write_bytes(work, b);
    EXPECT_EQ(refusal(work).rfind(work + ": damaged checkpoint: ", 0), 0u) << "words " << w1 << ", " << w2;
  }
}

// A packing sealed by version 1 (fuzz/make_corpus.sh, 2026-12) still verifies, and a flip
// in it is still found.
TEST(SealedFile, VersionOneFilesStillVerify) {
  const std::string v1 = std::string(PACKSIM_SOURCE_DIR) + "/tests/engine/data/sealed_v1_packsim_16.h5";
  std::vector<char> b = read_bytes(v1);
  ASSERT_EQ(std::string(b.data(), 21), "finepack-integrity 1\n");
  EXPECT_EQ(finepack::verify_sealed(v1), finepack::Seal::sealed);
  b[b.size() - 100] ^= 0x01;
  const std::string work = ::testing::TempDir() + "/v1-flipped.h5";
  write_bytes(work, b);
  EXPECT_THROW(finepack::verify_sealed(work), finepack::IntegrityError);
}

TEST(DamagedCheckpoint, AFlipInADatasetsDataNamesIt) {
  const Valid c = make_valid("named.ckpt");
  for (const char* dataset : {"/particles/mass", "/particles/angular_velocity", "/pairs/history"}) {
    std::vector<char> b = c.bytes;
    b[data_offset(c.path, dataset) + 5] ^= 0x10;
    const std::string work = ::testing::TempDir() + "/named-flipped.ckpt";
    write_bytes(work, b);
    const std::string m = refusal(work);
    EXPECT_NE(m.find(std::string("the data of dataset ") + dataset), std::string::npos) << m;
  }
}

// Edits through HDF5, resealed: the state check behind the seal must refuse them.
void edit_doubles(const std::string& path, const char* dataset, const std::function<void(std::vector<double>&)>& f) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t d = H5Dopen2(file, dataset, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  EXPECT_FALSE(v.empty()) << dataset;  // an edit that cannot miss (the indices used are small)
  if (!v.empty()) f(v);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(file);
  finepack::reseal_file(path);
}

TEST(DamagedCheckpoint, ImpossibleStatesBehindAValidSealAreRefused) {
  const Valid c = make_valid("states.ckpt");
  struct Case {
    const char* dataset;
    std::function<void(std::vector<double>&)> edit;
    const char* expect;
  };
  const double nan = std::nan("");
  const std::vector<Case> cases = {
      {"/particles/angular_velocity", [nan](auto& v) { v[7] = nan; }, "/particles/angular_velocity: row 2 is not finite"},
      {"/particles/velocity", [](auto& v) { v[0] = INFINITY; }, "/particles/velocity: row 0 is not finite"},
      {"/particles/mass", [](auto& v) { v[4] *= 1.0 + 1e-15; }, "/particles/mass: row 4 does not match"},
      {"/particles/inv_mass", [](auto& v) { v[9] *= 2.0; }, "/particles/inv_mass: row 9"},
      {"/particles/inv_inertia", [](auto& v) { v[1] *= 0.5; }, "/particles/inv_inertia: row 1"},
      {"/particles/radius", [](auto& v) { v[3] *= 1.01; }, "/particles/radius: row 3 is"},
      {"/particles/position", [](auto& v) { v[3 * 5] += 1.0; }, "/particles/position: row 5"},
      {"/particles/position", [](auto& v) { v[3 * 6 + 2] = -1.0; }, "/particles/position: row 6"},
      {"/pairs/history", [nan](auto& v) { v[0] = nan; }, "/pairs/history: row 0 is not finite"},
      {"/floor_history", [nan](auto& v) { v[2] = nan; }, "/floor_history: row 0 is not finite"},
      {"/timeseries/kinetic_energy", [](auto& v) { v[0] = -1.0; }, "/timeseries/kinetic_energy: row 0"},
      {"/timeseries/time", [](auto& v) { v.back() = 1e306; }, "/timeseries/time"},
  };
  for (const Case& k : cases) {
    const std::string work = ::testing::TempDir() + "/state-edit.ckpt";
    write_bytes(work, c.bytes);
    edit_doubles(work, k.dataset, k.edit);
    const std::string m = refusal(work);
    EXPECT_NE(m.find(work + ": damaged checkpoint: "), std::string::npos) << k.dataset << ": " << m;
    EXPECT_NE(m.find(k.expect), std::string::npos) << k.dataset << ": " << m;
  }
  // The unedited file, resealed, is still accepted with its state: the check is not blind.
  const std::string work = ::testing::TempDir() + "/state-resealed.ckpt";
  write_bytes(work, c.bytes);
  finepack::reseal_file(work);
  EXPECT_EQ(read_checkpoint(work, scene()).state_hash(), c.hash);
}

void edit_ints(const std::string& path, const char* dataset, const std::function<void(std::vector<std::int32_t>&)>& f) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t d = H5Dopen2(file, dataset, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<std::int32_t> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  EXPECT_GT(v.size(), 2u) << dataset;
  if (v.size() > 2) f(v);
  H5Dwrite(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(file);
  finepack::reseal_file(path);
}

// Careful edits, each consistent with the checks above (a moved centre with its list
// reference, a radius with its mass, 1/m and 1/I): still no run of this scene reaches them.
TEST(DamagedCheckpoint, ConsistentlyEditedImpossibleStatesAreRefused) {
  const Valid c = make_valid("consistent.ckpt");
  const Scene s = scene();
  const double L = s.width_diameters * s.diameter_m;
  const std::string work = ::testing::TempDir() + "/consistent-edit.ckpt";
  const auto expect_refused = [&](const std::string& what, const std::string& expect) {
    const std::string m = refusal(work);
    EXPECT_NE(m.find(work + ": damaged checkpoint: "), std::string::npos) << what << ": " << m;
    EXPECT_NE(m.find(expect), std::string::npos) << what << ": " << m;
  };
  const auto move_up = [&](int i, const std::function<double(double)>& z) {
    write_bytes(work, c.bytes);
    for (const char* set : {"/particles/position", "/pairs/reference_position"})
      edit_doubles(work, set, [&](auto& v) { v[3 * i + 2] = z(v[3 * i + 2]); });
  };
  move_up(5, [](double z) { return z + 1.0; });
  expect_refused("1 m above the column", "/particles/position: row 5 lies at z = 1.00");
  move_up(5, [](double) { return 1e200; });
  expect_refused("z = 1e200 m", "/particles/position: row 5 lies at z = 1");
  {  // a radius 1 % larger, with the mass, 1/m and 1/I the engine gives it
    write_bytes(work, c.bytes);
    Particles one;
    double r = 0.0;
    edit_doubles(work, "/particles/radius", [&](auto& v) { r = v[3] *= 1.01; });
    one.add(Vec3::Zero(), r, s.material.density_kg_m3);
    edit_doubles(work, "/particles/mass", [&](auto& v) { v[3] = one.mass[0]; });
    edit_doubles(work, "/particles/inv_mass", [&](auto& v) { v[3] = one.inv_mass[0]; });
    edit_doubles(work, "/particles/inv_inertia", [&](auto& v) { v[3] = one.inv_inertia[0]; });
    expect_refused("radius with its mass", "/particles/radius: row 3 is");
  }
  for (const double shift : {0.37 * L, std::nan(""), 2.0 * L}) {
    write_bytes(work, c.bytes);
    edit_doubles(work, "/pairs/shift_x", [&](auto& v) { v[0] = shift; });
    expect_refused("shift " + std::to_string(shift), "/pairs/shift_x: row 0 is not -L, 0 or L");
  }
  write_bytes(work, c.bytes);
  edit_doubles(work, "/pairs/shift_y", [&](auto& v) { v[1] = -0.5 * L; });
  expect_refused("shift_y", "/pairs/shift_y: row 1 is not -L, 0 or L");
  // A pair entry moved to another pair (in range: the loader's range check passes it).
  write_bytes(work, c.bytes);
  edit_ints(work, "/pairs/entry", [](auto& v) { v[1] = v[1] == 0 ? 1 : v[1] - 1; });
  expect_refused("entry moved", "/pairs/entry: row 1");
  write_bytes(work, c.bytes);
  edit_ints(work, "/pairs/entry", [](auto& v) { std::swap(v[0], v[1]); });
  expect_refused("entries swapped", "/pairs/entry: row");
}

// A checkpoint path that is not a regular file: refused at once (an endless device behind a
// link filled the memory; a folder threw basic_filebuf::underflow).
TEST(DamagedCheckpoint, APathThatIsNotARegularFileIsRefused) {
  const std::string dir = ::testing::TempDir() + "/ckpt-folder.ckpt";
  fs::remove_all(dir);
  fs::create_directory(dir);
  EXPECT_NE(refusal(dir).find("is a folder"), std::string::npos) << refusal(dir);
  const std::string fifo = ::testing::TempDir() + "/ckpt-fifo", link = ::testing::TempDir() + "/ckpt-link.ckpt";
  fs::remove(fifo);
  fs::remove(link);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_symlink(fifo, link);
  EXPECT_NE(refusal(link).find("is a FIFO"), std::string::npos) << refusal(link);
  if (::geteuid() == 0) {  // a zero device of our own (never the system's)
    const std::string zero = ::testing::TempDir() + "/ckpt-zero", zlink = ::testing::TempDir() + "/ckpt-zlink.ckpt";
    fs::remove(zero);
    fs::remove(zlink);
    ASSERT_EQ(::mknod(zero.c_str(), S_IFCHR | 0644, makedev(1, 5)), 0);
    fs::create_symlink(zero, zlink);
    EXPECT_NE(refusal(zlink).find("is a character device"), std::string::npos) << refusal(zlink);
    fs::remove(zero);
  }
}

TEST(DamagedCheckpoint, AnUnsealedCheckpointIsRefused) {
  const Valid c = make_valid("unsealed.ckpt");
  // The HDF5 part alone (what an older packsim wrote): no integrity header.
  const std::size_t userblock = std::stoul(std::string(c.bytes.data()).substr(std::string(c.bytes.data()).find("userblock ") + 10));
  const std::vector<char> b(c.bytes.begin() + static_cast<std::ptrdiff_t>(userblock), c.bytes.end());
  const std::string work = ::testing::TempDir() + "/unsealed-hdf5.ckpt";
  write_bytes(work, b);
  EXPECT_NE(refusal(work).find("it has no integrity header"), std::string::npos) << refusal(work);
}

// ---- the cause named on an overlap stop ----

std::string instability(const Scene& s, const Particles& p, int steps) {
  try {
    Simulation sim(s, p);
    for (int k = 0; k < steps; ++k) sim.step();
  } catch (const InstabilityError& e) {
    return e.what();
  }
  return "(no stop)";
}

TEST(StopCause, NormalForceOffIsNamed) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-3, "time_step: {value_s: 1.0e-6}\n"));
  Particles p;
  p.add(Vec3(0.004, 0.005, 0.005), 0.5e-3, s.material.density_kg_m3, Vec3(1, 0, 0));
  p.add(Vec3(0.006, 0.005, 0.005), 0.5e-3, s.material.density_kg_m3, Vec3(-1, 0, 0));
  const std::string m = instability(s, p, 2000);
  EXPECT_NE(m.find("forces.particle.normal is false"), std::string::npos) << m;
  EXPECT_EQ(m.find("time step is too large"), std::string::npos) << m;
}

TEST(StopCause, InitialOverlapIsNamed) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-3, "time_step: {value_s: 1.0e-8}\n"),
                                          {{"forces.particle.normal", "true"}});
  Particles p;  // centres 0.5 R apart: an overlap of 1.5 R, beyond the guard from the start
  p.add(Vec3(0.005, 0.005, 0.005), 0.5e-3, s.material.density_kg_m3);
  p.add(Vec3(0.00525, 0.005, 0.005), 0.5e-3, s.material.density_kg_m3);
  const std::string m = instability(s, p, 10);
  EXPECT_NE(m.find("initial positions already overlap"), std::string::npos) << m;
}

}  // namespace
}  // namespace packsim

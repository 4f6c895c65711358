// Hostile scene input: every case is refused with a message that names the culprit
// (the full key path, the --set argument or the file); through the executable, exit status 2
// and no output. Also the resource guard. The cases are tables; the test prints their count.
//
// Design kept: a key that is absent takes its default (scenes/paper.yaml, engine/README.md),
// so a scene file lists only what differs. A file with no keys at all is refused (truncated
// or the wrong file), `{}` asks for every default explicitly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scene/resolve.hpp"
#include "scene/resources.hpp"
#include "scene/scene.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

struct Case {
  const char* yaml;
  const char* culprit;  // the message must contain "scene: <culprit>: "
};

std::string message_of(const std::string& yaml, const std::vector<Override>& sets = {}) {
  try {
    Scene s = parse_scene(yaml, sets);
    resolve_scene(s);
    check_resources(s);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

int g_cases = 0;  // counted as they run, printed by the last test

void expect_named(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    ++g_cases;
    const std::string m = message_of(c.yaml);
    EXPECT_NE(m.find(std::string("scene: ") + c.culprit + ": "), std::string::npos)
        << "input:\n" << c.yaml << "\nmessage: " << m;
  }
}

TEST(SceneHostile, WrongTypes) {
  expect_named({
      {"particles: {count: abc}\n", "particles.count"},
      {"particles: {count: 10.5}\n", "particles.count"},
      {"particles: {count: [1, 2]}\n", "particles.count"},
      {"particles: {count: ~}\n", "particles.count"},
      {"particles: {count: 1e9}\n", "particles.count"},
      {"particles: {diameter_m: {value: 1}}\n", "particles.diameter_m"},
      {"particles: {diameter_m: 0x10}\n", "particles.diameter_m"},
      {"material: {density_kg_m3: heavy}\n", "material.density_kg_m3"},
      {"material: {poisson_ratio: true}\n", "material.poisson_ratio"},
      {"material: {youngs_modulus_pa: 1e400}\n", "material.youngs_modulus_pa"},
      {"material: 3\n", "material"},
      {"material: [density_kg_m3]\n", "material"},
      {"box: {floor: 1}\n", "box.floor"},
      {"box: {floor: maybe}\n", "box.floor"},
      {"forces: {particle: {normal: [true]}}\n", "forces.particle.normal"},
      {"forces: {dashpot_tension: 3}\n", "forces.dashpot_tension"},
      {"integrator: {scheme: rk4}\n", "integrator.scheme"},
      {"output: {snapshot_times_s: 0.1}\n", "output.snapshot_times_s"},
      {"output: {snapshot_times_s: [0.1, abc]}\n", "output.snapshot_times_s[1]"},
      {"time_step: {value_s: soon}\n", "time_step.value_s"},
      {"time_step: {value_s: [auto]}\n", "time_step.value_s"},
      {"run: {seed: -1}\n", "run.seed"},
      {"run: {threads: two}\n", "run.threads"},
      {"run: {checkpoint_interval_wall_s: often}\n", "run.checkpoint_interval_wall_s"},
      {"run: {allow_huge: sure}\n", "run.allow_huge"},
  });
}

TEST(SceneHostile, UnknownAndDuplicateKeys) {
  expect_named({
      {"colour: red\n", "colour"},
      {"material: {poison_ratio: 0.3}\n", "material.poison_ratio"},
      {"forces: {floor: {sticky: true}}\n", "forces.floor.sticky"},
      {"particles: {count: 10, count: 20}\n", "particles.count"},
      {"particles: {count: 10}\nparticles: {diameter_m: 1e-4}\n", "particles"},
      {"? [a, b]\n: 1\n", "(top level)"},
  });
  ++g_cases;
  EXPECT_EQ(message_of("", {{"particles.colour", "red"}}), "--set particles.colour: unknown key");
  ++g_cases;
  EXPECT_EQ(message_of("", {{"material", "3"}}), "--set material: is a section, not a key");
}

TEST(SceneHostile, OutOfPhysicalRange) {
  expect_named({
      {"particles: {diameter_m: -1e-3}\n", "particles.diameter_m"},
      {"particles: {diameter_m: 0}\n", "particles.diameter_m"},
      {"particles: {count: 0}\n", "particles.count"},
      {"particles: {count: 1000000000}\n", "particles.count"},
      {"initial: {porosity: 1.0}\n", "initial.porosity"},
      {"initial: {porosity: 1.5}\n", "initial.porosity"},
      {"material: {poisson_ratio: 0.5}\n", "material.poisson_ratio"},
      {"material: {poisson_ratio: -0.1}\n", "material.poisson_ratio"},
      {"material: {density_kg_m3: 0}\n", "material.density_kg_m3"},
      {"material: {density_kg_m3: -2500}\n", "material.density_kg_m3"},
      {"material: {youngs_modulus_pa: 0}\n", "material.youngs_modulus_pa"},
      {"material: {hamaker_j: -1e-20}\n", "material.hamaker_j"},
      {"material: {sliding_friction: -0.3}\n", "material.sliding_friction"},
      {"material: {min_separation_m: 0}\n", "material.min_separation_m"},
      {"box: {width_diameters: 0}\n", "box.width_diameters"},
      {"box: {width_diameters: 2}\n", "box.width_diameters"},  // narrower than twice the reach
      {"forces: {gravity_m_s2: 0}\n", "forces.gravity_m_s2"},
      {"neighbour: {skin_diameters: 0}\n", "neighbour.skin_diameters"},
      {"output: {snapshot_times_s: [0.1, -1]}\n", "output.snapshot_times_s[1]"},
      {"output: {snapshot_times_s: [0.2, 0.1]}\n", "output.snapshot_times_s"},
      {"run: {checkpoint_interval_wall_s: -1}\n", "run.checkpoint_interval_wall_s"},
      {"run: {threads: 0}\n", "run.threads"},
  });
}

TEST(SceneHostile, NanAndInfinity) {
  expect_named({
      {"material: {youngs_modulus_pa: .nan}\n", "material.youngs_modulus_pa"},
      {"material: {poisson_ratio: .NaN}\n", "material.poisson_ratio"},
      {"particles: {diameter_m: .nan}\n", "particles.diameter_m"},
      {"end: {max_time_s: .inf}\n", "end.max_time_s"},
      {"forces: {gravity_m_s2: -.inf}\n", "forces.gravity_m_s2"},
      {"time_step: {value_s: .inf}\n", "time_step.value_s"},
      {"output: {snapshot_times_s: [.nan]}\n", "output.snapshot_times_s[0]"},
  });
}

// ---- whole files, through load_scene ----

std::string temp(const std::string& name) { return ::testing::TempDir() + "/hostile_" + name; }

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = temp(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string load_message(const std::string& path) {
  try {
    load_scene(path);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string paper_text() {
  std::ifstream in(std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml", std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct FileCase {
  std::string name, bytes, expected;  // the message must start with "<path>: " + expected,
                                      // or contain "scene: <expected>: " for key messages
};

std::vector<FileCase> file_cases() {
  std::string binary = "\x89HDF\r\n\x1a\n";
  binary.append(std::string("\0\0\0\0\x08\x08\0\x04\0\x10\0\0\0\0\0", 15));
  for (int k = 0; k < 256; ++k) binary.push_back(static_cast<char>((k * 37) & 0xff));
  const std::string paper = paper_text();
  return {
      {"list.yaml", "- a\n- b\n", "expected a mapping of sections at the top level"},
      {"scalar.yaml", "hello\n", "expected a mapping of sections at the top level"},
      {"empty.yaml", "", "the scene file is empty"},
      {"blank.yaml", "\n   \n# only a comment\n---\n", "the scene file is empty"},
      {"binary.yaml", binary, "not valid YAML"},
      {"nul.yaml", std::string("particles: {count: 10}\0garbage", 31), "not valid YAML"},
      {"unclosed.yaml", "particles: {count: 10\n", "not valid YAML"},
      {"tabs.yaml", "particles:\n\tcount: 10\n", "not valid YAML"},
      // paper.yaml cut mid-number and mid-key: the key in question is named
      {"cut_number.yaml", paper.substr(0, paper.find("1.0e7") + 4), "material.youngs_modulus_pa"},
      {"cut_key.yaml", paper.substr(0, paper.find("density_kg_m3") + 7), "material"},
  };
}

TEST(SceneHostile, BadFilesNameTheFile) {
  for (const FileCase& c : file_cases()) {
    ++g_cases;
    const std::string path = write_file(c.name, c.bytes);
    const std::string m = load_message(path);
    const bool names = m.rfind(path + ": " + c.expected, 0) == 0 || m.find("scene: " + c.expected + ": ") != std::string::npos;
    EXPECT_TRUE(names) << c.name << ": " << m;
    for (char ch : m) EXPECT_GE(static_cast<unsigned char>(ch), 0x20u) << c.name << ": control byte in " << m;
  }
  ++g_cases;
  EXPECT_EQ(load_message(temp("does_not_exist.yaml")), temp("does_not_exist.yaml") + ": cannot read the scene file");
  ++g_cases;
  const std::string d = temp("a_directory");
  std::filesystem::create_directories(d);
  EXPECT_EQ(load_message(d), d + ": is a directory, not a scene file");
  // `{}` is the explicit all-defaults scene.
  EXPECT_EQ(load_message(write_file("braces.yaml", "{}\n")), "(no error)");
}

// ---- resource guard ----

TEST(SceneHostile, ResourceGuardRefusesAbsurdRunsWithAnEstimate) {
  // Steps: 1e6 s of 1 mm at dt = 5.5e-7 s is 1.8e12 steps.
  ++g_cases;
  std::string m = message_of("end: {max_time_s: 1.0e6}\n");
  EXPECT_NE(m.find("scene: end.max_time_s: "), std::string::npos) << m;
  EXPECT_NE(m.find("steps, more than the guard's 1e+12"), std::string::npos) << m;
  EXPECT_EQ(message_of("end: {max_time_s: 1.0e6}\nrun: {allow_huge: true}\n"), "(no error)");
  // Memory: a time-series sample every step for 9e10 steps (≈ 8 TiB) is more than any
  // machine this runs on; the message names the key behind it.
  ++g_cases;
  m = message_of("end: {max_time_s: 5.0e4}\noutput: {timeseries_interval_s: 1.0e-12}\n");
  EXPECT_NE(m.find("scene: output.timeseries_interval_s: the run would need about"), std::string::npos) << m;
  EXPECT_NE(m.find("TiB of memory"), std::string::npos) << m;
  // N = 1e7 at 1 µm (67 listed pairs per particle, ≈ 64 GB by the fit of measured peaks)
  // against 16 GiB of memory.
  ++g_cases;
  Scene s = parse_scene("particles: {count: 10000000, diameter_m: 1.0e-6}\nend: {max_time_s: 0.01}\n");
  resolve_scene(s);
  const ResourceEstimate e = estimate_resources(s);
  EXPECT_NEAR(e.pairs_per_particle, 67.0, 2.0);
  EXPECT_GT(e.memory_bytes, 3e10);
  try {
    check_resources(s, 16.0 * (1ull << 30));
    ADD_FAILURE() << "not refused";
  } catch (const SceneError& err) {
    EXPECT_NE(std::string(err.what()).find("scene: particles.count: the run would need about"), std::string::npos)
        << err.what();
  }
  // The paper scene fits anywhere: about 4 MB.
  Scene paper = parse_scene("");
  resolve_scene(paper);
  EXPECT_LT(estimate_resources(paper).memory_bytes, 1e7);
  EXPECT_NO_THROW(check_resources(paper, 1e9));
}

// ---- through the executable: status 2, nothing written ----

TEST(SceneHostile, ExecutableExitsWith2AndWritesNothing) {
  const std::string dir = ::testing::TempDir();
  struct Run { std::string scene, sets, expected; };
  const std::vector<Run> runs = {
      {write_file("exe_empty.yaml", ""), "", "the scene file is empty"},
      {write_file("exe_binary.yaml", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10)), "", "not valid YAML"},
      {temp("exe_missing.yaml"), "", "cannot read the scene file"},
      {write_file("exe_list.yaml", "- 1\n"), "", "expected a mapping"},
      {std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml", "--set particles.count=1000000000",
       "scene: particles.count: must be in [1, 10000000]"},
      {std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml", "--set end.max_time_s=1e6",
       "scene: end.max_time_s: "},
      {std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml",
       "--set end.max_time_s=5e4 --set output.timeseries_interval_s=1e-12",
       "scene: output.timeseries_interval_s: the run would need about"},
  };
  for (const Run& r : runs) {
    ++g_cases;
    const std::string out = dir + "/hostile_out.h5";
    std::remove(out.c_str());
    const std::string cmd = std::string(PACKSIM_EXE) + " run " + r.scene + " -o " + out + " " + r.sets +
                            " --quiet 2> " + dir + "/hostile.err";
    EXPECT_EQ(testing::run_command(cmd), 2) << cmd;
    EXPECT_NE(access(out.c_str(), F_OK), 0) << cmd;
    EXPECT_NE(access((out + ".ckpt").c_str(), F_OK), 0) << cmd;
    std::ifstream err(dir + "/hostile.err");
    const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find(r.expected), std::string::npos) << cmd << "\n" << text;
  }
}

// Prints how many cases ran (all of them when the whole file runs in one process).
class CountCases : public ::testing::Environment {
 public:
  void TearDown() override {
    if (g_cases > 0) std::printf("[ count    ] %d hostile scene-input cases ran\n", g_cases);
  }
};
const auto* const g_count_env = ::testing::AddGlobalTestEnvironment(new CountCases);

}  // namespace
}  // namespace packsim

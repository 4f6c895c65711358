// Scene keys: parsing, every kind of bad input (library and executable), resolution, limits.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "scene/resolve.hpp"
#include "scene/scene.hpp"
#include "test_support.hpp"
#include "forces/van_der_waals.hpp"
#include "scene/time_step.hpp"

namespace packsim {
namespace {

std::string message_of(const std::string& yaml, const std::vector<Override>& sets = {}) {
  try {
    parse_scene(yaml, sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string paper_path() { return std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml"; }

TEST(Scene, PaperSceneParsesWithTheDocumentedValues) {
  const Scene s = load_scene(paper_path());
  EXPECT_EQ(s.count, 1024);
  EXPECT_EQ(s.diameter_m, 1e-3);
  EXPECT_EQ(s.material.poisson_ratio, 0.29);
  EXPECT_FALSE(s.time_step_s.has_value());  // auto
  EXPECT_FALSE(s.dashpot_clip);
  EXPECT_TRUE(s.snapshot_times_s.empty());
}

TEST(Scene, UnknownKeyNamesTheFullPath) {
  EXPECT_EQ(message_of("material:\n  poison_ratio: 0.3\n"), "scene: material.poison_ratio: unknown key");
  EXPECT_EQ(message_of("forces:\n  floor:\n    sticky: true\n"), "scene: forces.floor.sticky: unknown key");
  EXPECT_EQ(message_of("colour: red\n"), "scene: colour: unknown key");
}

TEST(Scene, WrongTypeNamesTheKeyAndTheValue) {
  EXPECT_EQ(message_of("particles:\n  count: abc\n"), "scene: particles.count: expected an integer, got 'abc'");
  EXPECT_EQ(message_of("particles:\n  count: 10.5\n"), "scene: particles.count: expected an integer, got '10.5'");
  EXPECT_EQ(message_of("box:\n  floor: maybe\n"), "scene: box.floor: expected true or false, got 'maybe'");
  EXPECT_EQ(message_of("material:\n  density_kg_m3: heavy\n"),
            "scene: material.density_kg_m3: expected a number, got 'heavy'");
  EXPECT_EQ(message_of("material: 3\n"), "scene: material: expected a mapping of keys, got '3'");
  EXPECT_EQ(message_of("forces:\n  dashpot_tension: sometimes\n"),
            "scene: forces.dashpot_tension: expected one of allow | clip, got 'sometimes'");
  EXPECT_EQ(message_of("output:\n  snapshot_times_s: 0.1\n"),
            "scene: output.snapshot_times_s: expected a list of times, got 0.1");
  EXPECT_EQ(message_of("time_step:\n  value_s: soon\n"),
            "scene: time_step.value_s: expected a number or auto, got 'soon'");
}

TEST(Scene, OutOfRangeNamesTheRange) {
  EXPECT_EQ(message_of("material:\n  poisson_ratio: 0.7\n"),
            "scene: material.poisson_ratio: must be in [0, 0.5), got 0.7");
  EXPECT_EQ(message_of("material:\n  density_kg_m3: 0\n"),
            "scene: material.density_kg_m3: must be in (0, 1e5], got 0");
  EXPECT_EQ(message_of("initial:\n  porosity: 1.0\n"), "scene: initial.porosity: must be in [0.5, 1), got 1.0");
  EXPECT_EQ(message_of("particles:\n  diameter_m: -1e-3\n"),
            "scene: particles.diameter_m: must be in [1e-9, 1], got -1e-3");
  EXPECT_EQ(message_of("particles:\n  count: 0\n"), "scene: particles.count: must be in [1, 10000000], got 0");
  EXPECT_EQ(message_of("output:\n  snapshot_times_s: [0.2, 0.1]\n"),
            "scene: output.snapshot_times_s: times must be in increasing order");
  EXPECT_EQ(message_of("output:\n  snapshot_times_s: [0.1, -1]\n"),
            "scene: output.snapshot_times_s[1]: must be >= 0, got -1");
}

TEST(Scene, NanAndInfinityAreRejected) {
  EXPECT_EQ(message_of("material:\n  youngs_modulus_pa: .nan\n"),
            "scene: material.youngs_modulus_pa: must be a finite number, got .nan");
  EXPECT_EQ(message_of("end:\n  max_time_s: .inf\n"), "scene: end.max_time_s: must be a finite number, got .inf");
}

TEST(Scene, BadSetOverridesNameTheArgument) {
  EXPECT_THROW(parse_override("particles.count"), SceneError);
  try {
    parse_override("particles.count");
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "--set particles.count: expected key.path=value");
  }
  EXPECT_EQ(message_of("", {{"particles.colour", "red"}}), "--set particles.colour: unknown key");
  EXPECT_EQ(message_of("", {{"material", "3"}}), "--set material: is a section, not a key");
  EXPECT_EQ(message_of("", {{"particles.count", "[1, 2"}}), "--set particles.count: value '[1, 2' is not valid YAML");
  EXPECT_EQ(message_of("", {{"particles.count", "many"}}), "scene: particles.count: expected an integer, got 'many'");
}

TEST(Scene, SetValuesAreYaml) {
  const Scene s = parse_scene("time_step:\n  value_s: 1e-7\n",
                              {{"output.snapshot_times_s", "[0.01, 0.02]"},
                               {"time_step.value_s", "auto"},
                               {"forces.particle.van_der_waals", "false"},
                               {"particles.diameter_m", "1e-5"}});
  ASSERT_EQ(s.snapshot_times_s.size(), 2u);
  EXPECT_EQ(s.snapshot_times_s[1], 0.02);
  EXPECT_FALSE(s.time_step_s.has_value());
  EXPECT_FALSE(s.particle.van_der_waals);
  EXPECT_EQ(s.diameter_m, 1e-5);
  EXPECT_NE(s.given_yaml.find("# --set particles.diameter_m=1e-5"), std::string::npos);
}

TEST(Scene, ResolvedYamlRoundTripsExactly) {
  Scene s = load_scene(paper_path(), {{"output.snapshot_times_s", "[0.1, 0.25]"}});
  resolve_scene(s);
  const std::string text = scene_to_yaml(s);
  EXPECT_EQ(text.find("auto"), std::string::npos);
  const Scene back = parse_scene(text);
  EXPECT_EQ(scene_to_yaml(back), text);
  EXPECT_EQ(*back.time_step_s, *s.time_step_s);  // bit-exact through the decimal text
  EXPECT_EQ(*back.vdw_cutoff_gap_m, *s.vdw_cutoff_gap_m);
}

TEST(Scene, BoxNarrowerThanTwiceTheReachIsRejected) {
  try {
    testing::resolved_scene("box: {width_diameters: 2.0}\n");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("scene: box.width_diameters:"), std::string::npos) << e.what();
  }
}

// The scales of docs/model.md ("Scales"), recomputed from the quantities they are defined by (vdW-loaded
// equilibrium overlap, R̄ = R/2, m* = m/2). The limits actually used (time_step.cpp) take
// the larger impact overlap and 12 contacts; this checks the ingredients against that table.
TEST(TimeStep, ScalesOfTheModel) {
  struct Row { double d, weight_ratio, dashpot; };
  const Row rows[] = {{1e-6, 2.1e5, 1.3e-10}, {1e-5, 2.1e3, 2.9e-8}, {1e-4, 21, 6e-6}, {1e-3, 0.21, 1e-3}};
  for (const Row& r : rows) {
    Scene s = parse_scene("", {{"particles.diameter_m", format_double(r.d)}});
    resolve_scene(s);
    const TimeStepLimits l = time_step_limits(s);
    const double R = 0.5 * r.d, m = 4.0 / 3.0 * M_PI * R * R * R * 2500.0, E = 1e7 / (1 - 0.29 * 0.29);
    const double fv = 6.5e-20 * (R / 2) / (6e-18);  // small-h limit H_a R̄/(6 h²)
    // 3 %: the table rounds to two digits and uses the small-h limit of Eq. 8.
    EXPECT_NEAR(fv / (m * 9.81) / r.weight_ratio, 1.0, 0.03) << r.d;
    const double xi = l.vdw_overlap_m;
    // The engine loads with the exact Eq. 8 at h_min, which exceeds the small-h limit by
    // O(h_min/R): 0.4 % at 1 µm, 4e-6 at 1 mm.
    const VanDerWaals vdw{6.5e-20, 1e-9, 1.0};
    EXPECT_NEAR(vdw.pair_magnitude(R, R, 1e-9) / fv, 1.0, 2.1 * 1e-9 / R) << r.d;
    const double fv_exact = vdw.pair_magnitude(R, R, 1e-9);
    EXPECT_NEAR((2.0 / 3.0) * E * std::sqrt(R / 2) * std::pow(xi, 1.5) / fv_exact, 1.0, 1e-12) << r.d;
    const double single = 2.0 * (m / 2) / (2e-5 * E * std::sqrt(R / 2 * xi));
    // The table gives one or two digits: 1e-3 and 6e-6 are rounded, hence 35 % there.
    EXPECT_NEAR(single / r.dashpot, 1.0, r.dashpot == 1e-3 || r.dashpot == 6e-6 ? 0.35 : 0.05) << r.d;
  }
}

TEST(TimeStep, CoarseStepLandsOnThePapers) {
  // 1000 µm without van der Waals: the tangential elastic limit binds; with the default
  // safety factor the step is the paper's 7e-7 s (within 1 %, the paper gives one digit).
  Scene s = load_scene(paper_path(), {{"forces.particle.van_der_waals", "false"},
                                      {"forces.floor.van_der_waals", "false"}});
  const TimeStepLimits l = resolve_scene(s);
  EXPECT_EQ(l.binding, "tangential_elastic");
  EXPECT_NEAR(*s.time_step_s / 7e-7, 1.0, 0.01);
}

// ---- through the executable ----

TEST(Executable, BadKeyExitsWithStatus2AndWritesNothing) {
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "/bad_key.h5";
  std::remove(out.c_str());
  const std::string cmd = std::string(PACKSIM_EXE) + " run " + paper_path() + " -o " + out +
                          " --set material.poisson_ratio=0.7 --quiet 2> " + dir + "/bad_key.err";
  EXPECT_EQ(testing::run_command(cmd), 2);
  EXPECT_NE(access(out.c_str(), F_OK), 0);
  std::ifstream err(dir + "/bad_key.err");
  std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("scene: material.poisson_ratio: must be in [0, 0.5), got 0.7"), std::string::npos) << text;
}

TEST(Executable, UnstableRunExitsWithStatus3AndWritesNothing) {
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "/unstable.h5";
  std::remove(out.c_str());
  // 200 particles in a dense column (porosity 0.7) with a step 140 times the paper's.
  const std::string cmd = std::string(PACKSIM_EXE) + " run " + paper_path() + " -o " + out +
                          " --set particles.count=200 --set initial.porosity=0.7 --set time_step.value_s=1e-4"
                          " --quiet 2> " + dir + "/unstable.err";
  EXPECT_EQ(testing::run_command(cmd), 3);
  EXPECT_NE(access(out.c_str(), F_OK), 0);
  std::ifstream err(dir + "/unstable.err");
  std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("time_step.value_s"), std::string::npos) << text;
}

std::string read_string_attribute(hid_t file, const char* object, const char* name) {
  const hid_t attr = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  char* value = nullptr;
  H5Aread(attr, type, &value);
  std::string s = value ? value : "";
  H5free_memory(value);
  H5Tclose(type);
  H5Aclose(attr);
  return s;
}

TEST(Executable, SmallRunWritesTheDocumentedLayout) {
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "/small.h5";
  std::remove(out.c_str());
  const std::string cmd = std::string(PACKSIM_EXE) + " run " + paper_path() + " -o " + out +
                          " --set particles.count=64 --set end.max_time_s=0.02"
                          " --set output.snapshot_times_s=[0.0,0.01] --quiet > " + dir + "/small.out";
  ASSERT_EQ(testing::run_command(cmd), 0);
  ASSERT_EQ(access((dir + "/small.vtp").c_str(), F_OK), 0);
  const hid_t f = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_string_attribute(f, "/", "format"), "finepack-packing");
  for (const char* path : {"/particles/position", "/particles/velocity", "/particles/angular_velocity",
                           "/particles/radius", "/particles/weight", "/particles/vdw_force_net",
                           "/particles/vdw_force_sum", "/particles/contact_force_net",
                           "/particles/contact_force_sum", "/contacts/i", "/contacts/j",
                           "/contacts/normal_force", "/contacts/tangential_force", "/timeseries/time",
                           "/timeseries/kinetic_energy", "/timeseries/max_speed", "/timeseries/contacts",
                           "/snapshots/0000/position", "/snapshots/0001/radius"})
    EXPECT_GT(H5Lexists(f, path, H5P_DEFAULT), 0) << path;
  const hid_t set = H5Dopen2(f, "/particles/position", H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  EXPECT_EQ(dims[0], 64u);
  EXPECT_EQ(dims[1], 3u);
  H5Sclose(space);
  H5Dclose(set);
  const std::string hash = read_string_attribute(f, "/provenance", "state_hash");
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(read_string_attribute(f, "/provenance", "stop_reason"), "max_time");
  EXPECT_NE(read_string_attribute(f, "/scene", "resolved").find("value_s"), std::string::npos);
  H5Fclose(f);
  std::ifstream summary(dir + "/small.out");
  std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("state_hash " + hash), std::string::npos) << text;
}

}  // namespace
}  // namespace packsim

namespace packsim {
namespace {

// One document with its markers is one scene; a second document with content is refused
// (found from the markers: YAML::LoadAll can loop for ever on malformed text).
TEST(Scene, SeveralDocumentsAreRefusedOneWithMarkersIsNot) {
  EXPECT_NO_THROW(parse_scene("---\nparticles: {count: 8}\n...\n"));
  EXPECT_NO_THROW(parse_scene("# a comment\n---\nparticles: {count: 8}\n---\n# only a comment\n"));
  EXPECT_THROW(parse_scene("particles: {count: 8}\n---\nparticles: {count: 9}\n"), SceneError);
  EXPECT_THROW(parse_scene("---\nbox: {floor: true}\n...\n---\nbox: {floor: false}\n"), SceneError);
  // The input on which LoadAll never returned: parse_scene returns (a scene or a SceneError).
  try {
    parse_scene(std::string("{}!, 0.2]\nend.\xff\xff\xd3q\x85\xf3\xfd\x7f", 20));
  } catch (const SceneError&) {
  }
}

}  // namespace
}  // namespace packsim

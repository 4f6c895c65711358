// The command line: bad input is a message naming the culprit, exit status 2 and no output;
// good input gives exactly the files and columns of docs/interfaces.md §4.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "h5_writer.hpp"
#include "packstat/cli.hpp"
#include "packstat/generate.hpp"
#include "packstat/io.hpp"

using namespace packstat;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("packstat_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct CliRun {
  int rc;
  std::string out, err;
};
CliRun run(const std::vector<std::string>& args) {
  std::ostringstream o, e;
  const int rc = cli_main(args, o, e);
  return {rc, o.str(), e.str()};
}

// Nothing named OUTDIR, OUTDIR.tmp-* or OUTDIR.old-* is left beside it.
void expect_no_output(const fs::path& outdir) {
  EXPECT_FALSE(fs::exists(outdir)) << outdir;
  for (const auto& e : fs::directory_iterator(outdir.parent_path()))
    EXPECT_NE(e.path().filename().string().rfind(outdir.filename().string() + ".", 0), 0u)
        << "left behind: " << e.path();
}

// An FCC bed written as an HDF5 packing file, every dataset in place (d = 10 µm).
testh5::Spec fcc_spec() {
  const Packing p = fcc_lattice(4, 4, 8, 0.23, 0.61);
  const double d = 1e-5;
  testh5::Spec s;
  s.lx = p.lx * d;
  s.ly = p.ly * d;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.position.push_back(p.position[i] * d);
    s.radius.push_back(p.radius[i] * d);
    s.weight.push_back(1e-11);
    s.vdw_net.push_back(1e-9 * (1 + i % 3));
    s.vdw_sum.push_back(3e-9);
    s.contact_net.push_back(i % 5 == 0 ? 0.0 : 1e-10);
    s.contact_sum.push_back(2e-9);
  }
  return s;
}

CliRun expect_bad(const std::vector<std::string>& args, const fs::path& outdir,
               const std::vector<std::string>& culprits) {
  const CliRun r = run(args);
  EXPECT_EQ(r.rc, 2) << r.err;
  for (const auto& c : culprits) EXPECT_NE(r.err.find(c), std::string::npos) << "'" << c << "' not in: " << r.err;
  expect_no_output(outdir);
  return r;
}

std::string first_line(const fs::path& f) {
  std::ifstream in(f);
  std::string l;
  std::getline(in, l);
  return l;
}

}  // namespace

TEST(Cli, HelpAndNoArguments) {
  const CliRun h = run({"--help"});
  EXPECT_EQ(h.rc, 0);
  EXPECT_NE(h.out.find("packstat PACKING"), std::string::npos);
  EXPECT_EQ(run({}).rc, 2);
}

TEST(Cli, MissingFile) {
  const fs::path d = fresh_dir("missing");
  expect_bad({(d / "nope.h5").string(), "-o", (d / "out").string()}, d / "out", {"nope.h5", "no such file"});
  expect_bad({(d / "nope.txt").string(), "-o", (d / "out").string()}, d / "out", {"nope.txt", "no such file"});
}

TEST(Cli, NotAnHdf5File) {
  const fs::path d = fresh_dir("nothdf5");
  std::ofstream(d / "fake.h5") << "box 1 1\n0.5 0.5 0.5 0.5\n";
  expect_bad({(d / "fake.h5").string(), "-o", (d / "out").string()}, d / "out", {"fake.h5", "not an HDF5 file"});
}

TEST(Cli, MissingDatasetsAreNamed) {
  const fs::path d = fresh_dir("missingds");
  for (const std::string ds : {"/particles/position", "/particles/radius", "/particles/weight",
                               "/particles/vdw_force_net", "/particles/contact_force_sum"}) {
    testh5::Spec s = fcc_spec();
    s.omit.insert(ds);
    testh5::write((d / "p.h5").string(), s);
    expect_bad({(d / "p.h5").string(), "-o", (d / "out").string()}, d / "out", {"missing dataset " + ds});
  }
  testh5::Spec s = fcc_spec();
  s.omit.insert("/box@length_x");
  testh5::write((d / "p.h5").string(), s);
  expect_bad({(d / "p.h5").string(), "-o", (d / "out").string()}, d / "out", {"/box@length_x"});
}

TEST(Cli, StructureOnlyWithoutForceDatasets) {
  const fs::path d = fresh_dir("noforces");
  testh5::Spec s = fcc_spec();
  s.omit = {"/particles/weight", "/particles/vdw_force_net", "/particles/vdw_force_sum",
            "/particles/contact_force_net", "/particles/contact_force_sum"};
  testh5::write((d / "p.h5").string(), s);
  const CliRun r = run({(d / "p.h5").string(), "-o", (d / "out").string(), "--no-forces"});
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "out" / "summary.csv"));
  EXPECT_FALSE(fs::exists(d / "out" / "force_ratios.csv"));
}

TEST(Cli, WrongShapeAndNaN) {
  const fs::path d = fresh_dir("shape");
  testh5::Spec s = fcc_spec();
  s.position_columns = 2;
  testh5::write((d / "p.h5").string(), s);
  expect_bad({(d / "p.h5").string(), "-o", (d / "out").string()}, d / "out", {"/particles/position", "shape"});

  s = fcc_spec();
  s.radius.pop_back();  // N − 1 radii
  testh5::write((d / "p.h5").string(), s);
  expect_bad({(d / "p.h5").string(), "-o", (d / "out").string()}, d / "out", {"/particles/radius", "shape"});

  s = fcc_spec();
  s.radius[7] = std::numeric_limits<double>::quiet_NaN();
  testh5::write((d / "p.h5").string(), s);
  expect_bad({(d / "p.h5").string(), "-o", (d / "out").string()}, d / "out", {"/particles/radius", "non-finite", "row 7"});

  s = fcc_spec();
  s.vdw_sum[3] = std::numeric_limits<double>::infinity();
  testh5::write((d / "p.h5").string(), s);
  expect_bad({(d / "p.h5").string(), "-o", (d / "out").string()}, d / "out", {"/particles/vdw_force_sum", "row 3"});

  s = fcc_spec();
  s.weight[2] = 0.0;
  testh5::write((d / "p.h5").string(), s);
  expect_bad({(d / "p.h5").string(), "-o", (d / "out").string()}, d / "out", {"/particles/weight", "particle 2"});

  s = fcc_spec();
  s.format = "something-else";
  testh5::write((d / "p.h5").string(), s);
  expect_bad({(d / "p.h5").string(), "-o", (d / "out").string()}, d / "out", {"format"});
}

TEST(Cli, EmptySample) {
  const fs::path d = fresh_dir("empty");
  // Two layers of spheres: far thinner than 2 d + 2 d of margins.
  write_text_packing(simple_cubic_lattice(4, 4, 2), (d / "thin.txt").string(), "thin");
  expect_bad({(d / "thin.txt").string(), "-o", (d / "out").string()}, d / "out",
             {"empty sample", "--floor-margin-d"});
}

TEST(Cli, BadOptionsAreNamed) {
  const fs::path d = fresh_dir("opts");
  const std::string f = (d / "fcc.txt").string(), o = (d / "out").string();
  write_text_packing(fcc_lattice(4, 4, 8), f, "fcc");
  expect_bad({f, "-o", o, "--floor-margin-d", "abc"}, d / "out", {"--floor-margin-d", "abc"});
  expect_bad({f, "-o", o, "--surface-margin-d", "-1"}, d / "out", {"--surface-margin-d"});
  expect_bad({f, "-o", o, "--sample", "cube"}, d / "out", {"--sample", "cube"});
  expect_bad({f, "-o", o, "--critical-separations", "1.001,x"}, d / "out", {"--critical-separations", "'x'"});
  expect_bad({f, "-o", o, "--critical-separations", "1.001,0.5"}, d / "out", {"--critical-separations", "0.5"});
  expect_bad({f, "-o", o, "--contact-separation"}, d / "out", {"--contact-separation", "needs a value"});
  expect_bad({f, "-o", o, "--frobnicate"}, d / "out", {"--frobnicate"});
  expect_bad({f}, d / "out", {"-o OUTDIR"});
}

TEST(Cli, BadTextPackings) {
  const fs::path d = fresh_dir("text");
  const std::string o = (d / "out").string();
  std::ofstream(d / "nobox.txt") << "# no box\n0.5 0.5 0.5 0.5\n";
  expect_bad({(d / "nobox.txt").string(), "-o", o}, d / "out", {"nobox.txt", "box"});
  std::ofstream(d / "badrow.txt") << "box 4 4\n0.5 0.5 0.5 0.5\n1 2 three 0.5\n";
  expect_bad({(d / "badrow.txt").string(), "-o", o}, d / "out", {"badrow.txt:3", "x y z r"});
  std::ofstream(d / "nan.txt") << "box 4 4\n0.5 nan 0.5 0.5\n";
  expect_bad({(d / "nan.txt").string(), "-o", o}, d / "out", {"nan.txt:2"});
  std::ofstream(d / "neg.txt") << "box 4 4\n0.5 0.5 0.5 -0.5\n";
  expect_bad({(d / "neg.txt").string(), "-o", o}, d / "out", {"neg.txt:2", "radius"});
}

TEST(Cli, FailureKeepsAnExistingOutdirAndSuccessReplacesIt) {
  const fs::path d = fresh_dir("replace");
  fs::create_directories(d / "out");
  std::ofstream(d / "out" / "summary.csv") << "old";  // an earlier packstat's table
  const CliRun bad = run({(d / "nope.h5").string(), "-o", (d / "out").string()});
  EXPECT_EQ(bad.rc, 2);
  EXPECT_EQ(first_line(d / "out" / "summary.csv"), "old");
  write_text_packing(fcc_lattice(4, 4, 8), (d / "fcc.txt").string(), "fcc");
  const CliRun good = run({(d / "fcc.txt").string(), "-o", (d / "out").string()});
  EXPECT_EQ(good.rc, 0) << good.err;
  EXPECT_NE(first_line(d / "out" / "summary.csv"), "old");
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find("out."), std::string::npos) << e.path();
}

// A folder holding anything packstat does not write is not replaced (its files are not
// packstat's to delete), nor is a file, nor the input or a folder holding it.
TEST(Cli, OutdirWithForeignFilesOrTheInputIsRefused) {
  const fs::path d = fresh_dir("foreign");
  write_text_packing(fcc_lattice(4, 4, 8), (d / "fcc.txt").string(), "fcc");
  fs::create_directories(d / "out");
  std::ofstream(d / "out" / "marker") << "mine";
  CliRun r = run({(d / "fcc.txt").string(), "-o", (d / "out").string()});
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("marker, which packstat did not write"), std::string::npos) << r.err;
  EXPECT_EQ(first_line(d / "out" / "marker"), "mine");
  for (const std::string& out : {(d / "fcc.txt").string(), d.string(), d.string() + "/"}) {
    r = run({(d / "fcc.txt").string(), "-o", out});
    EXPECT_EQ(r.rc, 2) << out << ": " << r.err;
    EXPECT_NE(r.err.find("the input"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(d / "fcc.txt"));
  }
}

TEST(Cli, FilesAndColumnsOfTheInterface) {
  const fs::path d = fresh_dir("columns");
  testh5::write((d / "p.h5").string(), fcc_spec());
  const CliRun r = run({(d / "p.h5").string(), "-o", (d / "out").string()});
  ASSERT_EQ(r.rc, 0) << r.err;
  const fs::path o = d / "out";
  EXPECT_EQ(first_line(o / "summary.csv").rfind(
                "n_particles,n_sample,sample,porosity,surface_z_d,diameter_m,coordination_mean,"
                "coordination_mean_c1.001,coordination_mean_c1.002,coordination_mean_c1.005,"
                "coordination_mean_c1.01,coordination_mean_c1.02,coordination_mean_c1.05,"
                "chi_v_mean,chi_v_prime_mean,chi_c_mean,chi_c_prime_mean,log10_chi_v_mean,"
                "log10_chi_c_mean",
                0),
            0u)
      << first_line(o / "summary.csv");
  EXPECT_EQ(first_line(o / "porosity_profile.csv"), "z_d,solid_fraction");
  EXPECT_EQ(first_line(o / "rdf.csv"), "r_d,g,n_within");
  EXPECT_EQ(first_line(o / "angles.csv"), "theta_deg,pdf");
  EXPECT_EQ(first_line(o / "coordination.csv"), "c,coordination,count,fraction");
  EXPECT_EQ(first_line(o / "force_ratios.csv"), "id,chi_v,chi_v_prime,chi_c,chi_c_prime");
  EXPECT_EQ(first_line(o / "force_ratio_pdf.csv"), "quantity,log10_chi,pdf");
  EXPECT_EQ(first_line(o / "contact_network.csv"), "i,j,xi_d,yi_d,zi_d,xj_d,yj_d,zj_d");
  EXPECT_EQ(first_line(o / "sample_sensitivity.csv"),
            "sample,floor_margin_d,surface_margin_d,n_sample,porosity,coordination_mean");
  // The summary row: 12 neighbours, diameter 1e-5 m, and the 1-in-5 zero χ_c counted.
  std::ifstream in(o / "summary.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  auto field = [&](const std::string& name) {
    std::vector<std::string> h, v;
    std::stringstream hs(header), vs(row);
    for (std::string x; std::getline(hs, x, ',');) h.push_back(x);
    for (std::string x; std::getline(vs, x, ',');) v.push_back(x);
    if (v.size() < h.size()) v.resize(h.size());
    for (std::size_t k = 0; k < h.size(); ++k)
      if (h[k] == name) return v[k];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(field("coordination_mean"), "12");
  EXPECT_EQ(field("diameter_m"), "1e-05");
  EXPECT_EQ(field("sample"), "slab");
  EXPECT_NE(field("n_zero_chi_c"), "0");
  EXPECT_EQ(field("n_zero_chi_v"), "0");
}

TEST(Cli, TextFixtureAnalyses) {
  const fs::path d = fresh_dir("fixture");
  const CliRun r = run({std::string(PACKSTAT_TEST_DATA_DIR) + "/fcc_4x4x8.txt", "-o", (d / "out").string()});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("carries no forces"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "out" / "force_ratios.csv"));
  EXPECT_NE(r.out.find("mean coordination 12"), std::string::npos) << r.out;
}

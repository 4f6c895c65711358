// Force ratios from a hand-made four-particle packing file, and the log10 PDF.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "h5_writer.hpp"
#include "packstat/cli.hpp"
#include "packstat/force_ratios.hpp"
#include "packstat/geometry.hpp"
#include "packstat/io.hpp"

using namespace packstat;
namespace fs = std::filesystem;

namespace {

// Ratios are one division of numbers written and read back exactly: 1e-12 relative.
constexpr double kRel = 1e-12;

// Four 1 µm spheres in a 3 d × 3 d box; 0, 2 and 3 on the floor, 1 on top of 0.
// Forces on each particle from each partner, in units of its weight w (x, y, z):
//   0  vdW: floor (0,0,−5), from 1 (0,0,+3), from 2 (−4,0,0)
//      contact: floor (0,0,+6), from 1 (0,0,−4)
//   1  vdW: from 0 (0,0,−3)             contact: from 0 (0,0,+4)
//   2  vdW: floor (0,0,−5), from 0 (+4,0,0)   contact: floor (0,0,+5)
//   3  vdW: (+2,0,0) and (−2,0,0) (two neighbours pulling opposite ways)   contact: none
// By hand:            χ_v        χ'_v   χ_c  χ'_c
//   0  |(−4,0,−2)| = √20          12      2    10
//   1                  3            3      4     4
//   2  |(4,0,−5)| = √41            9      5     5
//   3                  0            4      0     0
struct Expected { double chi_v, chi_v_prime, chi_c, chi_c_prime; };
const Expected kExpected[4] = {{std::sqrt(20.0), 12, 2, 10}, {3, 3, 4, 4},
                               {std::sqrt(41.0), 9, 5, 5},   {0, 4, 0, 0}};

testh5::Spec four_particles() {
  const double d = 1e-6, r = 0.5 * d;
  const double w = 4.0 / 3.0 * kPi * r * r * r * 2500.0 * 9.81;
  testh5::Spec s;
  s.lx = s.ly = 3 * d;
  s.position = {Vec3(1.5, 1.5, 0.5) * d, Vec3(1.5, 1.5, 1.5) * d, Vec3(0.5, 1.5, 0.5) * d,
                Vec3(2.5, 0.5, 0.5) * d};
  s.radius.assign(4, r);
  s.weight.assign(4, w);
  for (const auto& e : kExpected) {
    s.vdw_net.push_back(e.chi_v * w);
    s.vdw_sum.push_back(e.chi_v_prime * w);
    s.contact_net.push_back(e.chi_c * w);
    s.contact_sum.push_back(e.chi_c_prime * w);
  }
  return s;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("packstat_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(ForceRatios, HandMadeFourParticles) {
  const fs::path dir = fresh_dir("force4");
  const std::string file = (dir / "four.h5").string();
  testh5::write(file, four_particles());
  const Packing p = read_hdf5_packing(file);
  ASSERT_TRUE(p.forces.has_value());
  const ForceRatios f = force_ratios(p, {0, 1, 2, 3});
  ASSERT_EQ(f.id.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const Expected& e = kExpected[i];
    EXPECT_NEAR(f.chi_v[i], e.chi_v, kRel * std::max(1.0, e.chi_v)) << i;
    EXPECT_NEAR(f.chi_v_prime[i], e.chi_v_prime, kRel * e.chi_v_prime) << i;
    EXPECT_NEAR(f.chi_c[i], e.chi_c, kRel * std::max(1.0, e.chi_c)) << i;
    EXPECT_NEAR(f.chi_c_prime[i], e.chi_c_prime, kRel * std::max(1.0, e.chi_c_prime)) << i;
  }
  // Only the chosen reference particles are reported.
  const ForceRatios g = force_ratios(p, {2});
  ASSERT_EQ(g.id, std::vector<int>{2});
  EXPECT_NEAR(g.chi_v[0], std::sqrt(41.0), kRel * 7);

  const LogPdf v = log10_pdf("chi_v", f.chi_v);
  EXPECT_EQ(v.n_zero, 1u);  // particle 3
  EXPECT_EQ(v.n_used, 3u);
  EXPECT_NEAR(v.mean_log10, (std::log10(std::sqrt(20.0)) + std::log10(3.0) + std::log10(std::sqrt(41.0))) / 3, 1e-12);
  EXPECT_NEAR(v.mean, (std::sqrt(20.0) + 3 + std::sqrt(41.0)) / 4, 1e-12);
}

TEST(ForceRatios, EndToEndThroughTheCli) {
  const fs::path dir = fresh_dir("force4cli");
  const std::string file = (dir / "four.h5").string();
  testh5::write(file, four_particles());
  const std::string out = (dir / "out").string();
  std::ostringstream o, e;
  // A four-particle bed has no bulk: sample everything from the floor to the surface.
  const int rc = cli_main({file, "-o", out, "--floor-margin-d", "0", "--surface-margin-d", "0"}, o, e);
  ASSERT_EQ(rc, 0) << e.str();
  std::ifstream in(fs::path(out) / "force_ratios.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "id,chi_v,chi_v_prime,chi_c,chi_c_prime");
  int rows = 0;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    int id;
    double cv, cvp, cc, ccp;
    ASSERT_TRUE(s >> id >> cv >> cvp >> cc >> ccp) << line;
    ASSERT_GE(id, 0);
    ASSERT_LT(id, 4);
    // CSV keeps 10 significant digits.
    EXPECT_NEAR(cv, kExpected[id].chi_v, 1e-9 * 10);
    EXPECT_NEAR(cvp, kExpected[id].chi_v_prime, 1e-9 * 20);
    EXPECT_NEAR(cc, kExpected[id].chi_c, 1e-9 * 10);
    EXPECT_NEAR(ccp, kExpected[id].chi_c_prime, 1e-9 * 20);
    ++rows;
  }
  EXPECT_GE(rows, 1);
  EXPECT_TRUE(fs::exists(fs::path(out) / "force_ratio_pdf.csv"));
}

TEST(LogPdf, BinsLineUpAndIntegrateToOne) {
  const LogPdf p = log10_pdf("x", {0.012, 0.1, 1.0, 11.0, 0.0, 0.5});
  EXPECT_EQ(p.n_zero, 1u);
  EXPECT_EQ(p.n_used, 5u);
  double integral = 0;
  for (double v : p.pdf) integral += v * p.bin;
  EXPECT_NEAR(integral, 1.0, 1e-12);
  // Bin centres at (k + 1/2)·0.1: log10 0.012 = −1.92 falls in [−2.0, −1.9), log10 11 in [1.0, 1.1).
  EXPECT_NEAR(p.log10_chi.front(), -1.95, 1e-12);
  EXPECT_NEAR(p.log10_chi.back(), 1.05, 1e-12);
}

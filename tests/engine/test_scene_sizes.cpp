// Size distributions: the particles.* keys and their refusals, the diameters drawn for a seed
// against the requested moments, the initial column of unequal spheres, the pair list at a
// size ratio of 10, and a lognormal of σ_g = 1 giving the monosized run to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "scene/initial_state.hpp"
#include "scene/size_distribution.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

const std::string kPaper = std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml";

Scene paper(const std::vector<Override>& sets) {
  Scene s = load_scene(kPaper, sets);
  resolve_scene(s);
  return s;
}

std::vector<Override> lognormal(const std::string& sigma, const std::string& t = "2") {
  return {{"particles.size_distribution", "lognormal"}, {"particles.lognormal.geometric_std", sigma},
          {"particles.lognormal.truncation_std", t}};
}

// The message of the SceneError the scene gives (empty if none).
std::string refusal(const std::vector<Override>& sets) {
  try {
    paper(sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneSizes, BadDistributionsAreRefusedNamingTheKey) {
  const std::vector<Override> binary{{"particles.size_distribution", "discrete"}};
  auto with = [](std::vector<Override> a, const std::vector<Override>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  EXPECT_NE(refusal(with(binary, {{"particles.discrete.diameter_ratios", "[1.0, 0.5]"},
                                  {"particles.discrete.number_fractions", "[0.5, 0.4]"}}))
                .find("particles.discrete.number_fractions: the fractions sum to 0.9, not 1"),
            std::string::npos);
  EXPECT_NE(refusal(with(binary, {{"particles.discrete.diameter_ratios", "[1.0, 0.5]"},
                                  {"particles.discrete.number_fractions", "[1.0]"}}))
                .find("particles.discrete.number_fractions: 1 fractions for 2 diameters"),
            std::string::npos);
  EXPECT_NE(refusal(with(binary, {{"particles.discrete.diameter_ratios", "[1.0, 0.04]"},
                                  {"particles.discrete.number_fractions", "[0.5, 0.5]"}}))
                .find("particles.discrete.diameter_ratios: the largest and smallest diameter differ by a factor 25"),
            std::string::npos);
  EXPECT_NE(refusal(with(binary, {{"particles.discrete.diameter_ratios", "[1.0, 1.0]"},
                                  {"particles.discrete.number_fractions", "[0.5, 0.5]"}}))
                .find("particles.discrete.diameter_ratios: the diameter 1.0 d is listed twice"),
            std::string::npos);
  EXPECT_NE(refusal(with(binary, {{"particles.discrete.diameter_ratios", "[]"}})).find("particles.discrete.diameter_ratios: the list is empty"),
            std::string::npos);
  EXPECT_NE(refusal(with(binary, {{"particles.discrete.number_fractions", "[-0.5]"}})).find("particles.discrete.number_fractions[0]: must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(refusal(lognormal("1.5", "0")).find("particles.lognormal.truncation_std: a truncation at 0 standard "
                                                "deviations leaves no sizes but the median"),
            std::string::npos);
  EXPECT_NE(refusal(lognormal("0.9")).find("particles.lognormal.geometric_std: must be in [1, 10]"), std::string::npos);
  // σ_g^(2t) = 2^5 = 32 > 20.
  EXPECT_NE(refusal(lognormal("2", "2.5")).find("particles.lognormal.truncation_std: the largest and smallest"),
            std::string::npos);
  // A width without its distribution would run monosized: refused.
  EXPECT_NE(refusal({{"particles.lognormal.geometric_std", "2"}})
                .find("particles.lognormal.geometric_std: given, but particles.size_distribution is monosized"),
            std::string::npos);
  EXPECT_NE(refusal({{"particles.size_distribution", "normal"}}).find("particles.size_distribution: expected one of monosized | lognormal | discrete"),
            std::string::npos);
  EXPECT_EQ(refusal(lognormal("2", "2")), "");  // ratio 16: served
}

TEST(SceneSizes, CheckReportsTheDistributionAndExitsTwoOnBadInput) {
  const std::string packsim = PACKSIM_EXE;
  const std::string out = ::testing::TempDir() + "/scene_sizes_check.txt";
  ASSERT_EQ(testing::run_command(packsim + " check " + kPaper +
                                 " --set particles.size_distribution=lognormal --set particles.lognormal.geometric_std=1.5"
                                 " > " + out),
            0);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* line : {"size_distribution:\n  kind: lognormal\n  size_ratio: 5.0625", "  requested:\n    min_m: 0.00044444",
                           "    max_m: 0.00225", "  drawn:\n    min_m: ", "    number_mean_m: ",
                           "rest_criterion_diameter_m: 0.00044444"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  EXPECT_EQ(testing::run_command(packsim + " check " + kPaper +
                                 " --set particles.size_distribution=discrete --set 'particles.discrete.number_fractions=[0.3]'"
                                 " 2> /dev/null > /dev/null"),
            2);
}

// The drawn diameters against the truncated lognormal's closed-form moments: the mean of
// ln(D/d) (0 by symmetry), ⟨D⟩, ⟨D³⟩ and the spread, within 4 standard errors.
TEST(SceneSizes, LognormalDrawsHaveTheRequestedMoments) {
  for (const auto& [sigma, t] : {std::pair<const char*, const char*>{"1.5", "2"}, {"2", "2"}, {"1.2", "3"}}) {
    Scene s = load_scene(kPaper, lognormal(sigma, t));
    s.count = 40000;
    const std::vector<double> D = particle_diameters(s);
    ASSERT_EQ(D.size(), 40000u);
    const SizeSummary want = distribution_summary(s), got = diameters_summary(D);
    EXPECT_TRUE(std::is_sorted(D.rbegin(), D.rend()));  // largest first
    EXPECT_GE(got.min_m, want.min_m);
    EXPECT_LE(got.max_m, want.max_m);
    const double n = static_cast<double>(D.size()), sg = std::log(std::stod(sigma));
    double l1 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0, m6 = 0.0;
    for (double x : D) {
      const double r = x / s.diameter_m;
      l1 += std::log(r);
      m1 += r;
      m2 += r * r;
      m3 += r * r * r;
      m6 += r * r * r * r * r * r;
    }
    l1 /= n, m1 /= n, m2 /= n, m3 /= n, m6 /= n;
    EXPECT_NEAR(l1, 0.0, 4.0 * sg / std::sqrt(n)) << sigma;
    EXPECT_NEAR(m1, want.number_mean_m / s.diameter_m, 4.0 * std::sqrt((m2 - m1 * m1) / n)) << sigma;
    EXPECT_NEAR(m3, want.mean_cube_m3 / std::pow(s.diameter_m, 3), 4.0 * std::sqrt((m6 - m3 * m3) / n)) << sigma;
    EXPECT_NEAR(std::log(got.geometric_std) / std::log(want.geometric_std), 1.0, 0.02) << sigma;
    EXPECT_NEAR(got.median_m / s.diameter_m, 1.0, 4.0 * 1.2533 * sg / std::sqrt(n)) << sigma;
  }
}

TEST(SceneSizes, DrawsAreReproducibleFromTheSeedAndApartFromThePositions) {
  Scene a = load_scene(kPaper, lognormal("1.5"));
  a.count = 300;
  Scene b = a;
  EXPECT_EQ(particle_diameters(a), particle_diameters(b));
  b.seed = 2;
  EXPECT_NE(particle_diameters(a), particle_diameters(b));
  // The sizes have their own stream: a monosized column and a σ_g = 1 lognormal (all
  // diameters d) place every sphere at the same bits.
  Scene mono = load_scene(kPaper, {{"particles.count", "300"}});
  Scene one = load_scene(kPaper, {{"particles.count", "300"}, {"particles.size_distribution", "lognormal"},
                                  {"particles.lognormal.geometric_std", "1"}});
  const Particles pm = initial_column(mono), p1 = initial_column(one);
  ASSERT_EQ(pm.size(), p1.size());
  for (std::size_t k = 0; k < pm.size(); ++k) {
    EXPECT_EQ(pm.position[k], p1.position[k]) << k;
    EXPECT_EQ(pm.radius[k], p1.radius[k]) << k;
  }
}

TEST(SceneSizes, DiscreteCountsAreTheFractionsByLargestRemainder) {
  Scene s = load_scene(kPaper, {{"particles.size_distribution", "discrete"},
                                {"particles.discrete.diameter_ratios", "[1.0, 0.5, 0.2]"},
                                {"particles.discrete.number_fractions", "[0.3334, 0.3333, 0.3333]"},
                                {"particles.count", "100"}});
  const std::vector<double> D = particle_diameters(s);
  EXPECT_EQ(std::count(D.begin(), D.end(), 1.0e-3), 34);
  EXPECT_EQ(std::count(D.begin(), D.end(), 0.5e-3), 33);
  EXPECT_EQ(std::count(D.begin(), D.end(), 0.2e-3), 33);
  const SizeSummary want = distribution_summary(s);
  EXPECT_NEAR(want.number_mean_m, (0.3334 * 1.0 + 0.3333 * 0.5 + 0.3333 * 0.2) * 1e-3, 1e-15);
  EXPECT_EQ(want.median_m, 0.5e-3);
  EXPECT_EQ(want.min_m, 0.2e-3);
  EXPECT_EQ(want.max_m, 1.0e-3);
}

// A binary column at a size ratio of 10: no overlaps, the stated porosity exactly, and a
// pair list holding exactly the pairs within their own reach R_i + R_j + cut-off + skin.
TEST(SceneSizes, BinaryColumnAtRatioTenHasNoOverlapsAndItsPairListIsExact) {
  const Scene s = paper({{"particles.diameter_m", "1e-5"}, {"particles.count", "400"},
                         {"particles.size_distribution", "discrete"},
                         {"particles.discrete.diameter_ratios", "[1.0, 0.1]"},
                         {"particles.discrete.number_fractions", "[0.1, 0.9]"},
                         {"initial.porosity", "0.8"}});
  const Particles p = initial_column(s);
  ASSERT_EQ(p.size(), 400u);
  const double L = s.width_diameters * s.diameter_m, H = column_height_m(s);
  double solid = 0.0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    solid += 4.0 / 3.0 * M_PI * std::pow(p.radius[a], 3);
    EXPECT_GE(p.position[a].z(), p.radius[a]);
    EXPECT_LE(p.position[a].z(), H - p.radius[a] * (1.0 - 1e-12));
  }
  EXPECT_NEAR(solid / (L * L * H), 1.0 - s.initial_porosity, 1e-12);
  const auto distance = [&](std::size_t a, std::size_t b) {
    Vec3 r = p.position[a] - p.position[b];
    r.x() -= L * std::round(r.x() / L);
    r.y() -= L * std::round(r.y() / L);
    return r.norm();
  };
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b)
      ASSERT_GE(distance(a, b), p.radius[a] + p.radius[b]) << a << " " << b;

  const Simulation sim(s, p);
  const PairList& l = sim.pairs();
  const double skin = s.skin_diameters * s.diameter_m, cut = *s.vdw_cutoff_gap_m;
  std::set<std::pair<int, int>> near, far;
  for (std::size_t k = 0; k < l.size(); ++k) near.insert({l.i[k], l.j[k]});
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::int32_t q = l.far_start[a]; q < l.far_start[a + 1]; ++q) far.insert({static_cast<int>(a), l.far_j[q]});
  std::size_t n_far = 0;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (a == b) continue;
      const double dist = distance(a, b), rab = p.radius[a] + p.radius[b];
      // (1e-12: the build's own reach is rounded; no pair lies that close to it here)
      const bool listed = dist < rab + cut + skin, is_near = dist < rab + skin;
      ASSERT_NE(std::fabs(dist - (rab + cut + skin)), 1e-12 * dist);
      const int i = static_cast<int>(std::min(a, b)), j = static_cast<int>(std::max(a, b));
      EXPECT_EQ(near.count({i, j}) == 1, listed && is_near) << a << " " << b;
      EXPECT_EQ(far.count({static_cast<int>(a), static_cast<int>(b)}) == 1, listed && !is_near) << a << " " << b;
      n_far += listed && !is_near ? 1 : 0;
    }
  EXPECT_EQ(l.far_size() * 2, n_far);
  EXPECT_GT(n_far, 0u);
}

// A lognormal of σ_g = 1 draws d for every particle: the run is the monosized run, state hash
// and all (the size stream is separate, and every size-dependent formula reduces exactly).
TEST(SceneSizes, LognormalOfUnitWidthRunsTheMonosizedBits) {
  const std::vector<Override> small{{"particles.count", "64"}, {"box.width_diameters", "4"},
                                    {"particles.diameter_m", "2e-5"}, {"end.max_time_s", "0.002"}};
  std::vector<Override> one = small;
  one.push_back({"particles.size_distribution", "lognormal"});
  one.push_back({"particles.lognormal.geometric_std", "1"});
  const Scene a = paper(small), b = paper(one);
  EXPECT_EQ(*a.time_step_s, *b.time_step_s);
  EXPECT_EQ(*a.vdw_cutoff_gap_m, *b.vdw_cutoff_gap_m);
  Simulation sa(a, initial_column(a)), sb(b, initial_column(b));
  sa.run();
  sb.run();
  EXPECT_GT(sa.steps(), 100);
  EXPECT_EQ(sa.state_hash(), sb.state_hash());
}

}  // namespace
}  // namespace packsim

// Conservation through the periodic wrap, the instability guard and the resource guard.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "scene/initial_state.hpp"
#include "scene/random.hpp"
#include "scene/resolve.hpp"
#include "scene/resources.hpp"
#include "scene/stability.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

// 40 spheres in a 4 d × 4 d periodic box, no floor, no gravity, every pair law on, random
// velocities of up to 0.5 m/s: many collisions, many of them across the periodic boundaries.
TEST(Guards, PeriodicWrapConservesMomentum) {
  const Scene s = testing::resolved_scene(
      "particles: {count: 40}\nbox: {width_diameters: 4.0, floor: false}\ninitial: {porosity: 0.7}\n"
      "forces: {gravity: false}\n");
  Particles p = initial_column(s);
  std::mt19937_64 rng(7);
  for (auto& v : p.velocity) v = 1.0 * Vec3(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
  Simulation sim(s, p);
  auto momentum = [&] {
    Vec3 P = Vec3::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i) {
      P += sim.particles().mass[i] * sim.particles().velocity[i];
      scale += sim.particles().mass[i] * sim.particles().velocity[i].norm();
    }
    return std::make_pair(P, scale);
  };
  const auto [P0, scale] = momentum();
  std::int64_t contacts = 0;
  for (int k = 0; k < 40000; ++k) {
    sim.step();
    contacts += sim.last_stats().contacts;
  }
  int wraps = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    wraps += std::abs(sim.particles().image_x[i]) + std::abs(sim.particles().image_y[i]);
  ASSERT_GT(wraps, 10);
  ASSERT_GT(contacts, 1000);
  // Pair forces are exactly antisymmetric; only the summation order per particle differs, so
  // each step loses ≈ 1e-16 of the contact impulses: 1e-12 of the momentum scale is ample.
  // Rolling friction is a per-particle torque and does not touch linear momentum.
  const auto [P1, unused] = momentum();
  EXPECT_LT((P1 - P0).norm(), 1e-12 * scale);
}

// Head-on pair with a step 20 times the elastic limit: caught, and the message names the remedy.
TEST(Guards, TooLargeTimeStepIsCaught) {
  Scene s = testing::resolved_scene(testing::isolated_yaml(1e-3), {{"forces.particle.normal", "true"}});
  const double limit = *s.time_step_s / s.safety_factor;  // the elastic limit itself
  s.time_step_s = 20.0 * limit;
  const double d = s.diameter_m, R = 0.5 * d, L = s.width_diameters * d;
  Particles p;
  p.add(Vec3(0.5 * L - 0.6 * d, 0.5 * L, 0.5 * L), R, 2500.0, Vec3(1.0, 0, 0));
  p.add(Vec3(0.5 * L + 0.6 * d, 0.5 * L, 0.5 * L), R, 2500.0, Vec3(-1.0, 0, 0));
  Simulation sim(s, p);
  try {
    for (int k = 0; k < 100000; ++k) sim.step();
    FAIL() << "the unstable step was not caught";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("time_step.value_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("time_step.safety_factor"), std::string::npos) << e.what();
  }
}

// ---- the verdict of an instability stop, at the extremes ----

// The message of the stop within `steps` steps of run() from `p`, or "(no stop: REASON)".
std::string stop_message(const Scene& s, const Particles& p) {
  try {
    Simulation sim(s, p);
    return "(no stop: " + sim.run().stop_reason + ")";
  } catch (const InstabilityError& e) {
    return e.what();
  }
}

void expect_physical(const std::string& m, const char* cause) {
  EXPECT_NE(m.find("the overlap is physical, not the time step's"), std::string::npos) << m;
  EXPECT_NE(m.find(cause), std::string::npos) << m;
  EXPECT_NE(m.find("use a stiffer material (material.youngs_modulus_pa)"), std::string::npos) << m;
  EXPECT_EQ(m.find("time step is too large"), std::string::npos) << m;
}

// 64 spheres of the paper's soft material (Y = 1e7 Pa): a fall onto the floor at 10 m/s
// (1 m spheres over a 5.6 m column; 1 mm ones at g = 10⁴ m/s²) or a 100 m/s start presses
// them by 0.5 R to 5 R by Hertz's law: beyond the guard and Hertz's validity, whatever the step.
Scene extreme(const std::vector<Override>& sets) {
  std::vector<Override> all = {{"particles.count", "64"}, {"run.progress_interval_wall_s", "1000.0"}};
  all.insert(all.end(), sets.begin(), sets.end());
  return testing::resolved_scene("", all);
}

TEST(StopVerdict, OneMetreSpheresOverlapPhysically) {
  const Scene s = extreme({{"particles.diameter_m", "1.0"}, {"end.max_time_s", "2.0"}});
  expect_physical(stop_message(s, initial_column(s)), "an impact of a sphere on the floor at 10.5 m/s");
}

TEST(StopVerdict, TenThousandGOverlapsPhysically) {
  const Scene s = extreme({{"forces.gravity_m_s2", "1.0e4"}, {"end.max_time_s", "0.01"}});
  expect_physical(stop_message(s, initial_column(s)), "an impact of a sphere on the floor at 10.6 m/s");
  // A smaller step stops at the same physical overlap, at the same time to 0.1 %.
  const Scene finer = extreme({{"forces.gravity_m_s2", "1.0e4"}, {"end.max_time_s", "0.01"},
                               {"time_step.value_s", "5.0e-8"}});
  expect_physical(stop_message(finer, initial_column(finer)), "an impact");
}

TEST(StopVerdict, AHundredMetresPerSecondStartOverlapsPhysically) {
  const Scene s = extreme({{"initial.random_speed_m_s", "100.0"}, {"end.max_time_s", "1.0e-3"}});
  expect_physical(stop_message(s, initial_column(s)), "initial.random_speed_m_s = 100 m/s");
}

// 0.5 µm spheres with H_a × 100, or h_min = 0.1 nm: van der Waals at h_min (1.35e-7 N)
// holds two of them pressed by 0.56 R at equilibrium (Hertz: ξ = (3F/(2 E √R̄))^{2/3}). A
// run creeps there over many microseconds (10⁷ steps of 2.4e-13 s: too long for a test), so
// the verdict such a stop gets is checked on the scene itself, with the estimate's numbers.
TEST(StopVerdict, StrongVanDerWaalsAtHalfAMicronOverlapsPhysically) {
  for (const Override& k : {Override{"material.hamaker_j", "6.5e-18"}, Override{"material.min_separation_m", "1.0e-10"}}) {
    SCOPED_TRACE(k.first);
    const Scene s = extreme({{"particles.diameter_m", "5.0e-7"}, {"box.width_diameters", "20.0"}, {"end.max_time_s", "1.0e-6"}, k});
    const PhysicalOverlap phys = physical_overlap(s);
    EXPECT_GT(phys.fraction, 0.56) << phys.cause;  // the floor's contact, deeper than a pair's
    expect_physical(instability_remedy(s, false), "van der Waals at h_min");
  }
  // The paper's 0.5 µm scene: 0.026 R, not physical: a stop there is the step's.
  const Scene paper = extreme({{"particles.diameter_m", "5.0e-7"}, {"box.width_diameters", "20.0"}, {"end.max_time_s", "1.0e-6"}});
  EXPECT_LT(physical_overlap(paper).fraction, 0.05);
  EXPECT_NE(instability_remedy(paper, false).find("the time step is too large"), std::string::npos);
}

// The step itself: a given 1e-4 s for 1 mm spheres (the automatic one is 5.5e-7 s).
TEST(StopVerdict, ATooLargeStepIsNamedWithTheLimit) {
  const Scene s = extreme({{"time_step.value_s", "1.0e-4"}, {"end.max_time_s", "0.3"}});
  const std::string m = stop_message(s, initial_column(s));
  EXPECT_NE(m.find("the time step is too large: dt = 0.0001 s (time_step.value_s, against the automatic"),
            std::string::npos) << m;
  EXPECT_NE(m.find("set by vdw_well"), std::string::npos) << m;
  EXPECT_EQ(m.find("physical, not"), std::string::npos) << m;
}

// No floor: the spheres fall freely, gaining more than their fall to z = R; that is gravity's
// energy, no instability.
TEST(StopVerdict, WithoutAFloorAFreeFallIsNoInstability) {
  const Scene s = extreme({{"box.floor", "false"}, {"end.max_time_s", "0.1"}});
  EXPECT_EQ(stop_message(s, initial_column(s)), "(no stop: max_time)");
}

// ---- the resource guard ----

// 10⁷ spheres of 1 mm: the estimate of 16.5 GB passed on a 23 GB machine and the run died of
// std::bad_alloc; measured peaks put it above what such a machine has.
TEST(ResourceGuard, TenMillionSpheresAreRefusedOnA23GBMachine) {
  Scene s = parse_scene("particles: {count: 10000000}\n");
  resolve_scene(s);
  const ResourceEstimate e = estimate_resources(s);
  EXPECT_GT(e.memory_bytes, 23e9);
  for (const double ram : {23e9, 23.0 * (1ull << 30)}) {
    try {
      check_resources(s, ram);
      ADD_FAILURE() << "not refused against " << ram << " B";
    } catch (const SceneError& err) {
      EXPECT_NE(std::string(err.what()).find("scene: particles.count: the run would need about"), std::string::npos)
          << err.what();
    }
  }
  Scene million = parse_scene("particles: {count: 1000000}\n");  // 2.6 GB: runs there
  resolve_scene(million);
  EXPECT_NO_THROW(check_resources(million, 23e9));
}

// Peak resident set of `packsim run` (getrusage of the child), bytes.
double peak_rss_of_run(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage use {};
  ::wait4(pid, &status, 0, &use);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "packsim run failed: " << status;
  return 1024.0 * static_cast<double>(use.ru_maxrss);
}

// The estimate is a bound of a real run's peak (64 000 spheres, the column and its writing:
// 82 MB measured), and not an absurd one (within 3x: the estimate is for the settled bed).
TEST(ResourceGuard, TheEstimateBoundsAMeasuredPeak) {
  const std::string out = ::testing::TempDir() + "/rss.h5";
  const std::vector<std::string> sets = {"particles.count=64000", "end.max_time_s=1.0e-5"};
  std::vector<std::string> args = {PACKSIM_EXE, "run", std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml", "-o", out,
                                   "--quiet"};
  for (const std::string& k : sets) args.insert(args.end(), {"--set", k});
  const double peak = peak_rss_of_run(args);
  Scene s = parse_scene("particles: {count: 64000}\nend: {max_time_s: 1.0e-5}\n");
  resolve_scene(s);
  const double estimate = estimate_resources(s).memory_bytes + kFixedBytes;
  EXPECT_GE(estimate, peak);
  EXPECT_LE(estimate, 3.0 * peak);
  std::printf("peak %.1f MB, estimate %.1f MB\n", peak / 1e6, estimate / 1e6);
}

}  // namespace
}  // namespace packsim

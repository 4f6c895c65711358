// The vectorised near-pair kernel (pair_kernel.cpp) against the scalar laws (pair_forces),
// for every combination of laws: the same bits in contact, a few ulp for a pair apart
// (there the kernel forms −(|F_v|/|r|) r with one division, pair_forces −|F_v| n̂).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "kernels/interactions.hpp"
#include "neighbour/neighbour_list.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

struct Case {
  Particles p;
  PairList list;
};

// Pairs of 1 µm-scale spheres with random radii, gaps from −2 % of R (touching) to beyond
// the van der Waals range, random velocities, spins and tangential histories (some zero).
Case random_pairs(int pairs, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Three draws in a fixed order (the order of a constructor's arguments is unspecified).
  const auto draw = [&] {
    const double x = u(rng), y = u(rng), z = u(rng);
    return Vec3(x, y, z);
  };
  Case c;
  for (int k = 0; k < pairs; ++k) {
    const double ra = 0.5e-6 * (1.0 + 0.2 * u(rng)), rb = 0.5e-6 * (1.0 + 0.2 * u(rng));
    Vec3 dir = draw();
    dir.normalize();
    const double gap = (k % 3 == 0 ? 1.5e-6 : 1e-8) * (0.2 + u(rng));  // some apart, most touching
    const Vec3 xa(1e-5 * k, 0.0, 5e-6);
    const auto vel = [&]() -> Vec3 { return draw() * 1e-2; };  // a Vec3, not an expression on a temporary
    c.p.add(xa, ra, 2500.0, vel(), vel() * 1e5);
    c.p.add(xa - (ra + rb + gap) * dir, rb, 2500.0, vel(), vel() * 1e5);
    c.list.i.push_back(2 * k);
    c.list.j.push_back(2 * k + 1);
    c.list.shift_x.push_back(0.0);
    c.list.shift_y.push_back(0.0);
    const Vec3 xi = draw() * 1e-10;
    c.list.history.push_back(k % 4 == 0 ? Vec3(Vec3::Zero()) : xi);
  }
  c.list.dashpot_coefficient.assign(c.list.size(), 0.0);
  c.list.contact_normal.assign(c.list.size(), Vec3::UnitZ());
  return c;
}

// The kernel of every combination of laws against pair_forces, with these coefficients.
void expect_scalar_laws(const Laws& laws) {
  const double dt = 2e-9;
  int touching = 0, apart = 0;
  for (unsigned flags = 0; flags < kAllLaws; ++flags) {
    Case c = random_pairs(150, 11 + flags);  // > 2 blocks of 64
    const PairList before = c.list;
    ForceInputs in{&c.p, c.p.velocity.data(), c.p.angular_velocity.data(), Vec3::Zero(), dt};
    PairResults results;
    ForceStats stats;
    pair_kernel(flags)(laws, in, c.list, results, stats, 1);
    for (std::size_t k = 0; k < c.list.size(); ++k) {
      const int a = c.list.i[k], b = c.list.j[k];
      const ContactGeometry g = pair_geometry(c.p, c.p.velocity.data(), c.p.angular_velocity.data(), a, b, 0.0, 0.0);
      Vec3 xi = before.history[k];
      const PairForces f = pair_forces(flags, false, laws, g, xi, dt);
      Vec3 expected = f.normal + f.tangential;
      expected += f.vdw;  // Eq. 8, or a DMT pull-off in contact (zero otherwise)
      const Vec3 got = results.sums[a].force;  // the pair's force on a (each particle has one pair)
      EXPECT_EQ((results.sums[b].force + got).norm(), 0.0) << "flags " << flags;  // Newton's third law
      if (g.overlap_m > 0.0) {
        ++touching;
        EXPECT_EQ(got, expected) << "flags " << flags << ", pair " << k;
        EXPECT_EQ(c.list.history[k], xi) << "flags " << flags << ", pair " << k;
        EXPECT_EQ(results.sums[a].n_cross_fs, g.normal.cross(f.tangential)) << "flags " << flags;
        EXPECT_EQ(results.sums[b].n_cross_fs, g.normal.cross(f.tangential)) << "flags " << flags;  // the same n̂ × F_s
        const double roll = (flags & kRolling) != 0u ? f.normal_abs : 0.0;
        EXPECT_EQ(results.sums[a].rolling, roll) << "flags " << flags;
        EXPECT_EQ(results.sums[b].rolling, roll) << "flags " << flags;
      } else {
        ++apart;
        EXPECT_LE((got - expected).norm(), 1e-15 * expected.norm())  // a few ulp
            << "flags " << flags << ", pair " << k;
        EXPECT_EQ(c.list.history[k], Vec3::Zero());
        EXPECT_EQ(results.sums[a].rolling, 0.0);
      }
    }
  }
  EXPECT_GT(touching, 1000);
  EXPECT_GT(apart, 1000);
}

TEST(PairKernel, EqualsTheScalarLawsForEveryCombination) {
  expect_scalar_laws(make_laws(testing::resolved_scene(testing::isolated_yaml(1e-6))));
}

// The linear tangential spring (forces.tangential_law) the same in both paths.
TEST(PairKernel, EqualsTheScalarLawsWithTheLinearTangentialSpring) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6),
                                          {{"forces.tangential_law", "linear_spring"}});
  ASSERT_EQ(s.tangential_law, TangentialLaw::linear_spring);
  expect_scalar_laws(make_laws(s));
}

// The linear normal law (forces.normal_law: linear), with each tangential law, the same in
// both paths.
TEST(PairKernel, EqualsTheScalarLawsWithTheLinearNormalLaw) {
  for (const char* tangential : {"partial_slip", "linear_spring"}) {
    SCOPED_TRACE(tangential);
    const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6),
                                            {{"forces.normal_law", "linear"}, {"forces.tangential_law", tangential},
                                             {"forces.linear_normal.stiffness_n_m", "10"},
                                             {"forces.linear_normal.damping_n_s_m", "1e-7"}});
    ASSERT_EQ(s.normal_law, NormalLaw::linear);
    expect_scalar_laws(make_laws(s));
  }
}

// The DMT law (forces.normal_law: dmt: Eq. 5 and a pull-off in contact), with each tangential
// law, the same in both paths.
TEST(PairKernel, EqualsTheScalarLawsWithTheDmtLaw) {
  for (const char* tangential : {"partial_slip", "linear_spring"}) {
    SCOPED_TRACE(tangential);
    const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6),
                                            {{"forces.normal_law", "dmt"}, {"forces.tangential_law", tangential}});
    ASSERT_EQ(s.normal_law, NormalLaw::dmt);
    ASSERT_GT(make_laws(s).normal.pull_off_per_radius_n_m, 0.0);
    expect_scalar_laws(make_laws(s));
  }
}

// Each reading of |F_n| in Eqs. 6–7 (forces.friction_load) the same in both paths.
TEST(PairKernel, EqualsTheScalarLawsForEveryFrictionLoad) {
  for (const char* mode : {"elastic", "elastic_plus_vdw", "net"}) {
    SCOPED_TRACE(mode);
    const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6),
                                            {{"forces.friction_load", mode}});
    ASSERT_NE(s.friction_load, FrictionLoad::eq5);
    expect_scalar_laws(make_laws(s));
  }
}

// ForceInputs::range_test_first drops the pairs beyond the force range before the laws; it
// is a cost hint only: every output the same bits as without it, for 1 and 2 threads, and
// for both forms of the range test (four pairs at a time with AVX2, one at a time).
TEST(PairKernel, RangeTestFirstChangesNoBit) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6));
  const Laws laws = make_laws(s);
  const double dt = 2e-9;
  int dropped = 0;
  for (unsigned flags = 0; flags < kAllLaws; ++flags) {
    for (const auto& [threads, portable] :
         {std::pair{1, false}, std::pair{1, true}, std::pair{2, false}, std::pair{2, true}}) {
      Case direct = random_pairs(150, 101 + flags);
      direct.list.dashpot_coefficient.assign(direct.list.size(), 7.0);  // stale values, overwritten
      Case tested = direct;
      ForceInputs in{&direct.p, direct.p.velocity.data(), direct.p.angular_velocity.data(), Vec3::Zero(), dt};
      PairResults r0, r1;
      ForceStats s0, s1;
      pair_kernel(flags)(laws, in, direct.list, r0, s0, threads);
      in.particles = &tested.p;
      in.velocity = tested.p.velocity.data();
      in.angular_velocity = tested.p.angular_velocity.data();
      in.range_test_first = true;
      in.portable_forms = portable;
      pair_kernel(flags)(laws, in, tested.list, r1, s1, threads);
      const double cutoff = (flags & kVanDerWaals) != 0u ? laws.vdw.cutoff_gap_m : 0.0;
      for (std::size_t k = 0; k < direct.list.size(); ++k) {
        const int a = direct.list.i[k];
        const ContactGeometry g = pair_geometry(direct.p, direct.p.velocity.data(),
                                                direct.p.angular_velocity.data(), a, direct.list.j[k], 0.0, 0.0);
        if (g.gap_m > cutoff) ++dropped;
        EXPECT_EQ(tested.list.history[k], direct.list.history[k]) << "flags " << flags << ", pair " << k;
        EXPECT_EQ(tested.list.dashpot_coefficient[k], direct.list.dashpot_coefficient[k]) << "flags " << flags;
        if (threads == 1) {
          for (const int end : {a, direct.list.j[k]}) {  // both ends' sums
            EXPECT_EQ(r1.sums[end].force, r0.sums[end].force) << "flags " << flags << ", pair " << k;
            EXPECT_EQ(r1.sums[end].n_cross_fs, r0.sums[end].n_cross_fs) << "flags " << flags;
            EXPECT_EQ(r1.sums[end].rolling, r0.sums[end].rolling) << "flags " << flags;
          }
        } else {
          EXPECT_EQ(r1.per_pair[k].force, r0.per_pair[k].force) << "flags " << flags << ", pair " << k;
          EXPECT_EQ(r1.per_pair[k].n_cross_fs, r0.per_pair[k].n_cross_fs) << "flags " << flags;
          EXPECT_EQ(r1.per_pair[k].rolling, r0.per_pair[k].rolling) << "flags " << flags;
        }
      }
      EXPECT_EQ(s1.contacts, s0.contacts) << "flags " << flags;
      EXPECT_EQ(s1.max_overlap_fraction, s0.max_overlap_fraction) << "flags " << flags;
    }
  }
  EXPECT_GT(dropped, 1000);  // the drop path was taken
}

// With the range test first the kernel keeps the close pairs (ClosePairs) from call to call
// and skips the others until some particle has moved a quarter of the margin. Particles that
// move, a little each call (the list held) and now and then more (a new check), with pairs
// coming into contact and leaving it, must give the bits of a kernel that checks every call
// (a fresh PairResults each time), on 1 and 2 threads.
TEST(PairKernel, ClosePairsKeptBetweenCallsChangeNoBit) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6));
  const Laws laws = make_laws(s);
  const double dt = 2e-9;
  for (unsigned flags : {kNormal | kTangential | kRolling, kNormal | kTangential | kVanDerWaals}) {
    for (int threads : {1, 2}) {
      Case kept = random_pairs(150, 7 + flags);
      kept.list.identity = next_list_identity();  // (a hand-made list is never cached)
      Case fresh = kept;
      PairResults r_kept;
      int held = 0, checked = 0, closed = 0;
      for (int call = 0; call < 60; ++call) {
        // a and b approach each other by 0.2 nm a call, each moving half of it (the margin is
        // 0.01 R = 5 nm, held while no particle has moved 1.25 nm), at call 30 by 3 nm, then
        // they part by 0.2 nm a call. (Held for twice that motion, the list misses a contact.)
        const double step = call < 30 ? 0.2e-9 : call == 30 ? 3e-9 : -0.2e-9;
        for (Case* c : {&kept, &fresh})
          for (std::size_t k = 0; k < c->list.size(); ++k) {
            const int a = c->list.i[k], b = c->list.j[k];
            const Vec3 towards_a = (c->p.position[a] - c->p.position[b]).normalized();
            c->p.position[a] -= 0.5 * step * towards_a;
            c->p.position[b] += 0.5 * step * towards_a;
          }
        const std::vector<double> reference_before = r_kept.close.reference;
        ForceInputs in{&kept.p, kept.p.velocity.data(), kept.p.angular_velocity.data(), Vec3::Zero(), dt};
        in.range_test_first = true;
        PairResults r_fresh;
        ForceStats s_kept, s_fresh;
        pair_kernel(flags)(laws, in, kept.list, r_kept, s_kept, threads);
        in.particles = &fresh.p;
        in.velocity = fresh.p.velocity.data();
        in.angular_velocity = fresh.p.angular_velocity.data();
        pair_kernel(flags)(laws, in, fresh.list, r_fresh, s_fresh, threads);
        ++(r_kept.close.reference == reference_before ? held : checked);
        closed += static_cast<int>(r_kept.close.pairs.size() < kept.list.size());
        ASSERT_EQ(s_kept.contacts, s_fresh.contacts) << "call " << call;
        for (std::size_t k = 0; k < kept.list.size(); ++k) {
          ASSERT_EQ(kept.list.history[k], fresh.list.history[k]) << "call " << call << ", pair " << k;
          const int a = kept.list.i[k];
          if (threads == 1) {
            ASSERT_EQ(r_kept.sums[a].force, r_fresh.sums[a].force) << "call " << call << ", pair " << k;
            ASSERT_EQ(r_kept.sums[a].n_cross_fs, r_fresh.sums[a].n_cross_fs) << "call " << call;
          } else {
            ASSERT_EQ(r_kept.per_pair[k].force, r_fresh.per_pair[k].force) << "call " << call << ", pair " << k;
            ASSERT_EQ(r_kept.per_pair[k].rolling, r_fresh.per_pair[k].rolling) << "call " << call;
          }
        }
      }
      EXPECT_GT(held, 30) << "flags " << flags << ", " << threads << " threads";  // the kept pairs were used
      EXPECT_GT(checked, 4);
      EXPECT_EQ(closed, 60);  // and some pairs skipped each time
    }
  }
}

// The step wave's pair loop (pair_wave, interactions.hpp) against the pair kernel: the same
// sums and histories, every particle moved (drift) before any pair reads it, and finished
// exactly once, in order, only when its sums are complete (they equal the kernel's final ones
// then). Many pairs a particle, partners spread over the particles (not neighbours in index),
// for every combination of laws, both forms, with and without the range test first.
struct RecordingStages final : WaveStages {
  const PairResults* results = nullptr;
  const PairResults* expected = nullptr;
  std::int64_t drifted = 0, finished = 0;
  bool in_order = true, complete = true;
  void drift(std::int64_t lo, std::int64_t hi) override {
    in_order = in_order && lo == drifted && hi > lo;
    drifted = hi;
  }
  void finish(std::int64_t lo, std::int64_t hi) override {
    in_order = in_order && lo == finished && hi > lo && hi <= drifted;
    for (std::int64_t a = lo; a < hi; ++a) {
      const PairSums& got = results->sums[a];
      const PairSums& want = expected->sums[a];
      complete = complete && got.force == want.force && got.n_cross_fs == want.n_cross_fs && got.rolling == want.rolling;
    }
    finished = hi;
  }
};

Case spread_pairs(int particles, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Case c;
  const double R = 0.5e-6;
  for (int a = 0; a < particles; ++a)  // on a line 1.9 R apart, velocities and spins random
    c.p.add(Vec3(1.9 * R * a, 0.0, 5e-6), R * (1.0 + 0.05 * u(rng)), 2500.0, Vec3(u(rng), u(rng), u(rng)) * 1e-2,
            Vec3(u(rng), u(rng), u(rng)) * 1e3);
  // Each particle paired with its next neighbour (touching) and with a few far ones (apart).
  std::uniform_int_distribution<int> partner(0, particles - 1);
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a + 1 < particles; ++a) {
    pairs.emplace_back(a, a + 1);
    for (int q = 0; q < 3; ++q) {
      const int b = partner(rng);
      if (b != a) pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const auto& [a, b] : pairs) {
    c.list.i.push_back(a);
    c.list.j.push_back(b);
    c.list.shift_x.push_back(0.0);
    c.list.shift_y.push_back(0.0);
    c.list.history.push_back(Vec3(u(rng), u(rng), u(rng)) * 1e-10);
  }
  c.list.dashpot_coefficient.assign(c.list.size(), 0.0);
  c.list.contact_normal.assign(c.list.size(), Vec3::UnitZ());
  return c;
}

TEST(PairKernel, StepWaveLoopEqualsTheKernel) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6));
  const Laws laws = make_laws(s);
  const double dt = 2e-9;
  std::int64_t finishes = 0;
  for (unsigned flags = 0; flags < kAllLaws; ++flags) {
    for (const bool range_first : {false, true}) {
      for (const bool portable : {false, true}) {
        Case direct = spread_pairs(700, 7 + flags);
        Case tested = direct;
        ForceInputs in{&direct.p, direct.p.velocity.data(), direct.p.angular_velocity.data(), Vec3::Zero(), dt};
        in.range_test_first = range_first;
        in.portable_forms = portable;
        PairResults r0, r1;
        ForceStats s0, s1, warm;
        // Both first through the kernel without advancing the histories (dt 0): with the range
        // test first that checks the close pairs, as the step before a wave has.
        direct.list.identity = tested.list.identity = 7;
        in.dt_history = 0.0;
        pair_kernel(flags)(laws, in, direct.list, r0, warm, 1);
        in.particles = &tested.p;
        pair_kernel(flags)(laws, in, tested.list, r1, warm, 1);
        ASSERT_EQ(tested.list.history, direct.list.history);
        in.particles = &direct.p;
        in.dt_history = dt;
        pair_kernel(flags)(laws, in, direct.list, r0, s0, 1);
        in.particles = &tested.p;
        in.velocity = tested.p.velocity.data();
        in.angular_velocity = tested.p.angular_velocity.data();
        RecordingStages stages;
        stages.results = &r1;
        stages.expected = &r0;
        pair_wave(flags)(laws, in, tested.list, r1, s1, stages);
        EXPECT_TRUE(stages.in_order) << "flags " << flags;
        EXPECT_TRUE(stages.complete) << "flags " << flags << ": a particle finished before its sums were";
        EXPECT_EQ(stages.drifted, 700);
        EXPECT_EQ(stages.finished, 700);
        EXPECT_EQ(tested.list.history, direct.list.history) << "flags " << flags;
        EXPECT_EQ(s1.contacts, s0.contacts) << "flags " << flags;
        EXPECT_EQ(s1.max_overlap_fraction, s0.max_overlap_fraction) << "flags " << flags;
        ++finishes;
      }
    }
  }
  EXPECT_EQ(finishes, 4 * static_cast<std::int64_t>(kAllLaws));
}

}  // namespace
}  // namespace packsim

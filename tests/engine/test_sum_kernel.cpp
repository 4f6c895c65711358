// The sum kernel (interactions.cpp): a particle's pair sums, plus the floor's force where the
// floor is in range, plus gravity, into force, torque and rolling torque, for every
// combination of floor laws, against the scalar floor laws (pair_forces) composed per
// particle: the same bits; and the floor history erased beyond the floor's range.
#include <gtest/gtest.h>

#include <random>

#include "kernels/interactions.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

TEST(SumKernel, FloorAndGravityAsTheScalarLawsForEveryCombination) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-6));
  const Laws laws = make_laws(s);
  const double dt = 2e-9, radius = 0.5e-6, cutoff = laws.vdw.cutoff_gap_m;
  ASSERT_GT(cutoff, 0.0);
  const Vec3 gravity(0.0, 0.0, -9.81);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto draw = [&] {  // three draws in a fixed order
    const double x = u(rng), y = u(rng), z = u(rng);
    return Vec3(x, y, z);
  };
  int touching = 0, in_vdw_range = 0, beyond = 0;
  for (unsigned flags = 0; flags < kAllLaws; ++flags) {
    Particles p;
    PairResults results;
    std::vector<Vec3> history;
    for (int a = 0; a < 120; ++a) {
      // Gaps from a 1 % overlap to twice the cut-off; a third of the spheres touch.
      const double gap = a % 3 == 0 ? -0.01 * radius * (0.5 + 0.5 * u(rng)) : cutoff * (1.0 + u(rng));
      p.add(Vec3(1e-5 * a, 0.0, radius + gap), radius * (1.0 + 0.1 * u(rng)), 2500.0, draw() * 1e-2,
            draw() * 1e3);
      p.position.back().z() = p.radius.back() + gap;
      results.sums.push_back(PairSums{draw() * 1e-9, draw() * 1e-9, std::abs(u(rng)) * 1e-9});
      history.push_back(a % 4 == 0 ? Vec3(Vec3::Zero()) : Vec3(draw() * 1e-10));
    }
    const PairResults before = results;
    const std::vector<Vec3> history_before = history;
    ForceInputs in{&p, p.velocity.data(), p.angular_velocity.data(), gravity, dt};
    ForceStats stats;
    PairList no_pairs;
    sum_kernel(flags)(laws, in, no_pairs, results, history, p, stats, 1);

    const bool floor_acts = (flags & (kNormal | kVanDerWaals)) != 0u;
    const double range = (flags & kVanDerWaals) != 0u ? cutoff : 0.0;
    std::int64_t contacts = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
      Vec3 f = before.sums[a].force, nxfs = before.sums[a].n_cross_fs;
      double roll = before.sums[a].rolling;
      Vec3 xi = history_before[a];
      const double gap = p.position[a].z() - p.radius[a];
      if (floor_acts && gap <= range) {
        const ContactGeometry g = floor_geometry(p, p.velocity.data(), p.angular_velocity.data(), a);
        const PairForces pf = pair_forces(flags, true, laws, g, xi, dt);
        f += pf.normal + pf.tangential + pf.vdw;
        nxfs += g.normal.cross(pf.tangential);
        if ((flags & kRolling) != 0u) roll += pf.normal_abs;
        if (gap < 0.0) ++contacts;
        (gap < 0.0 ? touching : in_vdw_range) += 1;
      } else if (floor_acts) {
        xi.setZero();  // beyond the floor's range: erased
        ++beyond;
      }
      f += p.mass[a] * gravity;
      EXPECT_EQ(p.force[a], f) << "flags " << flags << ", particle " << a;
      EXPECT_EQ(p.torque[a], -p.radius[a] * nxfs) << "flags " << flags << ", particle " << a;
      EXPECT_EQ(p.rolling_torque[a], laws.rolling_friction * p.radius[a] * roll) << "flags " << flags;
      EXPECT_EQ(history[a], xi) << "flags " << flags << ", particle " << a;
    }
    EXPECT_EQ(stats.contacts, contacts) << "flags " << flags;
  }
  EXPECT_GT(touching, 500);
  EXPECT_GT(in_vdw_range, 500);
  EXPECT_GT(beyond, 500);
}

}  // namespace
}  // namespace packsim

// The near/far pair lists against a brute-force search over periodic images, and the forces
// they give against a brute-force sum of Eq. 8 over every pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "scene/initial_state.hpp"
#include "kernels/interactions.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

// The paper's 1 µm scene (van der Waals on, cut-off 1.7 d) in a dense random column: N = 300
// at initial porosity 0.7 in a 6 d box gives ~50 listed pairs per particle, most of them far.
Scene dense_fine_scene() {
  Scene s = load_scene(std::string(PACKSIM_SOURCE_DIR) + "/scenes/paper.yaml",
                       {{"particles.diameter_m", "1e-6"}, {"particles.count", "300"},
                        {"box.width_diameters", "6"}, {"initial.porosity", "0.7"}});
  resolve_scene(s);
  return s;
}

// Minimum-image centre distance of (a, b) in a box periodic in x and y.
double min_image_distance(const Particles& p, std::size_t a, std::size_t b, double L) {
  Vec3 r = p.position[a] - p.position[b];
  r.x() -= L * std::round(r.x() / L);
  r.y() -= L * std::round(r.y() / L);
  return r.norm();
}

TEST(NeighbourList, NearAndFarPairsAreExactlyThePairsWithinReach) {
  const Scene s = dense_fine_scene();
  Simulation sim(s, initial_column(s));
  const Particles& p = sim.particles();
  const PairList& l = sim.pairs();
  const double L = s.width_diameters * s.diameter_m, skin = s.skin_diameters * s.diameter_m;
  const double reach = neighbour_reach_m(s);
  std::set<std::pair<int, int>> near, far;
  for (std::size_t k = 0; k < l.size(); ++k) near.insert({l.i[k], l.j[k]});
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::int32_t q = l.far_start[a]; q < l.far_start[a + 1]; ++q) far.insert({static_cast<int>(a), l.far_j[q]});
  std::size_t n_near = 0, n_far = 0;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (a == b) continue;
      const double dist = min_image_distance(p, a, b, L);
      const bool is_near = dist < p.radius[a] + p.radius[b] + skin, listed = dist < reach;
      const int i = static_cast<int>(std::min(a, b)), j = static_cast<int>(std::max(a, b));
      EXPECT_EQ(near.count({i, j}) == 1, listed && is_near) << a << " " << b << " at " << dist / s.diameter_m << " d";
      EXPECT_EQ(far.count({static_cast<int>(a), static_cast<int>(b)}) == 1, listed && !is_near)
          << a << " " << b << " at " << dist / s.diameter_m << " d";
      if (listed && is_near && a < b) ++n_near;
      if (listed && !is_near) ++n_far;
    }
  EXPECT_EQ(near.size(), n_near);
  EXPECT_EQ(far.size(), n_far);
  EXPECT_EQ(l.far_size() * 2, n_far);
  // The scene is what the split is for: most listed pairs far.
  EXPECT_GT(n_far / 2, 3 * n_near) << n_near << " near, " << n_far / 2 << " far pairs";
}

// Far shifts are kept as one-byte image codes: decoded, each is the −L round(r/L) the build
// computed from the wrapped positions, and the column has pairs across both periodic faces.
TEST(NeighbourList, FarShiftsDecodeToTheMinimumImage) {
  const Scene s = dense_fine_scene();
  Simulation sim(s, initial_column(s));
  const Particles& p = sim.particles();
  const PairList& l = sim.pairs();
  const double L = s.width_diameters * s.diameter_m;
  ASSERT_EQ(l.box_m, L);
  ASSERT_EQ(l.far_image.size(), l.far_j.size());
  int across_x = 0, across_y = 0;
  const auto shift = l.far_shift_table();
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::int32_t q = l.far_start[a]; q < l.far_start[a + 1]; ++q) {
      const Vec3 r = p.position[a] - p.position[l.far_j[q]];
      const PairList::FarShift& sh = shift[l.far_image[q]];
      EXPECT_EQ(sh.x, -L * std::round(r.x() / L)) << a << " " << l.far_j[q];
      EXPECT_EQ(sh.y, -L * std::round(r.y() / L)) << a << " " << l.far_j[q];
      across_x += sh.x != 0.0;
      across_y += sh.y != 0.0;
    }
  EXPECT_GT(across_x, 100);
  EXPECT_GT(across_y, 100);
}

// The forces of a column without contacts by brute force (gravity, the floor's and every
// pair's Eq. 8 over the minimum image), checked against the simulation's: sums of ≤ 60 terms
// in another order, so a few ulp of the largest pair force.
void expect_brute_force_van_der_waals_sum(const Scene& s, const Simulation& sim) {
  const Particles& p = sim.particles();
  const double L = s.width_diameters * s.diameter_m;
  const VanDerWaals vdw{s.material.hamaker_j, s.material.min_separation_m, *s.vdw_cutoff_gap_m};
  ASSERT_EQ(sim.last_stats().contacts, 0);
  double scale = 0.0;  // the largest pair force, for the tolerance
  std::vector<Vec3> expected(p.size(), Vec3::Zero());
  for (std::size_t a = 0; a < p.size(); ++a) {
    expected[a] = p.mass[a] * Vec3(0.0, 0.0, -s.gravity_m_s2);
    expected[a].z() -= vdw.floor(p.radius[a], p.position[a].z() - p.radius[a]);
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (a == b) continue;
      Vec3 r = p.position[a] - p.position[b];
      r.x() -= L * std::round(r.x() / L);
      r.y() -= L * std::round(r.y() / L);
      const double f = vdw.pair(p.radius[a], p.radius[b], r.norm() - p.radius[a] - p.radius[b]);
      expected[a] -= f * r.normalized();
      scale = std::max(scale, f);
    }
  }
  ASSERT_GT(scale, 0.0);
  for (std::size_t a = 0; a < p.size(); ++a)
    EXPECT_LT((p.force[a] - expected[a]).norm(), 1e-12 * scale)
        << "particle " << a << ": " << p.force[a].transpose() << " N, expected " << expected[a].transpose();
}

TEST(NeighbourList, SplitListsGiveTheBruteForceVanDerWaalsSum) {
  const Scene s = dense_fine_scene();
  const Simulation sim(s, initial_column(s));  // forces evaluated at construction: no contact yet
  expect_brute_force_van_der_waals_sum(s, sim);
}

// Every radius shrunk by a pseudo-random 0–10 % (no overlap can appear), so that each pair
// has its own Ri, Rj.
void shrink_radii(Particles& column) {
  for (std::size_t a = 0; a < column.size(); ++a)
    column.radius[a] *= 1.0 - 0.1 * static_cast<double>((a * 7919) % 101) / 100.0;
}

// The far kernel's path for unequal radii (each pair's law built from both radii) against
// the same brute-force sum: the column of dense_fine_scene with shrink_radii.
TEST(NeighbourList, UnequalRadiiGiveTheBruteForceVanDerWaalsSum) {
  const Scene s = dense_fine_scene();
  Particles column = initial_column(s);
  shrink_radii(column);
  const Simulation sim(s, column);
  ASSERT_NE(sim.particles().radius[0], sim.particles().radius[1]);
  expect_brute_force_van_der_waals_sum(s, sim);
}

// The far kernel's two vector forms (4-wide AVX2 where the processor has it, the portable
// 2-wide one) give the same bits, on 1 and 2 threads, monosized and with unequal radii: each
// lane does the scalar operation, so only a lane mixed up or a term summed out of order could
// tell them apart. (Without AVX2 both calls take the portable form: the test then checks
// only the thread counts.)
TEST(NeighbourList, FarKernelVectorFormsGiveTheSameBits) {
  const Scene s = dense_fine_scene();
  const VanDerWaals vdw{s.material.hamaker_j, s.material.min_separation_m, *s.vdw_cutoff_gap_m};
  for (const bool unequal : {false, true}) {
    Particles column = initial_column(s);
    if (unequal) shrink_radii(column);
    const Simulation sim(s, column);
    const Particles& p = sim.particles();
    const PairList& list = sim.pairs();
    ASSERT_GT(list.far_size(), 20 * p.size());
    std::vector<Vec3> reference;
    far_van_der_waals(vdw, list, p, 1, reference, FarLanes::portable);
    for (const int threads : {1, 2})
      for (const FarLanes lanes : {FarLanes::for_cpu, FarLanes::portable}) {
        std::vector<Vec3> sums;
        far_van_der_waals(vdw, list, p, threads, sums, lanes);
        ASSERT_EQ(sums.size(), p.size());
        for (std::size_t a = 0; a < p.size(); ++a)
          ASSERT_EQ(sums[a], reference[a]) << "particle " << a << ", " << threads << " threads, "
                                           << (lanes == FarLanes::portable ? "portable" : "for_cpu")
                                           << (unequal ? ", unequal radii" : "");
      }
  }
}

// Two spheres listed as a far pair (by hand: the kernel alone), moved closer than h_min, as a
// far pair could in principle get before the next build: the kernel takes Eq. 8 with the
// clamp (its value at h_min), not the squared-distance form (which would diverge at contact);
// beyond the cut-off it gives nothing; one and two threads give the same bits.
TEST(NeighbourList, FarKernelClampsBelowMinimumSeparationAndCutsOff) {
  const double R = 0.5e-6, hmin = 4e-10;
  const VanDerWaals vdw{6.5e-20, hmin, 1.7e-6};
  PairList list;
  list.box_m = 1.0;
  list.far_start = {0, 1, 2};
  list.far_j = {1, 0};
  list.far_image = {PairList::far_image_code(0, 0), PairList::far_image_code(0, 0)};
  list.index_far_rows();
  for (const double gap : {0.5 * hmin, 0.0, hmin, 1e-8, 1.69e-6, 1.71e-6}) {
    Particles p;
    p.add(Vec3(0.0, 0.0, 0.0), R, 2500.0);
    p.add(Vec3(2.0 * R + gap, 0.0, 0.0), R, 2500.0);
    std::vector<Vec3> one, two;
    far_van_der_waals(vdw, list, p, 1, one);
    far_van_der_waals(vdw, list, p, 2, two);
    const double expected = vdw.pair(R, R, gap);  // attraction: particle 0 pulled to +x
    if (expected == 0.0) {
      EXPECT_EQ(one[0].x(), 0.0) << "gap " << gap;
    } else {
      // Below h_min Eq. 8 itself (≲ 1e-15); above, the squared-distance form's bound
      // (test_force_vdw): at h = h_min it is 2e-12, the rounding of r² − (2R)² at a gap of
      // 4e-4 R.
      const double d = 2.0 * R + gap, amplification = d * d / (gap * (gap + 4.0 * R));
      const double bound = gap < hmin ? 1e-14 : 2.2e-16 * (12.0 + 6.0 * amplification);
      EXPECT_NEAR(one[0].x() / expected, 1.0, bound) << "gap " << gap;
    }
    EXPECT_EQ(one[1].x(), -one[0].x()) << "gap " << gap;
    EXPECT_EQ(one[0], two[0]) << "gap " << gap;
    EXPECT_EQ(one[1], two[1]) << "gap " << gap;
  }
}

}  // namespace
}  // namespace packsim

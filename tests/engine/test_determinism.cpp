// Same scene and seed: the same bits, twice and across 1 and 2 threads (fixed reduction order).
#include <gtest/gtest.h>

#include <random>

#include "scene/initial_state.hpp"
#include "scene/random.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

std::uint64_t run_hash(int threads, std::int64_t* contacts = nullptr) {
  // A dense 1 mm column (porosity 0.7) on the floor with every law on, vdW included, and
  // random velocities of up to 0.9 m/s (from their own seeded generator): thousands of
  // contacts form and break within the 6000 steps.
  const Scene s = testing::resolved_scene(
      "particles: {count: 300}\ninitial: {porosity: 0.7}\n",
      {{"run.threads", std::to_string(threads)}, {"run.seed", "11"}});
  Particles p = initial_column(s);
  std::mt19937_64 rng(3);
  for (auto& v : p.velocity) v = Vec3(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
  Simulation sim(s, p);
  EXPECT_EQ(sim.threads(), threads);
  std::int64_t c = 0;
  for (int k = 0; k < 6000; ++k) {
    sim.step();
    c += sim.last_stats().contacts;
  }
  if (contacts) *contacts = c;
  return sim.state_hash();
}

TEST(Determinism, SameSeedSameBits) {
  std::int64_t contacts = 0;
  const std::uint64_t a = run_hash(1, &contacts);
  EXPECT_GT(contacts, 10000);
  EXPECT_EQ(a, run_hash(1));
}

TEST(Determinism, OneAndTwoThreadsGiveTheSameBits) { EXPECT_EQ(run_hash(1), run_hash(2)); }

TEST(Determinism, DifferentSeedsDiffer) {
  const Scene a = testing::resolved_scene("particles: {count: 50}\n", {{"run.seed", "1"}});
  const Scene b = testing::resolved_scene("particles: {count: 50}\n", {{"run.seed", "2"}});
  EXPECT_NE(initial_column(a).position[0], initial_column(b).position[0]);
  EXPECT_EQ(initial_column(a).position[7], initial_column(a).position[7]);
}

}  // namespace
}  // namespace packsim

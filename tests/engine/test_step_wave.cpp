// The step wave (Simulation::step, interactions.hpp WaveStages): one thread's step as one pass
// over the particles must give the bits of the step taken stage by stage, through list builds,
// close-pair checks, floor contacts, held far forces and a state changed between steps.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "scene/initial_state.hpp"
#include "scene/random.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

using Wave = Simulation::StepWave;

Scene coarse_scene() {
  return testing::resolved_scene("particles: {count: 300}\ninitial: {porosity: 0.7}\n",
                                 {{"run.threads", "1"},
                                  {"run.seed", "11"},
                                  {"forces.particle.van_der_waals", "false"},
                                  {"forces.floor.van_der_waals", "false"}});
}

Particles shaken_column(const Scene& s, double speed_m_s) {
  Particles p = initial_column(s);
  std::mt19937_64 rng(3);
  for (auto& v : p.velocity)
    v = speed_m_s * Vec3(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
  return p;
}

// Steps a wave run and a stage-by-stage run of the same state side by side; every step's
// state, forces and contact count must agree to the bit.
void expect_same_bits(const Scene& s, const Particles& p, int steps, std::int64_t* wave_steps = nullptr) {
  Simulation wave(s, p), stages(s, p);
  wave.set_step_wave(Wave::always);
  stages.set_step_wave(Wave::never);
  for (int k = 0; k < steps; ++k) {
    wave.step();
    stages.step();
    ASSERT_EQ(wave.state_hash(), stages.state_hash()) << "step " << k + 1;
    ASSERT_EQ(wave.last_stats().contacts, stages.last_stats().contacts) << "step " << k + 1;
  }
  const Particles& a = static_cast<const Simulation&>(wave).particles();
  const Particles& b = static_cast<const Simulation&>(stages).particles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.force[i], b.force[i]) << i;
    ASSERT_EQ(a.torque[i], b.torque[i]) << i;
    ASSERT_EQ(a.rolling_torque[i], b.rolling_torque[i]) << i;
  }
  EXPECT_EQ(wave.pairs().history, stages.pairs().history);
  EXPECT_EQ(stages.wave_steps(), 0);
  EXPECT_EQ(wave.pairs().builds, stages.pairs().builds);
  EXPECT_GE(wave.pairs().builds, 3) << "fewer than two list builds in the steps: the switch between the two is not covered";
  if (wave_steps) *wave_steps = wave.wave_steps();
}

TEST(StepWave, DenseColumnEveryLawSameBits) {
  // A shaken 1 mm column on the floor with every contact law on (van der Waals off, as at
  // 1 mm in the paper: with it every step updates the far pairs, which no wave does): contacts
  // form and break, the list is rebuilt, the close pairs are checked again.
  const Scene s = coarse_scene();
  std::int64_t waves = 0;
  expect_same_bits(s, shaken_column(s, 0.9), 4000, &waves);
  EXPECT_GT(waves, 2000) << "most steps should be waves";
}

TEST(StepWave, FineVanDerWaalsHeldFarForcesSameBits) {
  // 10 µm with van der Waals, shaken (0.25 m/s: a list build every few hundred steps of
  // 6e-10 s): far pairs, held between updates every 4 steps (the steps that
  // update them are taken stage by stage); the near pairs are all ranged (cut-off > skin).
  const Scene s = testing::resolved_scene(
      "particles: {count: 200, diameter_m: 1.0e-5}\ninitial: {porosity: 0.7}\n",
      {{"run.threads", "1"}, {"run.seed", "5"}, {"van_der_waals.far_update_interval_steps", "4"}});
  std::int64_t waves = 0;
  expect_same_bits(s, shaken_column(s, 0.5), 3000, &waves);
  EXPECT_GT(waves, 1000);
}

TEST(StepWave, StateChangedBetweenStepsIsNotPredicted) {
  // A particle moved by a caller between steps (Simulation::particles) must be seen by the
  // next step: here it moves by more than the skin, so that step must build a list; a wave
  // on the prediction made before the move would not (and would fail its own check).
  const Scene s = coarse_scene();
  const Particles p = shaken_column(s, 0.9);
  Simulation wave(s, p), stages(s, p);
  wave.set_step_wave(Wave::always);
  stages.set_step_wave(Wave::never);
  for (int k = 0; k < 200; ++k) wave.step(), stages.step();
  const std::int64_t builds = wave.pairs().builds;
  std::size_t top = 0;  // the highest sphere, moved up (nothing above it to overlap)
  for (std::size_t i = 0; i < p.size(); ++i)
    if (stages.particles().position[i].z() > stages.particles().position[top].z()) top = i;
  for (Simulation* sim : {&wave, &stages}) sim->particles().position[top].z() += 0.4 * s.diameter_m;
  wave.step();
  stages.step();
  EXPECT_EQ(wave.pairs().builds, builds + 1);
  EXPECT_EQ(wave.state_hash(), stages.state_hash());
  for (int k = 0; k < 200; ++k) wave.step(), stages.step();
  EXPECT_EQ(wave.state_hash(), stages.state_hash());
  EXPECT_GT(wave.wave_steps(), 100);
}

TEST(StepWave, AutomaticOnlyFromItsSize) {
  const Scene s = testing::resolved_scene("particles: {count: 300}\n", {{"run.threads", "1"}});
  Simulation sim(s, initial_column(s));
  for (int k = 0; k < 50; ++k) sim.step();
  EXPECT_EQ(sim.wave_steps(), 0) << "N = 300 is below kStepWaveMinParticles";
}

}  // namespace
}  // namespace packsim

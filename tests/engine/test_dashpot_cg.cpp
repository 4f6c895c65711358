// The implicit dashpot's two solvers (Gauss–Seidel, conjugate gradients) on a network of 48
// spheres with loops, against a direct solve of the coupled backward-Euler system; and the
// conjugate-gradient warm start (integrator.dashpot_warm_start): same answer, fewer passes,
// cold after a list build, carried by a checkpoint.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>

#include "io/checkpoint.hpp"
#include "integrate/dashpot_implicit.hpp"
#include "forces/hertz_normal.hpp"
#include "scene/initial_state.hpp"
#include "run/simulation.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

// A 4 × 4 × 3 simple-cubic block of 1 µm spheres, each pressed onto its lattice neighbours
// (overlap 8 nm, the van der Waals-loaded overlap at 1 µm) and the bottom layer onto the
// floor: 104 pair contacts in closed loops plus 16 floor contacts, random velocities
// (±0.05 m/s). dt is chosen so that c dt/m* ≈ 50 per pair: the 1 µm regime at safety
// factor 0.2, where Gauss–Seidel needs tens of sweeps.
struct Network {
  Particles p;
  PairList list;
  HertzDashpot hertz{1.0e10, 2.0e-5, false};  // E (Pa), γ_n (s)
  double dt = 0.0;

  Network() {
    const double R = 0.5e-6, rho = 2500.0, xi = 8e-9, s = 2.0 * R - xi;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (int z = 0; z < 3; ++z)
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
          p.add(Vec3(x * s, y * s, R - 0.5 * xi + z * s), R, rho, Vec3(u(rng), u(rng), u(rng)));
    const int n = static_cast<int>(p.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        const Vec3 r = p.position[a] - p.position[b];
        if (r.norm() >= 2.0 * R) continue;
        list.i.push_back(a);
        list.j.push_back(b);
        list.contact_normal.push_back(r.normalized());
        list.dashpot_coefficient.push_back(hertz.damping_coefficient(2.0 * R - r.norm(), 0.5 * R));
      }
    dt = 50.0 * (0.5 * p.mass[0]) / list.dashpot_coefficient[0];
  }

  // v⁺ of (M + dt C) v⁺ = M v̂ by a dense LDLT solve.
  Eigen::VectorXd direct() const {
    const int n = static_cast<int>(p.size());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    Eigen::VectorXd b(3 * n);
    for (int a = 0; a < n; ++a) {
      A.block<3, 3>(3 * a, 3 * a) += p.mass[a] * Eigen::Matrix3d::Identity();
      b.segment<3>(3 * a) = p.mass[a] * p.velocity[a];
      const double floor_overlap = p.radius[a] - p.position[a].z();
      if (floor_overlap > 0.0) A(3 * a + 2, 3 * a + 2) += dt * hertz.damping_coefficient(floor_overlap, p.radius[a]);
    }
    for (std::size_t k = 0; k < list.i.size(); ++k) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * n);
      g.segment<3>(3 * list.i[k]) = list.contact_normal[k];
      g.segment<3>(3 * list.j[k]) = -list.contact_normal[k];
      A += dt * list.dashpot_coefficient[k] * g * g.transpose();
    }
    return A.ldlt().solve(b);
  }

  static Eigen::VectorXd flat(const Particles& q) {
    Eigen::VectorXd v(3 * q.size());
    for (std::size_t a = 0; a < q.size(); ++a) v.segment<3>(3 * a) = q.velocity[a];
    return v;
  }

  // Relative error |v⁺ − v_direct| / |v̂| of one application with these settings.
  double error(ImplicitDashpot::Solver solver, double tolerance, int max_sweeps, int* sweeps = nullptr,
               double* removed = nullptr, bool floor = true) const {
    ImplicitDashpot d{hertz, true, floor};
    d.solver = solver;
    d.tolerance = tolerance;
    d.max_sweeps = max_sweeps;
    Particles q = p;
    const double e = d.apply(list, q, dt);
    if (sweeps != nullptr) *sweeps = d.last_sweeps;
    if (removed != nullptr) *removed = e;
    return (flat(q) - direct()).norm() / flat(p).norm();
  }
};

using Solver = ImplicitDashpot::Solver;

TEST(DashpotSolvers, TheNetworkHasLoopsAndIsStiff) {
  const Network t;
  EXPECT_EQ(t.list.i.size(), 104u);  // lattice edges: 3·4·3 (x) + 4·3·3 (y) + 4·4·2 (z)
  EXPECT_GT(t.error(Solver::kGaussSeidel, 1e-6, 1), 1e-2);  // one sweep is far off
}

TEST(DashpotSolvers, BothConvergeToTheDirectSolve) {
  const Network t;
  int gs = 0, cg = 0;
  const double e_gs = t.error(Solver::kGaussSeidel, 1e-14, 100000, &gs);
  const double e_cg = t.error(Solver::kConjugateGradient, 1e-14, 100000, &cg);
  std::printf("to 1e-14: Gauss-Seidel %d sweeps, error %.3g; CG %d iterations, error %.3g\n", gs, e_gs, cg, e_cg);
  EXPECT_LT(e_gs, 1e-10);
  EXPECT_LT(e_cg, 1e-10);
}

TEST(DashpotSolvers, AtTheDefaultToleranceCgIsAsCloseAsGaussSeidel) {
  // The default stopping rule (1e-6 of the first correction, at most 50) in both solvers:
  // the conjugate-gradient answer must be at least as close to the direct solve.
  const Network t;
  int gs = 0, cg = 0;
  const double e_gs = t.error(Solver::kGaussSeidel, 1e-6, 50, &gs);
  const double e_cg = t.error(Solver::kConjugateGradient, 1e-6, 50, &cg);
  std::printf("default tolerance: Gauss-Seidel %d sweeps, error %.3g; CG %d iterations, error %.3g\n", gs, e_gs,
              cg, e_cg);
  EXPECT_LE(e_cg, e_gs);
  EXPECT_LT(e_cg, 1e-5);
  EXPECT_LT(cg, gs);
}

TEST(DashpotSolvers, CgConservesMomentumAndDissipates) {
  const Network t;
  ImplicitDashpot d{t.hertz, true, false};  // pairs only: momentum is then conserved
  d.solver = Solver::kConjugateGradient;
  Particles q = t.p;
  const double removed = d.apply(t.list, q, t.dt);
  Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
  double ke0 = 0.0, ke1 = 0.0;
  for (std::size_t a = 0; a < q.size(); ++a) {
    p0 += t.p.mass[a] * t.p.velocity[a];
    p1 += q.mass[a] * q.velocity[a];
    ke0 += 0.5 * q.mass[a] * t.p.velocity[a].squaredNorm();
    ke1 += 0.5 * q.mass[a] * q.velocity[a].squaredNorm();
  }
  EXPECT_LT((p1 - p0).norm(), 1e-12 * t.p.mass[0] * 0.05 * std::sqrt(48.0));
  EXPECT_GT(removed, 0.0);
  EXPECT_NEAR(removed, ke0 - ke1, 1e-9 * ke0);  // the energy it reports is the energy it removed
}

TEST(DashpotSolvers, CgIsExactInOneIterationForOneContact) {
  Network t;
  t.list.i.resize(1);
  t.list.j.resize(1);
  t.list.contact_normal.resize(1);
  t.list.dashpot_coefficient.resize(1);
  ImplicitDashpot d{t.hertz, true, false};
  d.solver = Solver::kConjugateGradient;
  Particles q = t.p;
  d.apply(t.list, q, t.dt);
  EXPECT_EQ(d.last_sweeps, 1);
  const Vec3 n = t.list.contact_normal[0];
  const int a = t.list.i[0], b = t.list.j[0];
  const double u0 = (t.p.velocity[a] - t.p.velocity[b]).dot(n), u1 = (q.velocity[a] - q.velocity[b]).dot(n);
  const double lambda = t.dt * t.list.dashpot_coefficient[0] / (0.5 * t.p.mass[0]);
  EXPECT_NEAR(u1, u0 / (1.0 + lambda), 1e-12 * std::abs(u0));
}

// The lattice has so few distinct eigenvalues that CG solves it in ≈ 5 iterations; a formed
// bed has not. Disorder: each contact's dashpot coefficient scaled by 0.2–2 (the spread of
// overlaps in a bed) and its normal tilted by up to ≈ 0.2 rad. The system stays SPD and
// direct() solves the same one.
Network disordered() {
  Network t;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> scale(0.2, 2.0), tilt(-0.2, 0.2);
  for (std::size_t k = 0; k < t.list.i.size(); ++k) {
    t.list.dashpot_coefficient[k] *= scale(rng);
    t.list.contact_normal[k] = (t.list.contact_normal[k] + Vec3(tilt(rng), tilt(rng), tilt(rng))).normalized();
  }
  return t;
}

// Warm start. Two applications on the same network: the second starts from the first's
// impulses. From the same v̂ that is the answer already (within the tolerance); from a v̂
// nudged by 1 % it is close to it. Either way the result must be as close to the direct
// solve as a cold start's, in fewer passes.
TEST(DashpotWarmStart, FromTheSameSystemItStopsAfterOnePass) {
  const Network t = disordered();
  ImplicitDashpot d{t.hertz, true, true};
  d.solver = Solver::kConjugateGradient;
  d.warm_start = true;
  Particles q = t.p;
  d.apply(t.list, q, t.dt);
  const int cold = d.last_sweeps;
  Particles q2 = t.p;
  d.apply(t.list, q2, t.dt);
  std::printf("same system: cold %d passes, warm %d\n", cold, d.last_sweeps);
  EXPECT_EQ(d.last_sweeps, 1);
  EXPECT_LT((Network::flat(q2) - t.direct()).norm() / Network::flat(t.p).norm(), 1e-5);
  EXPECT_GT(cold, 10);
}

TEST(DashpotWarmStart, ANudgedSystemIsSolvedAsWellInFewerPasses) {
  Network t = disordered();
  ImplicitDashpot warm{t.hertz, true, true}, cold{t.hertz, true, true};
  warm.solver = cold.solver = Solver::kConjugateGradient;
  warm.warm_start = true;
  Particles q = t.p;
  warm.apply(t.list, q, t.dt);  // the guess: the impulses of the un-nudged system
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.99, 1.01);
  for (Vec3& v : t.p.velocity) v *= u(rng);
  Particles qw = t.p, qc = t.p;
  warm.apply(t.list, qw, t.dt);
  cold.apply(t.list, qc, t.dt);
  const double ew = (Network::flat(qw) - t.direct()).norm() / Network::flat(t.p).norm();
  const double ec = (Network::flat(qc) - t.direct()).norm() / Network::flat(t.p).norm();
  std::printf("nudged 1 %%: warm %d passes, error %.3g; cold %d passes, error %.3g\n", warm.last_sweeps, ew,
              cold.last_sweeps, ec);
  EXPECT_LT(warm.last_sweeps, cold.last_sweeps);
  EXPECT_LT(ew, 1e-5);
  EXPECT_LT(ec, 1e-5);
}

TEST(DashpotWarmStart, AfterAListBuildTheSolveIsColdToTheBit) {
  // A build renumbers the pairs, so impulses stored by pair index mean nothing: the solve must
  // start from zero and give exactly the cold solver's velocities.
  Network t = disordered();
  ImplicitDashpot warm{t.hertz, true, true}, cold{t.hertz, true, true};
  warm.solver = cold.solver = Solver::kConjugateGradient;
  warm.warm_start = true;
  Particles q = t.p;
  warm.apply(t.list, q, t.dt);
  ++t.list.builds;
  Particles qw = t.p, qc = t.p;
  warm.apply(t.list, qw, t.dt);
  cold.apply(t.list, qc, t.dt);
  EXPECT_EQ(warm.last_sweeps, cold.last_sweeps);
  for (std::size_t a = 0; a < qw.size(); ++a)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(qw.velocity[a][c], qc.velocity[a][c]) << "particle " << a;
}

// apply()'s reuse of the system it built: a second application with the same force
// evaluation number and dt (the next half kick, no drift between) skips the build and must
// give, bit for bit, what a build from scratch gives, with both solvers and with a warm
// start; a new number builds it again (here with changed coefficients).
TEST(DashpotReuse, TheSameForcesGiveTheBitsOfAFreshBuild) {
  for (const auto solver : {Solver::kGaussSeidel, Solver::kConjugateGradient}) {
    Network t = disordered();
    ImplicitDashpot reused{t.hertz, true, true}, fresh{t.hertz, true, true};
    reused.solver = fresh.solver = solver;
    reused.warm_start = fresh.warm_start = solver == Solver::kConjugateGradient;
    Particles qr = t.p, qf = t.p;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> kick(-0.01, 0.01);
    for (int round = 0; round < 6; ++round) {
      if (round == 3)  // a new force evaluation: other coefficients
        for (double& c : t.list.dashpot_coefficient) c *= 1.5;
      const std::int64_t forces = round < 3 ? 1 : 2;
      reused.apply(t.list, qr, t.dt, forces);
      fresh.apply(t.list, qf, t.dt);
      EXPECT_EQ(reused.last_sweeps, fresh.last_sweeps) << "round " << round;
      for (std::size_t a = 0; a < qr.size(); ++a) {
        for (int c = 0; c < 3; ++c) ASSERT_EQ(qr.velocity[a][c], qf.velocity[a][c]) << "round " << round << ", particle " << a;
        const Vec3 dv(kick(rng), kick(rng), kick(rng));  // the half kick between applications
        qr.velocity[a] += dv;
        qf.velocity[a] += dv;
      }
    }
  }
}

// A settling 1 µm column in the implicit CG mode (contacts form within a few hundred steps:
// van der Waals pulls at ~1e5 g): a checkpoint carries the warm start's impulses, so the
// resumed run gives the unbroken one's bits; and the warm start changes the run (else this
// would test nothing) while using fewer passes.
TEST(DashpotWarmStart, ACheckpointResumesToTheSameBits) {
  const std::string yaml =
      "particles: {diameter_m: 1.0e-6, count: 300}\nbox: {width_diameters: 6}\n"
      "initial: {porosity: 0.7}\nend: {max_time_s: 4.0e-6}\n"
      "integrator: {scheme: implicit_dashpot, dashpot_solver: conjugate_gradient}\n"
      "time_step: {value_s: 2.0e-9}\n";
  const Scene s = testing::resolved_scene(yaml, {});
  ASSERT_TRUE(s.dashpot_warm_start);  // the default
  const std::string path = ::testing::TempDir() + "/dashpot-warm.ckpt";
  Simulation a(s, initial_column(s));
  const RunSummary ra = a.run({}, [&](const Simulation& sim) {
    if (sim.steps() == 1501) write_checkpoint(path, sim);
  });
  ASSERT_GT(a.steps(), 1600);
  ASSERT_GT(a.last_stats().contacts, 50);
  Simulation b = read_checkpoint(path, s);
  EXPECT_EQ(b.steps(), 1501);
  b.run();
  EXPECT_EQ(b.state_hash(), a.state_hash());
  const Scene cold_scene = testing::resolved_scene(yaml, {{"integrator.dashpot_warm_start", "false"}});
  Simulation c(cold_scene, initial_column(cold_scene));
  const RunSummary rc = c.run();
  EXPECT_NE(c.state_hash(), a.state_hash());
  std::printf("passes per application: warm %.2f, cold %.2f\n", ra.dashpot_mean_sweeps, rc.dashpot_mean_sweeps);
  EXPECT_LT(ra.dashpot_mean_sweeps, rc.dashpot_mean_sweeps);
}

TEST(DashpotSolvers, CgWithClippedTensionIsRefused) {
  EXPECT_THROW(testing::resolved_scene(testing::isolated_yaml(1e-6),
                                       {{"integrator.scheme", "implicit_dashpot"},
                                        {"integrator.dashpot_solver", "conjugate_gradient"},
                                        {"forces.dashpot_tension", "clip"}}),
               SceneError);
  EXPECT_NO_THROW(testing::resolved_scene(testing::isolated_yaml(1e-6),
                                          {{"integrator.scheme", "implicit_dashpot"},
                                           {"integrator.dashpot_solver", "conjugate_gradient"}}));
}

}  // namespace
}  // namespace packsim

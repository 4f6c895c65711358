// The implicit dashpot's two solvers (Gauss–Seidel, conjugate gradients) on a network of 48
// spheres with loops, against a direct solve of the coupled backward-Euler system.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>

#include "dashpot_implicit.hpp"
#include "forces/hertz_normal.hpp"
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

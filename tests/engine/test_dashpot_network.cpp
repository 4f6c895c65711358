// The implicit dashpot on a closed loop of contacts: its Gauss–Seidel sweeps against a
// direct solve of the coupled backward-Euler system (M + dt C) v⁺ = M v̂.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "integrate/dashpot_implicit.hpp"
#include "forces/hertz_normal.hpp"

namespace packsim {
namespace {

// Three 1 µm spheres in mutual contact in the x–z plane, two on the floor and one on top,
// with velocities that load every contact: the triangle whose overlaps ratcheted up under a
// single sweep at safety factor 0.2 (engine/README.md).
struct Triangle {
  Particles p;
  PairList list;
  HertzDashpot hertz{1.0e10, 2.0e-5, false};  // E (Pa), γ_n (s)
  double overlap_m = 8e-9;                    // ≈ the van der Waals-loaded overlap at 1 µm

  Triangle() {
    const double R = 0.5e-6, rho = 2500.0, s = 2.0 * R - overlap_m;  // centre distance
    const double zf = R - 0.5 * overlap_m;                             // floor overlap ξ/2
    p.add(Vec3(0.0, 0.0, zf), R, rho, Vec3(0.02, 0.01, -0.03));
    p.add(Vec3(s, 0.0, zf), R, rho, Vec3(-0.04, 0.0, 0.01));
    p.add(Vec3(0.5 * s, 0.0, zf + s * std::sqrt(0.75)), R, rho, Vec3(0.01, -0.02, -0.05));
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (const auto& ij : pairs) {
      list.i.push_back(ij[0]);
      list.j.push_back(ij[1]);
      const Vec3 r = p.position[ij[0]] - p.position[ij[1]];
      list.contact_normal.push_back(r.normalized());
      const double xi = 2.0 * R - r.norm();
      list.dashpot_coefficient.push_back(hertz.damping_coefficient(xi, 0.5 * R));
    }
  }

  // v⁺ of the coupled system, by a dense LDLT solve (9 unknowns).
  Eigen::VectorXd direct(double dt) const {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(9, 9);
    Eigen::VectorXd b(9);
    for (int a = 0; a < 3; ++a) {
      A.block<3, 3>(3 * a, 3 * a) += p.mass[a] * Eigen::Matrix3d::Identity();
      b.segment<3>(3 * a) = p.mass[a] * p.velocity[a];
      const double floor_overlap = p.radius[a] - p.position[a].z();
      if (floor_overlap > 0.0)
        A(3 * a + 2, 3 * a + 2) += dt * hertz.damping_coefficient(floor_overlap, p.radius[a]);
    }
    for (std::size_t k = 0; k < list.i.size(); ++k) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(9);  // u_k = g · v
      g.segment<3>(3 * list.i[k]) = list.contact_normal[k];
      g.segment<3>(3 * list.j[k]) = -list.contact_normal[k];
      A += dt * list.dashpot_coefficient[k] * g * g.transpose();
    }
    return A.ldlt().solve(b);
  }

  static Eigen::VectorXd flat(const Particles& q) {
    Eigen::VectorXd v(9);
    for (int a = 0; a < 3; ++a) v.segment<3>(3 * a) = q.velocity[a];
    return v;
  }
  static Vec3 momentum(const Particles& q) {
    Vec3 m = Vec3::Zero();
    for (int a = 0; a < 3; ++a) m += q.mass[a] * q.velocity[a];
    return m;
  }
};

// dt with c dt/m* ≈ 50 per contact: the 1 µm regime at safety factor 0.2.
double stiff_dt(const Triangle& t) {
  const double mstar = 0.5 * t.p.mass[0];
  return 50.0 * mstar / t.list.dashpot_coefficient[0];
}

TEST(ImplicitDashpotNetwork, SweepsConvergeToTheCoupledSolve) {
  Triangle t;
  const double dt = stiff_dt(t);
  const Eigen::VectorXd expected = t.direct(dt);
  ImplicitDashpot dashpot{t.hertz, true, true};
  dashpot.tolerance = 1e-13;
  dashpot.max_sweeps = 10000;
  Particles q = t.p;
  dashpot.apply(t.list, q, dt);
  const Eigen::VectorXd got = Triangle::flat(q);
  // Scale: the initial speeds, ~0.05 m/s. Tolerance 1e-9 of it: the sweeps stop at 1e-13 of
  // the first correction; what is left is round-off and the last sweep's residual.
  EXPECT_LT((got - expected).norm(), 1e-9 * Triangle::flat(t.p).norm())
      << "sweeps used: " << dashpot.last_sweeps;
  EXPECT_GT(dashpot.last_sweeps, 2);  // a loop does need more than one sweep
  std::printf("triangle, c dt/m* = 50: %d sweeps to 1e-13, |v - v_direct| = %.3g m/s\n",
              dashpot.last_sweeps, (got - expected).norm());
}

TEST(ImplicitDashpotNetwork, OneSweepIsNotTheSolutionOfALoop) {
  // Why sweeps repeat: one sweep leaves relative velocities of the order of the input in the
  // loop (the error that ratcheted the 1 µm overlaps). Measured here, not assumed.
  Triangle t;
  const double dt = stiff_dt(t);
  const Eigen::VectorXd expected = t.direct(dt);
  ImplicitDashpot one{t.hertz, true, true};
  one.max_sweeps = 1;
  Particles q = t.p;
  one.apply(t.list, q, dt);
  const double err = (Triangle::flat(q) - expected).norm() / Triangle::flat(t.p).norm();
  std::printf("triangle, one sweep: relative error %.3g\n", err);
  EXPECT_GT(err, 1e-2);
}

TEST(ImplicitDashpotNetwork, DefaultSettingsConvergeAndConserveMomentum) {
  Triangle t;
  const double dt = stiff_dt(t);
  const Eigen::VectorXd expected = t.direct(dt);
  ImplicitDashpot dashpot{t.hertz, true, false};  // pairs only: momentum is then conserved
  Particles q = t.p;
  const double removed = dashpot.apply(t.list, q, dt);
  EXPECT_LT(dashpot.last_sweeps, dashpot.max_sweeps);
  const Vec3 p0 = Triangle::momentum(t.p), p1 = Triangle::momentum(q);
  EXPECT_LT((p1 - p0).norm(), 1e-12 * t.p.mass[0] * 0.05);
  EXPECT_GT(removed, 0.0);  // the converged implicit dashpot dissipates
  (void)expected;
}

TEST(ImplicitDashpotNetwork, SingleContactNeedsOneSweep) {
  Triangle t;
  t.list.i.resize(1);
  t.list.j.resize(1);
  t.list.contact_normal.resize(1);
  t.list.dashpot_coefficient.resize(1);
  ImplicitDashpot dashpot{t.hertz, true, false};
  Particles q = t.p;
  dashpot.apply(t.list, q, stiff_dt(t));
  EXPECT_LE(dashpot.last_sweeps, 2);  // the second sweep finds nothing left to correct
  const Vec3 n = t.list.contact_normal[0];
  const double u0 = (t.p.velocity[0] - t.p.velocity[1]).dot(n), u1 = (q.velocity[0] - q.velocity[1]).dot(n);
  const double lambda = stiff_dt(t) * t.list.dashpot_coefficient[0] / (0.5 * t.p.mass[0]);
  EXPECT_NEAR(u1, u0 / (1.0 + lambda), 1e-12 * std::abs(u0));
}

}  // namespace
}  // namespace packsim

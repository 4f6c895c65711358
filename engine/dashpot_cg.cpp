// The implicit dashpot's coupled system solved by preconditioned conjugate gradients
// (integrator.dashpot_solver: conjugate_gradient; derivation of the system in
// dashpot_implicit.hpp).
//
// Unknowns: the impulse J_k of every contact k of the step. With G the map from particle
// velocities to contact normal velocities (u_k = n̂_k·(v_a − v_b); floor: v_a,z) and M the
// masses, the backward-Euler dashpot J = −c dt u⁺ with v⁺ = v̂ + M⁻¹ Gᵀ J reads
//
//     A J = b,   A = diag(1/(c dt)) + G M⁻¹ Gᵀ,   b = −G v̂,
//
// A symmetric positive definite. Gauss–Seidel on A (one row: δ = (b_k − (A J)_k)/A_kk) is
// exactly the sweep of dashpot_implicit.cpp; it converges linearly, by a factor ≈ 0.8 per
// sweep in a settled 1 µm bed at c dt/m* ≈ 50 (≈ 40 sweeps to 1e-6). Conjugate gradients,
// preconditioned by diag(A), need fewer passes, and each pass has no sequential dependency
// between contacts.
//
// Stopping rule, the Gauss–Seidel one in the same units: z = diag(A)⁻¹ r is the impulse a
// Jacobi step would add, z_k/m*_k its velocity correction; stop when max_k |z_k|/m*_k is
// below `tolerance` times its value at J = 0 (the first sweep's correction), or after
// `max_sweeps` iterations. Everything is serial in contact order: the bits do not depend on
// the thread count.
#include <algorithm>
#include <cmath>

#include "dashpot_implicit.hpp"

namespace packsim {

double ImplicitDashpot::solve_conjugate_gradient(Particles& p) const {
  const std::size_t m = contacts_.size(), n = p.size();
  Vec3* v = p.velocity.data();
  const double* im = p.inv_mass.data();

  // The contacts as arrays; a floor contact gets the phantom particle n (zero velocity,
  // zero inverse mass), so that every row reads n̂·(w_a − w_b) without a branch.
  CgScratch& s = cg_;
  s.a.resize(m);
  s.b.resize(m);
  for (auto* x : {&s.nx, &s.ny, &s.nz, &s.inv_cdt, &s.inv_diag, &s.inv_mass, &s.j, &s.r, &s.z, &s.d, &s.q})
    x->resize(m);
  s.w.assign(3 * (n + 1), 0.0);
  s.im.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) s.im[i] = im[i];
  for (std::size_t k = 0; k < m; ++k) {
    const Contact& q = contacts_[k];
    s.a[k] = q.a;
    s.b[k] = q.b < 0 ? static_cast<std::int32_t>(n) : q.b;
    s.nx[k] = q.normal.x();
    s.ny[k] = q.normal.y();
    s.nz[k] = q.normal.z();
    s.inv_cdt[k] = 1.0 / q.c_dt;
    s.inv_diag[k] = 1.0 / (1.0 / q.c_dt + 1.0 / q.mass);  // diag(A)⁻¹
    s.inv_mass[k] = 1.0 / q.mass;
  }
  double* w = s.w.data();
  const double* pim = s.im.data();
  // q = A d (w = M⁻¹ Gᵀ d per particle, then q = G w + d/(c dt)); returns d·q.
  const auto multiply = [&]() {
    std::fill(s.w.begin(), s.w.end(), 0.0);
    for (std::size_t k = 0; k < m; ++k) {
      const std::int32_t a = s.a[k], b = s.b[k];
      const double xa = s.d[k] * pim[a], xb = s.d[k] * pim[b];
      w[3 * a] += xa * s.nx[k];
      w[3 * a + 1] += xa * s.ny[k];
      w[3 * a + 2] += xa * s.nz[k];
      w[3 * b] -= xb * s.nx[k];
      w[3 * b + 1] -= xb * s.ny[k];
      w[3 * b + 2] -= xb * s.nz[k];
    }
    double dq = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      const std::int32_t a = s.a[k], b = s.b[k];
      s.q[k] = ((w[3 * a] - w[3 * b]) * s.nx[k] + (w[3 * a + 1] - w[3 * b + 1]) * s.ny[k]) +
               (w[3 * a + 2] - w[3 * b + 2]) * s.nz[k] + s.d[k] * s.inv_cdt[k];
      dq += s.d[k] * s.q[k];
    }
    return dq;
  };

  for (std::size_t k = 0; k < m; ++k) {  // r = b − A·0 = −G v̂; z = diag(A)⁻¹ r; d = z
    const Contact& q = contacts_[k];
    s.r[k] = -q.normal_velocity(v);
    s.j[k] = 0.0;
  }
  double first = 0.0, rz = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    s.z[k] = s.d[k] = s.r[k] * s.inv_diag[k];
    first = std::max(first, std::abs(s.z[k]) * s.inv_mass[k]);  // velocity correction, m/s
    rz += s.r[k] * s.z[k];
  }
  last_sweeps = 0;
  last_converged = !(first > 0.0);
  for (int it = 0; it < std::max(1, max_sweeps) && !last_converged; ++it) {
    const double dq = multiply();
    if (!(dq > 0.0)) break;  // d = 0 (nothing left) or lost to round-off
    const double alpha = rz / dq;
    double largest = 0.0, rz_next = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      s.j[k] += alpha * s.d[k];
      s.r[k] -= alpha * s.q[k];
      s.z[k] = s.r[k] * s.inv_diag[k];
      largest = std::max(largest, std::abs(s.z[k]) * s.inv_mass[k]);
      rz_next += s.r[k] * s.z[k];
    }
    last_sweeps = it + 1;
    if (!(largest > tolerance * first)) {
      last_converged = true;
      break;
    }
    const double beta = rz_next / rz;
    rz = rz_next;
    for (std::size_t k = 0; k < m; ++k) s.d[k] = s.z[k] + beta * s.d[k];
  }

  // Apply the impulses in contact order; the energy they remove is Σ_k J_k (u_k + u_k⁺)/2
  // summed as each is applied (for one contact at a time: −ΔKE exactly).
  double removed = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    Contact& q = contacts_[k];
    q.impulse = s.j[k];
    const double u0 = q.normal_velocity(v);
    v[q.a] += (s.j[k] * im[q.a]) * q.normal;
    if (q.b >= 0) v[q.b] -= (s.j[k] * im[q.b]) * q.normal;
    removed -= 0.5 * s.j[k] * (u0 + q.normal_velocity(v));
  }
  return removed;
}

}  // namespace packsim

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

#include "integrate/dashpot_implicit.hpp"

namespace packsim {

// The contacts as arrays; a floor contact gets the phantom particle n (zero velocity, zero
// inverse mass), so that every row reads n̂·(w_a − w_b) without a branch.
void ImplicitDashpot::build_cg_index(const double* particle_inv_mass, std::size_t n) const {
  const std::size_t m = contacts_.size();
  CgScratch& s = cg_;
  s.a.resize(m);
  s.b.resize(m);
  for (auto* x : {&s.nx, &s.ny, &s.nz, &s.inv_cdt, &s.inv_diag, &s.inv_mass, &s.j, &s.r, &s.z, &s.d, &s.q})
    x->resize(m);
  s.w.assign(3 * (n + 1), 0.0);
  s.im.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) s.im[i] = particle_inv_mass[i];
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
  // Each particle's contacts in ascending contact order, with the normal signed as it enters
  // that particle's sum (+n̂ on a, −n̂ on b): w_i is then a gather over its own contacts, not
  // a scatter from every contact into a and b. The terms and their order are those of the
  // scatter (w += x n̂ on a, w −= x n̂ on b, k ascending; w − t is w + (−t) in IEEE), so the
  // bits are the same; what goes is the chain of read-modify-writes through memory that
  // consecutive contacts of one particle made.
  s.first.assign(n + 1, 0);
  for (std::size_t k = 0; k < m; ++k) {
    ++s.first[static_cast<std::size_t>(s.a[k]) + 1];
    if (s.b[k] < static_cast<std::int32_t>(n)) ++s.first[static_cast<std::size_t>(s.b[k]) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) s.first[i + 1] += s.first[i];
  const auto entries = static_cast<std::size_t>(s.first[n]);
  s.entry_k.resize(entries);
  for (auto* x : {&s.entry_nx, &s.entry_ny, &s.entry_nz}) x->resize(entries);
  s.cursor.assign(s.first.begin(), s.first.end() - 1);
  const auto add_entry = [&](std::int32_t i, std::size_t k, double sign) {
    const auto e = static_cast<std::size_t>(s.cursor[static_cast<std::size_t>(i)]++);
    s.entry_k[e] = static_cast<std::int32_t>(k);
    s.entry_nx[e] = sign * s.nx[k];
    s.entry_ny[e] = sign * s.ny[k];
    s.entry_nz[e] = sign * s.nz[k];
  };
  for (std::size_t k = 0; k < m; ++k) {
    add_entry(s.a[k], k, 1.0);
    if (s.b[k] < static_cast<std::int32_t>(n)) add_entry(s.b[k], k, -1.0);
  }
}

double ImplicitDashpot::solve_conjugate_gradient(const PairList& list, Particles& p, bool reuse) const {
  const std::size_t m = contacts_.size(), n = p.size();
  Vec3* v = p.velocity.data();
  const double* im = p.inv_mass.data();
  CgScratch& s = cg_;
  if (!reuse) build_cg_index(im, n);

  double* __restrict w = s.w.data();  // w[3n..3n+2], the floor's phantom, stays 0
  const double* pim = s.im.data();
  const std::int32_t* __restrict first_entry = s.first.data();
  const std::int32_t* __restrict ek = s.entry_k.data();
  const double *__restrict enx = s.entry_nx.data(), *__restrict eny = s.entry_ny.data(),
               *__restrict enz = s.entry_nz.data();
  const std::int32_t *__restrict ca = s.a.data(), *__restrict cb = s.b.data();
  const double *__restrict cnx = s.nx.data(), *__restrict cny = s.ny.data(), *__restrict cnz = s.nz.data();
  const double* __restrict inv_cdt = s.inv_cdt.data();
  // q = A d (w = M⁻¹ Gᵀ d per particle, then q = G w + d/(c dt)); returns d·q.
  const auto multiply = [&]() {
    const double* __restrict d = s.d.data();
    double* __restrict q = s.q.data();
    for (std::size_t i = 0; i < n; ++i) {
      double wx = 0.0, wy = 0.0, wz = 0.0;
      for (std::int32_t e = first_entry[i]; e < first_entry[i + 1]; ++e) {
        const double x = d[ek[e]] * pim[i];
        wx += x * enx[e];
        wy += x * eny[e];
        wz += x * enz[e];
      }
      w[3 * i] = wx;
      w[3 * i + 1] = wy;
      w[3 * i + 2] = wz;
    }
    double dq = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      const std::int32_t a = ca[k], b = cb[k];
      q[k] = ((w[3 * a] - w[3 * b]) * cnx[k] + (w[3 * a + 1] - w[3 * b + 1]) * cny[k]) +
             (w[3 * a + 2] - w[3 * b + 2]) * cnz[k] + d[k] * inv_cdt[k];
      dq += d[k] * q[k];
    }
    return dq;
  };

  // J0: with warm_start the impulses of the previous application for the same contacts
  // (0 for a contact that was not there; all 0 after a list build renumbered the pairs),
  // else 0. The stopping scale `first` is the Jacobi correction at J = 0 either way, so a warm
  // start stops at the same accuracy as a cold one, only sooner.
  const bool warm = warm_start && warm_builds_ == list.builds && warm_pair_.size() == list.size() &&
                    warm_floor_.size() == n;
  bool any_guess = false;
  for (std::size_t k = 0; k < m; ++k) {  // r = b − A·J0, b = −G v̂; z = diag(A)⁻¹ r; d = z
    const Contact& c = contacts_[k];
    s.r[k] = -c.normal_velocity(v);
    s.j[k] = warm ? warm_slot(c.a, c.k) : 0.0;
    any_guess = any_guess || s.j[k] != 0.0;
  }
  double first = 0.0;
  for (std::size_t k = 0; k < m; ++k)
    first = std::max(first, std::abs(s.r[k] * s.inv_diag[k]) * s.inv_mass[k]);  // velocity correction, m/s
  last_sweeps = 0;
  if (any_guess) {
    std::copy(s.j.begin(), s.j.end(), s.d.begin());
    multiply();
    for (std::size_t k = 0; k < m; ++k) s.r[k] -= s.q[k];
    last_sweeps = 1;  // a pass of A, counted as a sweep
  }
  double rz = 0.0, largest0 = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    s.z[k] = s.d[k] = s.r[k] * s.inv_diag[k];
    largest0 = std::max(largest0, std::abs(s.z[k]) * s.inv_mass[k]);
    rz += s.r[k] * s.z[k];
  }
  last_converged = !(largest0 > tolerance * first);  // cold: only when first = 0
  const int passes0 = last_sweeps;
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
    last_sweeps = passes0 + it + 1;
    if (!(largest > tolerance * first)) {
      last_converged = true;
      break;
    }
    const double beta = rz_next / rz;
    rz = rz_next;
    for (std::size_t k = 0; k < m; ++k) s.d[k] = s.z[k] + beta * s.d[k];
  }

  if (warm_start) {  // the next application's J0: these impulses, every other entry 0
    if (warm_written_known_ && warm_builds_ == list.builds && warm_pair_.size() == list.size() &&
        warm_floor_.size() == n) {
      for (const WarmEntry& e : warm_written_) warm_slot(e.a, e.k) = 0.0;  // the only nonzero entries
    } else {
      warm_pair_.assign(list.size(), 0.0);
      warm_floor_.assign(n, 0.0);
      warm_written_known_ = true;
    }
    for (std::size_t k = 0; k < m; ++k) warm_slot(contacts_[k].a, contacts_[k].k) = s.j[k];
    if (!reuse) {  // a reuse writes the same entries
      warm_written_.resize(m);
      for (std::size_t k = 0; k < m; ++k) warm_written_[k] = {contacts_[k].a, contacts_[k].k};
    }
    warm_builds_ = list.builds;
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

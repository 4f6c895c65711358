// The implicit dashpot stage (derivation in dashpot_implicit.hpp).
#include "integrate/dashpot_implicit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace packsim {

double ImplicitDashpot::apply(const PairList& list, Particles& p, double dt, std::int64_t forces) const {
  const bool reuse = forces >= 0 && forces == built_for_forces_ && dt == built_for_dt_;
  built_for_forces_ = forces;
  built_for_dt_ = dt;
  if (reuse) {
    for (Contact& q : contacts_) q.impulse = 0.0;
    return solver == Solver::kConjugateGradient ? solve_conjugate_gradient(list, p, true) : gauss_seidel(p);
  }
  const double* m = p.mass.data();
  const double* im = p.inv_mass.data();
  const double* R = p.radius.data();
  const Vec3* x = p.position.data();
  const double* c = list.dashpot_coefficient.data();
  const Vec3* nrm = list.contact_normal.data();
  const std::size_t np = list.size(), n = p.size();
  const double e = hertz.contact_modulus_pa;
  const Vec3 up = Vec3::UnitZ();

  // Lower bound of the accumulated impulse: with clip_tension J ≥ −F_el dt, F_el by Eq. 5
  // (hertz_dashpot_terms) from the overlap the kernel saw (pairs: recovered from the
  // coefficient it stored, c = γ_n E √(R̄ ξ), so ξ = (c/(γ_n E))²/R̄).
  constexpr double unbounded = -std::numeric_limits<double>::infinity();
  const auto elastic = [&](double rbar, double overlap) {
    return hertz_dashpot_terms(e, hertz.damping_s, rbar, overlap, 0.0).elastic;
  };
  const auto pair_bound = [&](std::int32_t a, std::int32_t b, double ck) {
    if (!hertz.clip_tension) return unbounded;
    const double rbar = R[a] * R[b] / (R[a] + R[b]);
    const double k = ck / (hertz.damping_s * e);  // √(R̄ ξ)
    return -elastic(rbar, k * k / rbar) * dt;
  };
  const auto floor_bound = [&](std::int32_t a, double overlap) {
    return hertz.clip_tension ? -elastic(R[a], overlap) * dt : unbounded;
  };

  // The contacts of this step, in the fixed order: pairs, then the floor.
  contacts_.clear();
  if (pairs) {
    for (std::size_t k = 0; k < np; ++k) {
      if (c[k] == 0.0) continue;
      const std::int32_t a = list.i[k], b = list.j[k];
      const double mstar = m[a] * m[b] / (m[a] + m[b]);
      contacts_.push_back({a, b, static_cast<std::int32_t>(k), c[k] * dt / mstar, c[k] * dt, mstar, 0.0,
                           pair_bound(a, b, c[k]), nrm[k]});
    }
  }
  if (floor) {
    for (std::size_t a = 0; a < n; ++a) {
      const double overlap = R[a] - x[a].z();
      if (!(overlap > 0.0)) continue;
      const double cf = hertz.damping_coefficient(overlap, R[a]);
      const auto ia = static_cast<std::int32_t>(a);
      contacts_.push_back({ia, -1, -1, cf * dt * im[a], cf * dt, m[a], 0.0, floor_bound(ia, overlap), up});
    }
  }

  return solver == Solver::kConjugateGradient ? solve_conjugate_gradient(list, p, false) : gauss_seidel(p);
}

double ImplicitDashpot::gauss_seidel(Particles& p) const {
  Vec3* v = p.velocity.data();
  const double* im = p.inv_mass.data();
  double removed = 0.0, first = 0.0;
  last_sweeps = 0;
  last_converged = false;
  for (int sweep = 0; sweep < std::max(1, max_sweeps); ++sweep) {
    double largest = 0.0;  // largest velocity correction |δ|/m* of this sweep, m/s
    for (Contact& q : contacts_) {
      const Vec3& nk = q.normal;
      const double u = q.normal_velocity(v);
      double delta = -(q.c_dt * u + q.impulse) / (1.0 + q.lambda);
      if (hertz.clip_tension) delta = std::max(q.impulse + delta, q.min_impulse) - q.impulse;
      if (delta == 0.0) continue;
      q.impulse += delta;
      removed += -delta * u - 0.5 * delta * delta / q.mass;
      v[q.a] += (delta * im[q.a]) * nk;
      if (q.b >= 0) v[q.b] -= (delta * im[q.b]) * nk;
      largest = std::max(largest, std::abs(delta) / q.mass);
    }
    last_sweeps = sweep + 1;
    if (sweep == 0) first = largest;
    if (!(largest > tolerance * first)) {  // converged (or nothing to do)
      last_converged = true;
      break;
    }
  }
  return removed;
}

}  // namespace packsim

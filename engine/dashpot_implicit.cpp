// The implicit dashpot stage (derivation in dashpot_implicit.hpp).
#include "dashpot_implicit.hpp"

#include <algorithm>
#include <cmath>

namespace packsim {

double ImplicitDashpot::apply(const PairList& list, Particles& p, double dt) const {
  Vec3* v = p.velocity.data();
  const double* m = p.mass.data();
  const double* im = p.inv_mass.data();
  const double* R = p.radius.data();
  const Vec3* x = p.position.data();
  const double* c = list.dashpot_coefficient.data();
  const Vec3* nrm = list.contact_normal.data();
  const std::size_t np = list.size(), n = p.size();
  const double e = hertz.contact_modulus_pa;
  double removed = 0.0;
  {
    if (pairs) {
      for (std::size_t k = 0; k < np; ++k) {
        if (c[k] == 0.0) continue;
        const std::int32_t a = list.i[k], b = list.j[k];
        const double mstar = m[a] * m[b] / (m[a] + m[b]);
        const double lambda = c[k] * dt / mstar;
        const double u = (v[a] - v[b]).dot(nrm[k]);
        double impulse = -mstar * u * lambda / (1.0 + lambda);
        if (hertz.clip_tension) {
          // F_el from the overlap the kernel saw: ξ = (c/(γ E √R̄))², F_el = (2/3) E √R̄ ξ^{3/2}.
          const double rbar = R[a] * R[b] / (R[a] + R[b]);
          const double s = c[k] / (hertz.damping_s * e * std::sqrt(rbar));  // √ξ
          const double f_el = (2.0 / 3.0) * e * std::sqrt(rbar) * s * s * s;
          impulse = std::max(impulse, -f_el * dt);
        }
        removed += -impulse * u - 0.5 * impulse * impulse / mstar;
        v[a] += (impulse * im[a]) * nrm[k];
        v[b] -= (impulse * im[b]) * nrm[k];
      }
    }
    if (floor) {
      for (std::size_t a = 0; a < n; ++a) {
        const double overlap = R[a] - x[a].z();
        if (!(overlap > 0.0)) continue;
        const double cf = hertz.damping_coefficient(overlap, R[a]);
        const double lambda = cf * dt * im[a];
        const double u = v[a].z();
        double impulse = -m[a] * u * lambda / (1.0 + lambda);
        if (hertz.clip_tension)
          impulse = std::max(impulse, -(2.0 / 3.0) * e * std::sqrt(R[a]) * overlap * std::sqrt(overlap) * dt);
        removed += -impulse * u - 0.5 * impulse * impulse * im[a];
        v[a].z() += impulse * im[a];
      }
    }
  }
  return removed;
}

}  // namespace packsim

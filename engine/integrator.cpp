// Velocity Verlet stages (derivation in integrator.hpp).
#include "integrator.hpp"

namespace packsim {

void kick_half(Particles& p, double dt, int threads) {
  const double h = 0.5 * dt;
  Vec3* v = p.velocity.data();
  Vec3* w = p.angular_velocity.data();
  const Vec3* f = p.force.data();
  const Vec3* t = p.torque.data();
  const double* mr = p.rolling_torque.data();
  const double* im = p.inv_mass.data();
  const double* ii = p.inv_inertia.data();
  const std::int64_t n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (std::int64_t a = 0; a < n; ++a) {
    v[a] += h * (im[a] * f[a]);
    w[a] = rolling_brake(w[a] + h * (ii[a] * t[a]), h * (ii[a] * mr[a]));
  }
}

FirstHalfResult drift_and_predict(Particles& p, const Vec3* reference, double dt, double prediction,
                                  Vec3* v_pred, Vec3* w_pred, int threads) {
  const double hp = prediction * 0.5 * dt;
  Vec3* x = p.position.data();
  const Vec3* v = p.velocity.data();
  const Vec3* w = p.angular_velocity.data();
  const Vec3* f = p.force.data();
  const Vec3* t = p.torque.data();
  const double* mr = p.rolling_torque.data();
  const double* im = p.inv_mass.data();
  const double* ii = p.inv_inertia.data();
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  double max_d2 = 0.0;
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(max : max_d2) reduction(| : bad) \
    num_threads(threads) if (threads > 1)
  for (std::int64_t a = 0; a < n; ++a) {
    x[a] += dt * v[a];
    v_pred[a] = v[a] + hp * (im[a] * f[a]);
    w_pred[a] = rolling_brake(w[a] + hp * (ii[a] * t[a]), hp * (ii[a] * mr[a]));
    const double d2 = (x[a] - reference[a]).squaredNorm();
    max_d2 = std::max(max_d2, d2);
    bad |= !std::isfinite(d2);
  }
  return {max_d2, bad == 0};
}

FirstHalfResult first_half(Particles& p, const Vec3* reference, double dt, double prediction,
                           Vec3* v_pred, Vec3* w_pred, int threads) {
  // kick_half then drift_and_predict, fused into one pass over the particles (the same
  // operations in the same order per particle: the same bits, one sweep of memory less).
  const double h = 0.5 * dt, hp = prediction * 0.5 * dt;
  Vec3* x = p.position.data();
  Vec3* v = p.velocity.data();
  Vec3* w = p.angular_velocity.data();
  const Vec3* f = p.force.data();
  const Vec3* t = p.torque.data();
  const double* mr = p.rolling_torque.data();
  const double* im = p.inv_mass.data();
  const double* ii = p.inv_inertia.data();
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  double max_d2 = 0.0;
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(max : max_d2) reduction(| : bad) \
    num_threads(threads) if (threads > 1)
  for (std::int64_t a = 0; a < n; ++a) {
    const Vec3 acc = im[a] * f[a], ang = ii[a] * t[a];
    const double brake = ii[a] * mr[a];
    v[a] += h * acc;
    w[a] = rolling_brake(w[a] + h * ang, h * brake);
    x[a] += dt * v[a];
    v_pred[a] = v[a] + hp * acc;
    w_pred[a] = rolling_brake(w[a] + hp * ang, hp * brake);
    const double d2 = (x[a] - reference[a]).squaredNorm();
    max_d2 = std::max(max_d2, d2);
    bad |= !std::isfinite(d2);
  }
  return {max_d2, bad == 0};
}

void second_half(Particles& p, double dt, int threads) { kick_half(p, dt, threads); }

}  // namespace packsim

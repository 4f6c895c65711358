// Velocity Verlet stages (derivation in integrator.hpp).
#include "integrator.hpp"

namespace packsim {
namespace {

// The arrays of one stage and the two per-particle updates every stage is made of, so that
// the stages and their fused form (first_half) run the same operations in the same order.
struct Stage {
  Vec3* x;
  Vec3* v;
  Vec3* w;
  const Vec3* f;
  const Vec3* t;
  const double* mr;
  const double* im;
  const double* ii;
  std::int64_t n;

  explicit Stage(Particles& p)
      : x(p.position.data()), v(p.velocity.data()), w(p.angular_velocity.data()), f(p.force.data()),
        t(p.torque.data()), mr(p.rolling_torque.data()), im(p.inv_mass.data()),
        ii(p.inv_inertia.data()), n(static_cast<std::int64_t>(p.size())) {}

  // v += h F/m, ω ← B(ω + h T/I, h M_r/I).
  void kick(std::int64_t a, double h) const {
    v[a] += h * (im[a] * f[a]);
    w[a] = rolling_brake(w[a] + h * (ii[a] * t[a]), h * (ii[a] * mr[a]));
  }

  // x += dt v; v*, ω* = the same kick by hp from v, ω (not stored); returns |x − x_ref|².
  double drift_predict(std::int64_t a, double dt, double hp, const Vec3* reference, Vec3* v_pred,
                       Vec3* w_pred) const {
    x[a] += dt * v[a];
    v_pred[a] = v[a] + hp * (im[a] * f[a]);
    w_pred[a] = rolling_brake(w[a] + hp * (ii[a] * t[a]), hp * (ii[a] * mr[a]));
    return (x[a] - reference[a]).squaredNorm();
  }
};

}  // namespace

void kick_half(Particles& p, double dt, int threads) {
  const Stage s(p);
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (std::int64_t a = 0; a < s.n; ++a) s.kick(a, h);
}

FirstHalfResult drift_and_predict(Particles& p, const Vec3* reference, double dt, double prediction,
                                  Vec3* v_pred, Vec3* w_pred, int threads) {
  const Stage s(p);
  const double hp = prediction * 0.5 * dt;
  double max_d2 = 0.0;
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(max : max_d2) reduction(| : bad) \
    num_threads(threads) if (threads > 1)
  for (std::int64_t a = 0; a < s.n; ++a) {
    const double d2 = s.drift_predict(a, dt, hp, reference, v_pred, w_pred);
    max_d2 = std::max(max_d2, d2);
    bad |= !std::isfinite(d2);
  }
  return {max_d2, bad == 0};
}

FirstHalfResult first_half(Particles& p, const Vec3* reference, double dt, double prediction,
                           Vec3* v_pred, Vec3* w_pred, int threads) {
  // kick_half then drift_and_predict fused into one pass over the particles: the same bits,
  // one sweep of memory less.
  const Stage s(p);
  const double h = 0.5 * dt, hp = prediction * 0.5 * dt;
  double max_d2 = 0.0;
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(max : max_d2) reduction(| : bad) \
    num_threads(threads) if (threads > 1)
  for (std::int64_t a = 0; a < s.n; ++a) {
    s.kick(a, h);
    const double d2 = s.drift_predict(a, dt, hp, reference, v_pred, w_pred);
    max_d2 = std::max(max_d2, d2);
    bad |= !std::isfinite(d2);
  }
  return {max_d2, bad == 0};
}

void second_half(Particles& p, double dt, int threads) { kick_half(p, dt, threads); }

}  // namespace packsim

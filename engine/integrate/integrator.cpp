// Velocity Verlet stages (derivation in integrator.hpp).
//
// Each stage is a loop over particles that the compiler vectorises: components are addressed
// as flat arrays (a Vec3 array is 3 doubles per particle, no padding) and the rolling brake
// is a per-lane choice rather than a branch (a settled bed's spins sit near the brake's
// threshold, so the branch was guessed wrong often). The operations and their order are those
// of rolling_brake() and of the formulas in integrator.hpp, so the bits are the same for any
// vector width (-ffp-contract=off) and for any thread count (each particle on its own).
#include "integrate/integrator.hpp"

#include <algorithm>
#include <utility>

#include <omp.h>

#include "core/thread_share.hpp"

namespace packsim {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read as flat doubles");

inline double* flat(std::vector<Vec3>& a) { return a.data()->data(); }
inline const double* flat(const std::vector<Vec3>& a) { return a.data()->data(); }

// The arrays of one stage, flat (component c of particle a at [3a + c]).
struct Stage {
  double* __restrict x;
  double* __restrict v;
  double* __restrict w;
  const double* __restrict f;
  const double* __restrict t;
  const double* __restrict mr;
  const double* __restrict im;
  const double* __restrict ii;
  std::int64_t n;

  explicit Stage(Particles& p)
      : x(flat(p.position)), v(flat(p.velocity)), w(flat(p.angular_velocity)), f(flat(p.force)),
        t(flat(p.torque)), mr(p.rolling_torque.data()), im(p.inv_mass.data()),
        ii(p.inv_inertia.data()), n(static_cast<std::int64_t>(p.size())) {}
};

// rolling_brake() of (wx, wy, wz) by delta, as a choice per lane.
inline void brake(double& wx, double& wy, double& wz, double delta) {
  const double n2 = (wx * wx + wy * wy) + wz * wz;
  const bool turning = n2 > delta * delta;
  const double factor = 1.0 - delta / std::sqrt(n2);  // unused (maybe NaN) unless turning
  const bool braked = delta > 0.0;
  wx = turning ? wx * factor : (braked ? 0.0 : wx);
  wy = turning ? wy * factor : (braked ? 0.0 : wy);
  wz = turning ? wz * factor : (braked ? 0.0 : wz);
}

// v += h F/m, ω ← B(ω + h T/I, h M_r/I) for particles [lo, hi).
[[gnu::noinline, gnu::target_clones("avx512f", "avx2", "default")]] void kick_range(
    const Stage s, double h, std::int64_t lo, std::int64_t hi) {
#pragma omp simd
  for (std::int64_t a = lo; a < hi; ++a) {
    for (int c = 0; c < 3; ++c) s.v[3 * a + c] += h * (s.im[a] * s.f[3 * a + c]);
    double wx = s.w[3 * a] + h * (s.ii[a] * s.t[3 * a]);
    double wy = s.w[3 * a + 1] + h * (s.ii[a] * s.t[3 * a + 1]);
    double wz = s.w[3 * a + 2] + h * (s.ii[a] * s.t[3 * a + 2]);
    brake(wx, wy, wz, h * (s.ii[a] * s.mr[a]));
    s.w[3 * a] = wx;
    s.w[3 * a + 1] = wy;
    s.w[3 * a + 2] = wz;
  }
}

// kick_range, then the next stage 1's positions x + dt (v + h F/m) (drift_range's operations)
// against `ref` and, if `close`, against `cref`: their largest squared distances.
template <bool Close>
[[gnu::noinline, gnu::target_clones("avx512f", "avx2", "default")]] NextDrift kick_predict_range(
    const Stage s, double h, double dt, const double* __restrict ref, const double* __restrict cref, std::int64_t lo,
    std::int64_t hi) {
  double max_d2 = 0.0, l0 = 0.0, l1 = 0.0, l2 = 0.0;
  int bad = 0;
#pragma omp simd reduction(max : max_d2, l0, l1, l2) reduction(| : bad)
  for (std::int64_t a = lo; a < hi; ++a) {
    double d[3], e[3];
    for (int c = 0; c < 3; ++c) {
      const double v = s.v[3 * a + c] + h * (s.im[a] * s.f[3 * a + c]);
      s.v[3 * a + c] = v;
      const double vv = v + h * (s.im[a] * s.f[3 * a + c]);  // the next stage 1's half kick
      const double x = s.x[3 * a + c] + dt * vv;
      d[c] = x - ref[3 * a + c];
      if constexpr (Close) e[c] = x - cref[3 * a + c];
    }
    double wx = s.w[3 * a] + h * (s.ii[a] * s.t[3 * a]);
    double wy = s.w[3 * a + 1] + h * (s.ii[a] * s.t[3 * a + 1]);
    double wz = s.w[3 * a + 2] + h * (s.ii[a] * s.t[3 * a + 2]);
    brake(wx, wy, wz, h * (s.ii[a] * s.mr[a]));
    s.w[3 * a] = wx;
    s.w[3 * a + 1] = wy;
    s.w[3 * a + 2] = wz;
    const double d2 = (d[0] * d[0] + d[1] * d[1]) + d[2] * d[2];
    max_d2 = std::max(max_d2, d2);
    bad |= !std::isfinite(d2);
    if constexpr (Close) {
      l0 = std::max(l0, e[0] * e[0]);
      l1 = std::max(l1, e[1] * e[1]);
      l2 = std::max(l2, e[2] * e[2]);
    }
  }
  NextDrift r;
  r.max_displacement2 = max_d2;
  r.close_lanes[0] = l0, r.close_lanes[1] = l1, r.close_lanes[2] = l2;
  r.finite = bad == 0;
  return r;
}

struct RangeResult {
  double max_d2;
  int bad;
};

// Optionally the kick by h first; then x += dt v and v*, ω* = the same kick by hp from v, ω
// (written to vp, wp, not stored in the state); the largest |x − x_ref|² and whether any was
// not finite, over particles [lo, hi).
template <bool Kick>
[[gnu::noinline, gnu::target_clones("avx512f", "avx2", "default")]] RangeResult drift_range(
    const Stage s, double h, double dt, double hp, const double* __restrict ref, double* __restrict vp,
    double* __restrict wp, std::int64_t lo, std::int64_t hi) {
  double max_d2 = 0.0;
  int bad = 0;
#pragma omp simd reduction(max : max_d2) reduction(| : bad)
  for (std::int64_t a = lo; a < hi; ++a) {
    double vv[3], ww[3];
    for (int c = 0; c < 3; ++c) {
      vv[c] = s.v[3 * a + c];
      ww[c] = s.w[3 * a + c];
    }
    if constexpr (Kick) {
      for (int c = 0; c < 3; ++c) {
        vv[c] += h * (s.im[a] * s.f[3 * a + c]);
        ww[c] = ww[c] + h * (s.ii[a] * s.t[3 * a + c]);
      }
      brake(ww[0], ww[1], ww[2], h * (s.ii[a] * s.mr[a]));
      for (int c = 0; c < 3; ++c) {
        s.v[3 * a + c] = vv[c];
        s.w[3 * a + c] = ww[c];
      }
    }
    double d[3];
    for (int c = 0; c < 3; ++c) {
      s.x[3 * a + c] += dt * vv[c];
      d[c] = s.x[3 * a + c] - ref[3 * a + c];
      vp[3 * a + c] = vv[c] + hp * (s.im[a] * s.f[3 * a + c]);
      ww[c] = ww[c] + hp * (s.ii[a] * s.t[3 * a + c]);
    }
    brake(ww[0], ww[1], ww[2], hp * (s.ii[a] * s.mr[a]));
    for (int c = 0; c < 3; ++c) wp[3 * a + c] = ww[c];
    const double d2 = (d[0] * d[0] + d[1] * d[1]) + d[2] * d[2];
    max_d2 = std::max(max_d2, d2);
    bad |= !std::isfinite(d2);
  }
  return {max_d2, bad};
}

template <bool Kick>
FirstHalfResult drift_stage(Particles& p, const Vec3* reference, double dt, double prediction,
                            Vec3* v_pred, Vec3* w_pred, int threads) {
  const Stage s(p);
  const double h = 0.5 * dt, hp = prediction * 0.5 * dt;
  const double* ref = reference->data();
  double* vp = v_pred->data();
  double* wp = w_pred->data();
  if (threads == 1) {  // not through the OpenMP runtime: a few µs a step at N = 1024
    const RangeResult r = drift_range<Kick>(s, h, dt, hp, ref, vp, wp, 0, s.n);
    return {r.max_d2, r.bad == 0};
  }
  double max_d2 = 0.0;
  int bad = 0;
#pragma omp parallel num_threads(threads) reduction(max : max_d2) reduction(| : bad)
  {
    const auto [lo, hi] = thread_share(s.n, omp_get_thread_num(), omp_get_num_threads());
    const RangeResult r = drift_range<Kick>(s, h, dt, hp, ref, vp, wp, lo, hi);
    max_d2 = std::max(max_d2, r.max_d2);
    bad |= r.bad;
  }
  return {max_d2, bad == 0};
}

}  // namespace

void kick_half(Particles& p, double dt, int threads) {
  const Stage s(p);
  const double h = 0.5 * dt;
  if (threads == 1) {
    kick_range(s, h, 0, s.n);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const auto [lo, hi] = thread_share(s.n, omp_get_thread_num(), omp_get_num_threads());
    kick_range(s, h, lo, hi);
  }
}

FirstHalfResult drift_and_predict(Particles& p, const Vec3* reference, double dt, double prediction,
                                  Vec3* v_pred, Vec3* w_pred, int threads) {
  return drift_stage<false>(p, reference, dt, prediction, v_pred, w_pred, threads);
}

FirstHalfResult first_half(Particles& p, const Vec3* reference, double dt, double prediction,
                           Vec3* v_pred, Vec3* w_pred, int threads) {
  // kick_half then drift_and_predict fused into one pass over the particles: the same bits,
  // one sweep of memory less.
  return drift_stage<true>(p, reference, dt, prediction, v_pred, w_pred, threads);
}

void second_half(Particles& p, double dt, int threads) { kick_half(p, dt, threads); }

FirstHalfResult first_half_range(Particles& p, const Vec3* reference, double dt, double prediction, Vec3* v_pred,
                                 Vec3* w_pred, std::int64_t lo, std::int64_t hi) {
  const Stage s(p);
  const RangeResult r = drift_range<true>(s, 0.5 * dt, dt, prediction * 0.5 * dt, reference->data(), v_pred->data(),
                                          w_pred->data(), lo, hi);
  return {r.max_d2, r.bad == 0};
}

void second_half_and_predict(Particles& p, double dt, const Vec3* reference, const double* close_reference,
                             std::int64_t lo, std::int64_t hi, NextDrift& next) {
  const Stage s(p);
  next.merge(close_reference != nullptr
                 ? kick_predict_range<true>(s, 0.5 * dt, dt, reference->data(), close_reference, lo, hi)
                 : kick_predict_range<false>(s, 0.5 * dt, dt, reference->data(), nullptr, lo, hi));
}

}  // namespace packsim

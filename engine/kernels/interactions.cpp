// Force kernels: every combination of laws instantiated once (see interactions.hpp).
#include "kernels/interactions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <omp.h>

#include "core/thread_share.hpp"

namespace packsim {

unsigned law_flags(const ForceSwitches& on, bool clip, bool present, bool implicit_dashpot) {
  if (!present) return 0u;
  unsigned f = 0u;
  if (on.normal) f |= kNormal;
  // Tangential and rolling friction scale with |F_n|: without the normal law they vanish.
  if (on.normal && on.tangential) f |= kTangential;
  if (on.normal && on.rolling) f |= kRolling;
  if (on.van_der_waals) f |= kVanDerWaals;
  if (on.normal && clip) f |= kClipTension;
  if (on.normal && implicit_dashpot) f |= kImplicitDashpot;
  return f;
}

Laws make_laws(const Scene& s) {
  const Material& m = s.material;
  Laws l;
  l.normal_law = s.normal_law;
  l.normal = normal_constants(s);
  l.clip_tension = s.dashpot_clip;
  l.linear_spring = s.tangential_law == TangentialLaw::linear_spring;
  l.tangential = PartialSlipTangential{m.sliding_friction, m.poisson_ratio, l.linear_spring, m.contact_modulus_pa()}
                     .constants();
  l.rolling_friction = m.rolling_friction;
  l.vdw = VanDerWaals{m.hamaker_j, m.min_separation_m, s.vdw_cutoff_gap_m.value_or(0.0)};
  l.friction_load = s.friction_load;
  l.friction_load_weights = friction_load_weights_of(s.friction_load);
  return l;
}

namespace {

// Velocity part of the geometry (needed only in contact).
inline void fill_velocities(ContactGeometry& g, const Vec3& vi, const Vec3& vj, const Vec3& wi,
                            const Vec3& wj, bool floor) {
  g.relative_velocity = vi - vj;
  const Vec3 spin = floor ? Vec3(g.radius_i_m * wi) : Vec3(g.radius_i_m * wi + g.radius_j_m * wj);
  const Vec3& v = g.relative_velocity;
  const Vec3& n = g.normal;
  const ContactPointVelocity<double> c = contact_point_velocity(v.x(), v.y(), v.z(), spin.x(), spin.y(), spin.z(), n.x(), n.y(), n.z());
  g.normal_velocity = c.normal;
  g.tangential_velocity = Vec3(c.tx, c.ty, c.tz);
}

// The laws of F (with the normal law N and the tangential law LinearSpring) for one pair
// whose geometry is complete (velocities filled if in contact): contact_forces, the body the
// pair kernel's lanes call too.
template <unsigned F, bool Floor, class N, bool LinearSpring>
PairForces evaluate_laws(const Laws& laws, const ContactGeometry& g, Vec3& xi, double dt) {
  PairForces r;
  r.overlap_m = g.overlap_m;
  double vdw_mag = 0.0;
  if constexpr ((F & kVanDerWaals) != 0u)
    vdw_mag = Floor ? laws.vdw.floor(g.radius_i_m, g.gap_m)
                    : laws.vdw.pair(g.radius_i_m, g.radius_j_m, g.gap_m);
  double attraction = vdw_mag;
  if (g.overlap_m > 0.0) {
    r.contact = true;
    if constexpr ((F & kNormal) != 0u) {
      const Vec3& n = g.normal;
      const Vec3& vt = g.tangential_velocity;
      const ContactForces<double> c = contact_forces<F, N, LinearSpring>(
          laws, g.effective_radius_m, g.overlap_m, g.normal_velocity, g.effective_mass_kg, vdw_mag, n.x(), n.y(),
          n.z(), vt.x(), vt.y(), vt.z(), dt, xi.x(), xi.y(), xi.z());
      r.normal = c.normal * g.normal;
      r.normal_abs = c.load;
      r.dashpot_coefficient = c.dashpot;
      if constexpr ((F & kTangential) != 0u) r.tangential = Vec3(c.fsx, c.fsy, c.fsz);
      attraction = c.attraction;
    }
  } else {
    xi.setZero();  // separated: the history is erased
  }
  if constexpr ((F & kVanDerWaals) != 0u || N::adhesive) r.vdw = -attraction * g.normal;
  return r;
}

// The same with the scene's normal and tangential laws chosen at run time (the scalar path
// only: the floor contacts and the diagnostics, not the pair kernel's loop).
template <unsigned F, bool Floor>
PairForces evaluate(const Laws& laws, const ContactGeometry& g, Vec3& xi, double dt) {
  return with_normal_law(laws.normal_law, [&](auto law) {
    using N = decltype(law);
    return laws.linear_spring ? evaluate_laws<F, Floor, N, true>(laws, g, xi, dt)
                              : evaluate_laws<F, Floor, N, false>(laws, g, xi, dt);
  });
}

// The last pass of the sum kernel, over all particles at once: F = (pair and floor sum) + m g,
// T = −R (Σ n̂ × F_s), M_r = μ_r R Σ|F_n|, for particles [lo, hi), from PairSums into flat
// component arrays. The operations and their order are those the engine has always used
// (m g added last, −R times the sum): another order would change the bits of every run.
[[gnu::noinline, gnu::target_clones("avx512f", "avx2", "default")]] void finish_sums(
    const PairSums* __restrict sums, const double* __restrict mass, const double* __restrict R,
    const Vec3 gravity, double mu_r, double* __restrict force, double* __restrict torque,
    double* __restrict rolling_torque, std::int64_t lo, std::int64_t hi) {
  const double gx = gravity.x(), gy = gravity.y(), gz = gravity.z();
#pragma omp simd
  for (std::int64_t a = lo; a < hi; ++a) {
    const PairSums& s = sums[a];
    force[3 * a] = s.force.x() + mass[a] * gx;
    force[3 * a + 1] = s.force.y() + mass[a] * gy;
    force[3 * a + 2] = s.force.z() + mass[a] * gz;
    const double minus_r = -R[a];
    torque[3 * a] = minus_r * s.n_cross_fs.x();
    torque[3 * a + 1] = minus_r * s.n_cross_fs.y();
    torque[3 * a + 2] = minus_r * s.n_cross_fs.z();
    rolling_torque[a] = rolling_torque_magnitude(mu_r, R[a], s.rolling);  // Eq. 7 on Σ|F_n|
  }
}

// The floor's force on particle a (within its range), added to its sums.
template <unsigned F>
inline void floor_force_of(const Laws& laws, const Particles& p, const Vec3* v, const Vec3* w, double dt, std::int32_t a,
                           Vec3* fhist, PairSums* sums, double& max_ov, std::int64_t& contacts) {
  const ContactGeometry g = floor_geometry(p, v, w, a);  // (velocities unused apart)
  if (g.overlap_m > 0.0) {
    ++contacts;
    max_ov = std::max(max_ov, g.overlap_m / p.radius[a]);
  }
  const PairForces pf = evaluate<F, true>(laws, g, fhist[a], dt);
  sums[a].force += pf.normal + pf.tangential + pf.vdw;
  sums[a].n_cross_fs += g.normal.cross(pf.tangential);
  if constexpr ((F & kRolling) != 0u) sums[a].rolling += pf.normal_abs;
}

// Three passes: (1) with several threads, each particle's pairs summed in CSR order into the
// per-particle totals that one thread's pair kernel leaves (PairResults); (2) the floor force
// of the particles within its range, added to those totals; (3) gravity and the torques, for
// every particle in one vector loop. Why not one loop per particle (the earlier form): the
// floor acts on the bottom layer only (92 of 1024 in a settled bed), and its scalar laws and
// the branch on the gap, guessed wrong where the labels of floor particles are scattered,
// kept the whole loop scalar. The order of every sum is unchanged, hence the bits.
template <unsigned F>
[[gnu::flatten]] void sum_kernel_impl(const Laws& laws_in, const ForceInputs& in, const PairList& list, PairResults& results,
                     std::vector<Vec3>& floor_history, Particles& p, ForceStats& stats, int threads) {
  // A local copy: the stores through p and floor_history cannot alias it, so the compiler may
  // hoist the laws' per-run constants out of the particle loop.
  const Laws laws = laws_in;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  if (threads != 1) {
    results.sums.resize(p.size());
    const std::int32_t* start = list.start.data();
    const std::int32_t* middle = list.middle.data();
    const std::int32_t* entry = list.entry.data();
    const PairOut* out = results.per_pair.data();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::int64_t a = 0; a < n; ++a) {
      // The particle's pairs in increasing pair order: the same sum for any thread count.
      // First those where it is j (force −F), then those where it is i (+F).
      Vec3 f = Vec3::Zero(), nxfs = Vec3::Zero();
      double roll = 0.0;
      for (std::int32_t q = start[a]; q < middle[a]; ++q) {
        const PairOut& o = out[entry[q]];
        f -= o.force;
        nxfs += o.n_cross_fs;
        roll += o.rolling;
      }
      for (std::int32_t q = middle[a]; q < start[a + 1]; ++q) {
        const PairOut& o = out[entry[q]];
        f += o.force;
        nxfs += o.n_cross_fs;
        roll += o.rolling;
      }
      results.sums[a] = PairSums{f, nxfs, roll};
    }
  }
  PairSums* sums = results.sums.data();
  double max_ov = 0.0;
  std::int64_t contacts = 0;
  if constexpr ((F & (kNormal | kVanDerWaals)) != 0u) {
    const Vec3* x = p.position.data();
    const double* R = p.radius.data();
    const Vec3* v = in.velocity;
    const Vec3* w = in.angular_velocity;
    Vec3* fhist = floor_history.data();
    const double cutoff = (F & kVanDerWaals) != 0u ? laws.vdw.cutoff_gap_m : 0.0;
    const double dt = in.dt_history;
    // The particles within the floor's range, listed without a branch; the others' floor
    // history is erased.
    std::vector<std::int32_t>& near_floor = results.near_floor;
    near_floor.resize(p.size());
    std::int64_t m = 0;
    for (std::int64_t a = 0; a < n; ++a) {
      const bool in_range = x[a].z() - R[a] <= cutoff;  // floor at z = 0
      near_floor[m] = static_cast<std::int32_t>(a);
      m += in_range ? 1 : 0;
      for (int c = 0; c < 3; ++c) fhist[a][c] = in_range ? fhist[a][c] : 0.0;
    }
    const auto floor_force = [&](std::int64_t c, double& max_ov, std::int64_t& contacts) {
      floor_force_of<F>(laws, p, v, w, dt, near_floor[c], fhist, sums, max_ov, contacts);
    };
    if (threads == 1) {  // not through the OpenMP runtime: a few µs a step at N = 1024
      for (std::int64_t c = 0; c < m; ++c) floor_force(c, max_ov, contacts);
    } else {
#pragma omp parallel for schedule(static) reduction(max : max_ov) reduction(+ : contacts) num_threads(threads)
      for (std::int64_t c = 0; c < m; ++c) floor_force(c, max_ov, contacts);
    }
  }
  const auto finish = [&](std::int64_t lo, std::int64_t hi) {
    finish_sums(sums, p.mass.data(), p.radius.data(), in.gravity,
                laws.rolling_friction, p.force.data()->data(), p.torque.data()->data(),
                p.rolling_torque.data(), lo, hi);
  };
  if (threads == 1) {
    finish(0, n);
  } else {
#pragma omp parallel num_threads(threads)
    {
      const auto [lo, hi] = thread_share(n, omp_get_thread_num(), omp_get_num_threads());
      finish(lo, hi);
    }
  }
  stats.max_overlap_fraction = std::max(stats.max_overlap_fraction, max_ov);
  stats.contacts += contacts;
}

template <std::size_t... I>
constexpr std::array<SumKernel, sizeof...(I)> sum_table(std::index_sequence<I...>) {
  return {&sum_kernel_impl<I>...};
}

// sum_kernel_impl's one-thread passes (2) and (3) for particles [lo, hi): a particle's floor
// history is erased out of range and its floor force added within, as there.
template <unsigned F>
[[gnu::flatten]] void sum_range_impl(const Laws& laws, const ForceInputs& in, PairResults& results,
                                     std::vector<Vec3>& floor_history, Particles& p, ForceStats& stats,
                                     std::int64_t lo, std::int64_t hi) {
  PairSums* sums = results.sums.data();
  if constexpr ((F & (kNormal | kVanDerWaals)) != 0u) {
    const Vec3* x = p.position.data();
    const double* R = p.radius.data();
    Vec3* fhist = floor_history.data();
    const double cutoff = (F & kVanDerWaals) != 0u ? laws.vdw.cutoff_gap_m : 0.0;
    double max_ov = 0.0;
    std::int64_t contacts = 0;
    for (std::int64_t a = lo; a < hi; ++a) {
      if (x[a].z() - R[a] <= cutoff)  // floor at z = 0
        floor_force_of<F>(laws, p, in.velocity, in.angular_velocity, in.dt_history, static_cast<std::int32_t>(a), fhist,
                          sums, max_ov, contacts);
      else
        fhist[a] = Vec3::Zero();
    }
    stats.max_overlap_fraction = std::max(stats.max_overlap_fraction, max_ov);
    stats.contacts += contacts;
  }
  finish_sums(sums, p.mass.data(), p.radius.data(), in.gravity, laws.rolling_friction, p.force.data()->data(),
              p.torque.data()->data(), p.rolling_torque.data(), lo, hi);
}

template <std::size_t... I>
constexpr std::array<SumRangeKernel, sizeof...(I)> sum_range_table(std::index_sequence<I...>) {
  return {&sum_range_impl<I>...};
}

using EvalFn = PairForces (*)(const Laws&, const ContactGeometry&, Vec3&, double);
template <bool Floor, std::size_t... I>
constexpr std::array<EvalFn, sizeof...(I)> eval_table(std::index_sequence<I...>) {
  return {&evaluate<I, Floor>...};
}

}  // namespace

SumKernel sum_kernel(unsigned floor_flags) {
  static constexpr auto table = sum_table(std::make_index_sequence<kAllLaws>{});
  return table.at(floor_flags);
}

SumRangeKernel sum_range_kernel(unsigned floor_flags) {
  static constexpr auto table = sum_range_table(std::make_index_sequence<kAllLaws>{});
  return table.at(floor_flags);
}

PairForces pair_forces(unsigned flags, bool floor, const Laws& laws, const ContactGeometry& g,
                       Vec3& history, double dt) {
  static constexpr auto pairs = eval_table<false>(std::make_index_sequence<kAllLaws>{});
  static constexpr auto floors = eval_table<true>(std::make_index_sequence<kAllLaws>{});
  return (floor ? floors : pairs).at(flags)(laws, g, history, dt);
}

ContactGeometry pair_geometry(const Particles& p, const Vec3* v, const Vec3* w, std::int32_t a,
                              std::int32_t b, double shift_x, double shift_y) {
  Vec3 r = p.position[a] - p.position[b];
  r.x() += shift_x;
  r.y() += shift_y;
  const double dist = r.norm();
  const double rsum = p.radius[a] + p.radius[b];
  ContactGeometry g;
  g.normal = r * (1.0 / dist);  // as the pair kernel forms it (same bits)
  g.overlap_m = rsum - dist;
  g.gap_m = -g.overlap_m;
  g.radius_i_m = p.radius[a];
  g.radius_j_m = p.radius[b];
  g.effective_radius_m = p.radius[a] * p.radius[b] / rsum;
  g.effective_mass_kg = p.mass[a] * p.mass[b] / (p.mass[a] + p.mass[b]);
  fill_velocities(g, v[a], v[b], w[a], w[b], false);
  return g;
}

ContactGeometry floor_geometry(const Particles& p, const Vec3* v, const Vec3* w, std::int32_t a) {
  ContactGeometry g;
  g.normal = Vec3::UnitZ();
  g.gap_m = p.position[a].z() - p.radius[a];
  g.overlap_m = -g.gap_m;
  g.radius_i_m = p.radius[a];
  g.radius_j_m = kInfinity;
  g.effective_radius_m = p.radius[a];
  g.effective_mass_kg = p.mass[a];
  fill_velocities(g, v[a], Vec3::Zero(), w[a], Vec3::Zero(), true);
  return g;
}

}  // namespace packsim

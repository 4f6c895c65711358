// Far-pair kernel: Eq. 8 of the far pairs (never touching), summed per particle.
//
// The law without a square root (VanDerWaals::SquaredDistanceForm): a far pair needs its
// squared distance and one division. Each particle sums its far terms in list order (index
// order), so the bits do not depend on the thread count or on the vector width.
//
// One thread evaluates each pair once, from its lower index a, and adds its term to the
// partner's running sum too: partner j receives the pairs i < j in increasing i before it
// sums its own partners > j in increasing index, i.e. its partners in index order, as the
// full list gives them; and the pair's term from j's end is the exact negative (x_j − x_i =
// −(x_i − x_j), shifts negated, the same magnitude: the radii enter in a fixed order). So the
// same bits as every particle summing its whole row (the several-thread path), for half the
// work.
//
// A block of a row goes in three passes: the differences and their squares (indexed loads),
// the terms in a vector loop, then the sums in list order. Tried and slower on this
// machine (engine/README.md, "Speed"): one fused scalar pass (it waits on each division),
// AVX-512 gathers, whole rows from both ends in eight partial sums (twice the indexed loads).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "interactions.hpp"
#include "thread_share.hpp"

namespace packsim {
namespace {

// The far law of one pair of radii: Eq. 8 over |r| from r², zero beyond the cut-off. A pair
// closer than h_min (possible in principle: far pairs only cannot touch) needs Eq. 8 with the
// clamp and a square root: a branch never taken in practice.
struct FarPairLaw {
  VanDerWaals vdw;
  VanDerWaals::SquaredDistanceForm form;
  double cutoff_sq_m2 = 0.0;  // (Ri + Rj + cut-off gap)²
  double clamp_sq_m2 = 0.0;   // (Ri + Rj + h_min)²
  double r1 = 0.0, r2 = 0.0;  // the radii, r1 ≤ r2

  FarPairLaw(const VanDerWaals& v, double ra, double rb)
      : vdw(v), form(v.squared_distance_form(std::min(ra, rb), std::max(ra, rb))), r1(std::min(ra, rb)),
        r2(std::max(ra, rb)) {
    cutoff_sq_m2 = (r1 + r2 + v.cutoff_gap_m) * (r1 + r2 + v.cutoff_gap_m);
    clamp_sq_m2 = (r1 + r2 + v.min_separation_m) * (r1 + r2 + v.min_separation_m);
  }
  // The tested form itself, the cut-off as its numerator's factor (see `keep`).
  static double unclamped(double dist_sq_m2, double sum_sq_m2, double difference_sq_m2, double numerator,
                          double cutoff_sq_m2) {
    return VanDerWaals::SquaredDistanceForm{sum_sq_m2, difference_sq_m2, numerator}.over(
        dist_sq_m2, static_cast<double>(dist_sq_m2 <= cutoff_sq_m2));
  }
  double unclamped(double dist_sq_m2) const {
    return unclamped(dist_sq_m2, form.sum_sq_m2, form.difference_sq_m2, form.numerator, cutoff_sq_m2);
  }
  double clamped(double dist_sq_m2) const {
    const double dist = std::sqrt(dist_sq_m2);
    return dist <= r1 + r2 + vdw.cutoff_gap_m ? vdw.pair_magnitude_over(r1, r2, dist - (r1 + r2), dist) : 0.0;
  }
  double over(double dist_sq_m2) const {
    return dist_sq_m2 < clamp_sq_m2 ? clamped(dist_sq_m2) : unclamped(dist_sq_m2);
  }
};

// The terms g = (|F_v|/|r|) r of `len` entries in a cloned vector loop (GCC vectorises it,
// and the divisions of the lanes overlap); returns how many entries are closer than h_min
// (far_row redoes those with the clamp). The law comes as scalars and the closeness as a
// count: as a struct argument, or with an || or min reduction, GCC left the loop scalar.
[[gnu::noinline, gnu::target_clones("avx512f", "avx2", "default")]] std::int64_t far_terms(
    const double* __restrict rx, const double* __restrict ry, const double* __restrict rz,
    const double* __restrict d2, double* __restrict gx, double* __restrict gy, double* __restrict gz,
    std::int64_t len, double sum_sq_m2, double difference_sq_m2, double numerator, double cutoff_sq_m2,
    double clamp_sq_m2) {
  std::int64_t close = 0;
#pragma omp simd reduction(+ : close)
  for (std::int64_t t = 0; t < len; ++t) {
    const double m = FarPairLaw::unclamped(d2[t], sum_sq_m2, difference_sq_m2, numerator, cutoff_sq_m2);
    gx[t] = m * rx[t];
    gy[t] = m * ry[t];
    gz[t] = m * rz[t];
    close += static_cast<std::int64_t>(d2[t] < clamp_sq_m2);
  }
  return close;
}

constexpr int kFarBlock = 64;

// One block of a row: differences x_a − x_b + shift, their squares, the terms
// g = (|F_v|/|r|) r (the force on a is −g).
struct FarBlock {
  alignas(64) double rx[kFarBlock], ry[kFarBlock], rz[kFarBlock], d2[kFarBlock];
  alignas(64) double gx[kFarBlock], gy[kFarBlock], gz[kFarBlock];
  // Entry t's term from its |F_v|/|r| (the scalar paths; far_terms does the same per lane).
  void set_term(int t, double m) {
    gx[t] = m * rx[t];
    gy[t] = m * ry[t];
    gz[t] = m * rz[t];
  }
};

// What the rows share.
struct FarInputs {
  const PairList& list;
  const Vec3* x;
  const double* R;
  std::array<PairList::FarShift, 9> shift;
  VanDerWaals vdw;
  FarPairLaw equal;  // the law of a monosized bed (radii R[0], R[0])
};

// Σ −(|F_v|/|r|) r over far list entries q0 .. q1 of particle a, in list order, added to
// (fx, fy, fz); with `Scatter` each term is also added to its partner's running sum (+m r).
// `EqualRadii`: every radius is R[0] (a monosized bed), so one law serves every pair;
// otherwise each pair's is built in the scalar pass (the same operations).
template <bool Scatter, bool EqualRadii>
inline void far_row(const FarInputs& in, std::int32_t a, std::int32_t q0, std::int32_t q1, double& fx, double& fy,
                    double& fz, Vec3* sums, FarBlock& blk) {
  const std::int32_t* nb = in.list.far_j.data();
  const std::uint8_t* image = in.list.far_image.data();
  const Vec3* x = in.x;
  const FarPairLaw& e = in.equal;
  const double xa = x[a].x(), ya = x[a].y(), za = x[a].z();
  for (std::int32_t b0 = q0; b0 < q1; b0 += kFarBlock) {
    const int len = std::min<std::int32_t>(kFarBlock, q1 - b0);
    for (int t = 0; t < len; ++t) {
      const std::int32_t b = nb[b0 + t];
      const PairList::FarShift& sh = in.shift[image[b0 + t]];
      const double rx = xa - x[b].x() + sh.x, ry = ya - x[b].y() + sh.y, rz = za - x[b].z();
      blk.rx[t] = rx;
      blk.ry[t] = ry;
      blk.rz[t] = rz;
      blk.d2[t] = rx * rx + ry * ry + rz * rz;
    }
    if constexpr (EqualRadii) {
      if (far_terms(blk.rx, blk.ry, blk.rz, blk.d2, blk.gx, blk.gy, blk.gz, len, e.form.sum_sq_m2,
                    e.form.difference_sq_m2, e.form.numerator, e.cutoff_sq_m2, e.clamp_sq_m2) != 0) [[unlikely]]
        for (int t = 0; t < len; ++t)
          if (blk.d2[t] < e.clamp_sq_m2) blk.set_term(t, e.clamped(blk.d2[t]));
    } else {
      for (int t = 0; t < len; ++t) blk.set_term(t, FarPairLaw(in.vdw, in.R[a], in.R[nb[b0 + t]]).over(blk.d2[t]));
    }
    for (int t = 0; t < len; ++t) {
      const std::int32_t b = nb[b0 + t];
      const double gx = blk.gx[t], gy = blk.gy[t], gz = blk.gz[t];
      fx -= gx;
      fy -= gy;
      fz -= gz;
      if constexpr (Scatter) {
        Vec3& s = sums[b];  // b's term −m (−r) = +m r
        s.x() += gx;
        s.y() += gy;
        s.z() += gz;
      }
    }
  }
}

template <bool EqualRadii>
void far_sums(const FarInputs& in, std::int32_t n, int threads, std::vector<Vec3>& sums) {
  const std::int32_t* start = in.list.far_start.data();
  const std::int32_t* nb = in.list.far_j.data();
  if (threads == 1) {
    sums.assign(static_cast<std::size_t>(n), Vec3::Zero());
    FarBlock blk;
    for (std::int32_t a = 0; a < n; ++a) {
      double fx = sums[a].x(), fy = sums[a].y(), fz = sums[a].z();  // from the partners i < a
      const std::int32_t first = static_cast<std::int32_t>(std::upper_bound(nb + start[a], nb + start[a + 1], a) - nb);
      far_row<true, EqualRadii>(in, a, first, start[a + 1], fx, fy, fz, sums.data(), blk);
      sums[a] = Vec3(fx, fy, fz);  // complete: later particles add only to partners > them
    }
    return;
  }
  sums.resize(static_cast<std::size_t>(n));
#pragma omp parallel num_threads(threads)
  {
    const auto [lo, hi] = thread_share(n, omp_get_thread_num(), omp_get_num_threads());
    FarBlock blk;
    for (std::int64_t a = lo; a < hi; ++a) {
      const auto i = static_cast<std::int32_t>(a);
      double fx = 0.0, fy = 0.0, fz = 0.0;
      far_row<false, EqualRadii>(in, i, start[i], start[i + 1], fx, fy, fz, nullptr, blk);
      sums[a] = Vec3(fx, fy, fz);
    }
  }
}

}  // namespace

void far_van_der_waals(const VanDerWaals& vdw, const PairList& list, const Particles& p, int threads,
                       std::vector<Vec3>& sums) {
  const std::int32_t n = static_cast<std::int32_t>(p.size());
  const double r0 = n > 0 ? p.radius[0] : 0.0;
  const FarInputs in{list, p.position.data(), p.radius.data(), list.far_shift_table(), vdw, FarPairLaw(vdw, r0, r0)};
  if (std::all_of(p.radius.begin(), p.radius.end(), [&](double r) { return r == r0; }))
    far_sums<true>(in, n, threads, sums);
  else
    far_sums<false>(in, n, threads, sums);
}

}  // namespace packsim

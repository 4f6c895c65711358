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
// A position, a shift, a term and a running sum are each one 4-lane value (four_lanes.hpp).
// A monosized bed on a processor with AVX2 goes four entries at a time in one pass
// (far_row_wide); otherwise a block of a row goes in three passes: the differences and their
// squares (indexed loads), |F_v|/|r| in a vector loop, then the terms and their sums in list
// order. Tried and slower (engine/README.md, "Speed"): one fused scalar pass (it waits on each
// division), AVX-512 gathers, whole rows from both ends in eight partial sums (twice the
// indexed loads), prefetching the partners, computing the next group before this one's sums.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "kernels/four_lanes.hpp"
#include "kernels/interactions.hpp"
#include "core/thread_share.hpp"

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

// |F_v|/|r| of `len` entries in a cloned vector loop (GCC vectorises it, and the divisions
// of the lanes overlap); returns how many entries are closer than h_min (far_row redoes those
// with the clamp). The law comes as scalars and the closeness as a count: as a struct
// argument, or with an || or min reduction, GCC left the loop scalar.
[[gnu::noinline, gnu::target_clones("avx512f", "avx2", "default")]] std::int64_t far_magnitudes(
    const double* __restrict d2, double* __restrict m, std::int64_t len, double sum_sq_m2,
    double difference_sq_m2, double numerator, double cutoff_sq_m2, double clamp_sq_m2) {
  std::int64_t close = 0;
#pragma omp simd reduction(+ : close)
  for (std::int64_t t = 0; t < len; ++t) {
    m[t] = FarPairLaw::unclamped(d2[t], sum_sq_m2, difference_sq_m2, numerator, cutoff_sq_m2);
    close += static_cast<std::int64_t>(d2[t] < clamp_sq_m2);
  }
  return close;
}

constexpr int kFarBlock = 64;

// One block of a row: differences r = x_a − x_b + shift (lane 3 unused), their squares, and
// |F_v|/|r| (the force on a is −(|F_v|/|r|) r).
struct FarBlock {
  Slot r[kFarBlock];
  alignas(64) double d2[kFarBlock], m[kFarBlock];
};

// What the rows share: positions and shifts as Slots. The shifts' z lane is −0: z + (−0) is
// z for every z, so r_z has the bits of x_a,z − x_b,z.
struct FarInputs {
  const PairList& list;
  const Slot* x;
  const double* R;
  std::array<Slot, 9> shift;
  VanDerWaals vdw;
  FarPairLaw equal;  // the law of a monosized bed (radii R[0], R[0])
  std::int32_t dummy;  // the slot after the last particle: at −1e10 m on every axis
};

// f + Σ −(|F_v|/|r|) r over far list entries q0 .. q1 of particle a, in list order;
// with `Scatter` each term is also added to its partner's running sum (+m r).
// `EqualRadii`: every radius is R[0] (a monosized bed), so one law serves every pair;
// otherwise each pair's is built in the scalar pass (the same operations).
template <class L, bool Scatter, bool EqualRadii>
[[gnu::always_inline]] inline L far_row(const FarInputs& in, std::int32_t a, std::int32_t q0, std::int32_t q1, L f,
                                        Slot* sums, FarBlock& blk) {
  const std::int32_t* nb = in.list.far_j.data();
  const std::uint8_t* image = in.list.far_image.data();
  const Slot* x = in.x;
  const FarPairLaw& e = in.equal;
  const L xa = load<L>(x[a]);
  for (std::int32_t b0 = q0; b0 < q1; b0 += kFarBlock) {
    const int len = std::min<std::int32_t>(kFarBlock, q1 - b0);
    for (int t = 0; t < len; ++t) {
      const L r = (xa - load<L>(x[nb[b0 + t]])) + load<L>(in.shift[image[b0 + t]]);
      store(blk.r[t], r);
      const L sq = r * r;
      blk.d2[t] = (lane(sq, 0) + lane(sq, 1)) + lane(sq, 2);
    }
    if constexpr (EqualRadii) {
      if (far_magnitudes(blk.d2, blk.m, len, e.form.sum_sq_m2, e.form.difference_sq_m2, e.form.numerator,
                         e.cutoff_sq_m2, e.clamp_sq_m2) != 0) [[unlikely]]
        for (int t = 0; t < len; ++t)
          if (blk.d2[t] < e.clamp_sq_m2) blk.m[t] = e.clamped(blk.d2[t]);
    } else {
      for (int t = 0; t < len; ++t) blk.m[t] = FarPairLaw(in.vdw, in.R[a], in.R[nb[b0 + t]]).over(blk.d2[t]);
    }
    for (int t = 0; t < len; ++t) {
      const L g = blk.m[t] * load<L>(blk.r[t]);
      f -= g;
      if constexpr (Scatter) {  // b's term −m (−r) = +m r
        Slot& s = sums[nb[b0 + t]];
        store(s, load<L>(s) + g);
      }
    }
  }
  return f;
}

// Four entries of a row (partners b, image codes `code`): their terms summed in order into f
// and scattered. Built for AVX2, as its only caller.
template <bool Scatter>
[[gnu::always_inline, gnu::target("avx2")]] inline void far_group_wide(
    const FarInputs& in, const Wide4& xa, const VanDerWaals::SquaredDistanceForm& form, double cutoff_sq,
    double clamp_sq, const std::int32_t (&b)[4], const std::uint8_t (&code)[4], Wide4& f, Slot* sums) {
  Wide4 r[4];
  for (int k = 0; k < 4; ++k) r[k] = (xa - load<Wide4>(in.x[b[k]])) + load<Wide4>(in.shift[code[k]]);
  Wide4 col[4];
  transpose4(r, col);
  const Wide4 d2 = (col[0] * col[0] + col[1] * col[1]) + col[2] * col[2];
  Wide4 m = form.over(d2, one_where(d2 <= cutoff_sq));
  const Mask4 close = d2 < clamp_sq;
  if (any(close)) [[unlikely]]
    for (int k = 0; k < 4; ++k)
      if (close[k] != 0) m[k] = in.equal.clamped(d2[k]);
  for (int k = 0; k < 4; ++k) {  // (f − (+0) is f, to the bit: the dummy's term)
    const Wide4 g = m[k] * r[k];
    f -= g;
    if constexpr (Scatter) {  // b's term −m (−r) = +m r
      Slot& s = sums[b[k]];
      store(s, load<Wide4>(s) + g);
    }
  }
}

// far_row for a monosized bed with AVX2 in one pass: four entries at a time, their
// differences transposed into x, y, z lanes, so r², the cut-off and |F_v|/|r| are one vector
// operation for four pairs (one division) and nothing goes through the block. The same
// operations on each pair as far_row's three passes, the sums in the same order: the same bits.
template <bool Scatter>
[[gnu::always_inline, gnu::target("avx2")]] inline Wide4 far_row_wide(const FarInputs& in, std::int32_t a,
                                                                      std::int32_t q0, std::int32_t q1, Wide4 f,
                                                                      Slot* sums) {
  const std::int32_t* nb = in.list.far_j.data();
  const std::uint8_t* image = in.list.far_image.data();
  // The law's constants as locals: read through `in`, they were loaded again for every group
  // (the stores to the sums might have changed them, as far as the compiler knew).
  const VanDerWaals::SquaredDistanceForm form = in.equal.form;
  const double cutoff_sq = in.equal.cutoff_sq_m2, clamp_sq = in.equal.clamp_sq_m2;
  const Wide4 xa = load<Wide4>(in.x[a]);
  std::int32_t q = q0;
  for (; q + 4 <= q1; q += 4) {
    const std::int32_t b[4] = {nb[q], nb[q + 1], nb[q + 2], nb[q + 3]};
    const std::uint8_t code[4] = {image[q], image[q + 1], image[q + 2], image[q + 3]};
    far_group_wide<Scatter>(in, xa, form, cutoff_sq, clamp_sq, b, code, f, sums);
  }
  if (q < q1) {  // the row's last 1–3 entries, the missing lanes the dummy partner (m = +0)
    std::int32_t b[4];
    std::uint8_t code[4];
    for (int k = 0; k < 4; ++k) {
      const bool in_row = q + k < q1;
      b[k] = in_row ? nb[q + k] : in.dummy;
      code[k] = in_row ? image[q + k] : PairList::far_image_code(0, 0);
    }
    far_group_wide<Scatter>(in, xa, form, cutoff_sq, clamp_sq, b, code, f, sums);
  }
  return f;
}

// The positions as Slots (x, y, z, 0), and the sums' scratch, kept between steps.
struct FarScratch {
  std::vector<Slot> x, sums;
};

// One thread: every particle's row from its first partner above it, each term scattered.
template <class L, bool EqualRadii>
[[gnu::always_inline]] inline void far_half_rows(const FarInputs& in, std::int32_t n, FarScratch& scratch,
                                                 Vec3* sums) {
  const std::int32_t* start = in.list.far_start.data();
  const std::int32_t* middle = in.list.far_middle.data();
  scratch.sums.assign(static_cast<std::size_t>(n) + 1, Slot{});
  Slot* s = scratch.sums.data();
  FarBlock blk;
  for (std::int32_t a = 0; a < n; ++a) {
    // Started from the partners i < a.
    const L f = far_row<L, true, EqualRadii>(in, a, middle[a], start[a + 1], load<L>(s[a]), s, blk);
    sums[a] = Vec3(lane(f, 0), lane(f, 1), lane(f, 2));  // complete: later particles add only to partners > them
  }
}

// Several threads: the whole rows of particles [lo, hi), each thread its share.
template <class L, bool EqualRadii>
[[gnu::always_inline]] inline void far_full_rows(const FarInputs& in, std::int64_t lo, std::int64_t hi, Vec3* sums) {
  const std::int32_t* start = in.list.far_start.data();
  FarBlock blk;
  for (std::int64_t a = lo; a < hi; ++a) {
    const auto i = static_cast<std::int32_t>(a);
    const L f = far_row<L, false, EqualRadii>(in, i, start[i], start[i + 1], load<L>(Slot{}), nullptr, blk);
    sums[a] = Vec3(lane(f, 0), lane(f, 1), lane(f, 2));
  }
}

// Both for this processor: Wide4 where it has AVX2 (these two are built for it), else Pair4;
// a monosized bed's rows through far_row_wide. (The dispatch is per call, not per parallel
// region: the region's outlined body would not inherit an AVX2 target. The two loops are
// written again for far_row_wide: a function built for AVX2 inlines only into another.)
template <bool EqualRadii>
[[gnu::noinline, gnu::target("avx2")]] void far_half_rows_avx2(const FarInputs& in, std::int32_t n,
                                                               FarScratch& scratch, Vec3* sums) {
  if constexpr (EqualRadii) {
    const std::int32_t* start = in.list.far_start.data();
    const std::int32_t* middle = in.list.far_middle.data();
    scratch.sums.assign(static_cast<std::size_t>(n) + 1, Slot{});
    Slot* s = scratch.sums.data();
    for (std::int32_t a = 0; a < n; ++a) {
      const Wide4 f = far_row_wide<true>(in, a, middle[a], start[a + 1], load<Wide4>(s[a]), s);
      sums[a] = Vec3(f[0], f[1], f[2]);
    }
  } else {
    far_half_rows<Wide4, false>(in, n, scratch, sums);
  }
}
template <bool EqualRadii>
[[gnu::noinline, gnu::target("avx2")]] void far_full_rows_avx2(const FarInputs& in, std::int64_t lo, std::int64_t hi,
                                                               Vec3* sums) {
  if constexpr (EqualRadii) {
    const std::int32_t* start = in.list.far_start.data();
    for (std::int64_t a = lo; a < hi; ++a) {
      const auto i = static_cast<std::int32_t>(a);
      const Wide4 f = far_row_wide<false>(in, i, start[i], start[i + 1], Wide4{0.0, 0.0, 0.0, 0.0}, nullptr);
      sums[a] = Vec3(f[0], f[1], f[2]);
    }
  } else {
    far_full_rows<Wide4, false>(in, lo, hi, sums);
  }
}

template <bool EqualRadii>
void far_sums(const FarInputs& in, std::int32_t n, int threads, FarScratch& scratch, std::vector<Vec3>& sums,
              FarLanes lanes) {
  static const bool cpu_avx2 = __builtin_cpu_supports("avx2");
  const bool avx2 = cpu_avx2 && lanes == FarLanes::for_cpu;
  sums.resize(static_cast<std::size_t>(n));
  Vec3* out = sums.data();
  if (threads == 1) {
    if (avx2)
      far_half_rows_avx2<EqualRadii>(in, n, scratch, out);
    else
      far_half_rows<Pair4, EqualRadii>(in, n, scratch, out);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const auto [lo, hi] = thread_share(n, omp_get_thread_num(), omp_get_num_threads());
    if (avx2)
      far_full_rows_avx2<EqualRadii>(in, lo, hi, out);
    else
      far_full_rows<Pair4, EqualRadii>(in, lo, hi, out);
  }
}

}  // namespace

void far_van_der_waals(const VanDerWaals& vdw, const PairList& list, const Particles& p, int threads,
                       std::vector<Vec3>& sums, FarLanes lanes) {
  const std::int32_t n = static_cast<std::int32_t>(p.size());
  if (list.far_j.empty()) {  // (d ≥ 20 µm at the defaults: no far pair; the copy below was 4 % of a step)
    sums.assign(static_cast<std::size_t>(n), Vec3::Zero());
    return;
  }
  const double r0 = p.radius[0];
  // Per calling thread (each Simulation steps in one thread): no allocation after the first step.
  thread_local FarScratch scratch;
  scratch.x.resize(static_cast<std::size_t>(n) + 1);
  for (std::int32_t a = 0; a < n; ++a) scratch.x[a] = Slot{{p.position[a].x(), p.position[a].y(), p.position[a].z(), 0.0}};
  // The dummy partner: r = x_a + 1e10 m > 0 on every axis, so m r = +0 in every lane.
  scratch.x[n] = Slot{{-1e10, -1e10, -1e10, 0.0}};
  std::array<Slot, 9> shift{};
  const std::array<PairList::FarShift, 9> table = list.far_shift_table();
  for (int c = 0; c < 9; ++c) shift[c] = Slot{{table[c].x, table[c].y, -0.0, 0.0}};
  const FarInputs in{list, scratch.x.data(), p.radius.data(), shift, vdw, FarPairLaw(vdw, r0, r0), n};
  if (std::all_of(p.radius.begin(), p.radius.end(), [&](double r) { return r == r0; }))
    far_sums<true>(in, n, threads, scratch, sums, lanes);
  else
    far_sums<false>(in, n, threads, scratch, sums, lanes);
}

}  // namespace packsim

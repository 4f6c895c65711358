// Near-pair kernel: Eqs. 5–8 for every near pair, evaluated a block of pairs at a time in
// vector lanes (see interactions.hpp for the contract, PairKernel).
//
// Why blocks: one pair at a time, a contact costs five square roots and four divisions in
// sequence plus branches that the processor guesses wrong (touching or not, sliding or
// sticking, a fresh spring or not): ≈ 37 ns per contact of a settled 1000 µm bed. Here a block
// of pairs is gathered into arrays (structure of arrays), every law is evaluated for all of
// them in one branch-free loop that the compiler vectorises (a per-lane choice instead of a
// branch), and the results are scattered back in pair order. Where the van der Waals cut-off
// is shorter than the skin (any scene without it; d ≥ 20 µm in the paper's scene), only the
// close pairs are gathered (ClosePairs, check_close_pairs): a settled 1000 µm bed lists 3.95
// pairs a particle, 2.49 touch, 2.77 are close; in a free fall nearly no listed pair is.
// The gather and the close pairs' range test go four pairs at a time where the processor has
// AVX2 (one load per quarter of a PairState, the lanes transposed).
//
// Same bits: each lane calls the laws' one body (contact_point_velocity and contact_forces,
// forces/contact_laws.hpp, and VanDerWaals::pair_over), which the scalar path (evaluate() in
// interactions.cpp) calls too, and -ffp-contract=off keeps
// multiply-adds unfused, so the results do not depend on the vector width (target_clones) and
// equal those of pair_forces(), the scalar form the tests and diagnostics use.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include <immintrin.h>
#include <omp.h>

#include "kernels/four_lanes.hpp"
#include "kernels/interactions.hpp"
#include "core/thread_share.hpp"

namespace packsim {
namespace {

constexpr int kBlock = 64;

// One block of pairs: gathered inputs, then the outputs of the law evaluation.
struct PairBlock {
  // Geometry and state, per pair (i = a, j = b).
  alignas(64) double rx[kBlock], ry[kBlock], rz[kBlock];  // x_a − x_b + shift, m
  alignas(64) double ra[kBlock], rb[kBlock];              // radii, m
  alignas(64) double ma[kBlock], mb[kBlock];              // masses (implicit dashpot only), kg
  alignas(64) double vx[kBlock], vy[kBlock], vz[kBlock];  // v_a − v_b, m/s
  alignas(64) double sx[kBlock], sy[kBlock], sz[kBlock];  // R_a ω_a + R_b ω_b, m/s
  alignas(64) double hx[kBlock], hy[kBlock], hz[kBlock];  // ξ_s in, then out, m
  // Outputs.
  alignas(64) double fx[kBlock], fy[kBlock], fz[kBlock];  // total force on a, N
  alignas(64) double tx[kBlock], ty[kBlock], tz[kBlock];  // n̂ × F_s, N
  alignas(64) double roll[kBlock];                        // |F_n| (rolling), N
  alignas(64) double nx[kBlock], ny[kBlock], nz[kBlock];  // n̂ (touching pairs)
  alignas(64) double dashpot_c[kBlock];                   // c, N s/m (implicit dashpot)
  alignas(64) std::int64_t touching[kBlock];              // 1 if ξ_n > 0 (implicit dashpot)
  alignas(64) int lane_pair[kBlock];                       // the lane's pair, k − k0
};

// What a block's evaluation reads besides the block, by value (no aliasing with it): the laws'
// constants (forces/contact_laws.hpp), the step, and the force range.
struct BlockConstants {
  Laws laws;
  double dt_s;          // the ξ_s increment's dt (and the implicit dashpot's)
  double cutoff_gap_m;  // van der Waals cut-off, 0 without van der Waals
};

// The contacts and the largest overlap fraction of a block, over its first `valid` lanes.
struct BlockStats {
  double max_overlap_fraction;
  std::int64_t contacts;
};

// The laws of F for the first `len` lanes of the block: `valid` pairs, then copies of lane 0
// that pad `len` to a multiple of the vector width (their results are not read). Each line
// mirrors one of the scalar laws; where they branch, this selects. Discarded lanes may compute
// NaN (0/0 of a fresh spring, √ of a negative u while sliding): no traps are assumed
// (-fno-trapping-math).
// Every scene choice the lanes depend on is a template argument (F; the normal law's type N;
// the tangential law, LinearSpring) or arithmetic (the friction load's weights): a choice made
// at run time inside the loop (a loop-invariant condition) let GCC split the loop into paths,
// and it then gave up vectorising it ("control flow in loop"): the contact lanes ran one pair
// at a time, and a whole coarse settling run took 2.1× as long.
template <unsigned F, class N, bool LinearSpring>
[[gnu::noinline, gnu::target_clones("avx512f", "avx2", "default")]] BlockStats evaluate_block(
    PairBlock& __restrict blk, int len, int valid, const BlockConstants c) {
  constexpr bool kVdw = (F & kVanDerWaals) != 0u, kImp = (F & kImplicitDashpot) != 0u, kRoll = (F & kRolling) != 0u;
  double max_ov = 0.0;
  std::int64_t contacts = 0;
  // A 64-bit lane index: compared with `valid` it is a vector value, and as a 32-bit int it
  // made the compiler pick 16 lanes a pass (its narrowest type), leaving blocks of 8 (and
  // the last 8 of 24, 40, 56) to a scalar epilogue, a third of this function's time.
  const std::int64_t n_valid = valid;
#pragma omp simd reduction(max : max_ov) reduction(+ : contacts)
  for (std::int64_t t = 0; t < len; ++t) {
    const double rx = blk.rx[t], ry = blk.ry[t], rz = blk.rz[t], ra = blk.ra[t], rb = blk.rb[t];
    const double dist2 = (rx * rx + ry * ry) + rz * rz;
    const double rsum = ra + rb, range = rsum + c.cutoff_gap_m;
    const bool in_range = dist2 <= range * range;  // false for NaN too
    const double dist = std::sqrt(dist2);
    const double overlap = rsum - dist;  // from the difference vector
    const bool touch = in_range && overlap > 0.0;
    const double inv = 1.0 / dist;
    const double nx = rx * inv, ny = ry * inv, nz = rz * inv;

    // Velocities at the contact point (fill_velocities).
    const double vx = blk.vx[t], vy = blk.vy[t], vz = blk.vz[t];
    const ContactPointVelocity<double> cv = contact_point_velocity(vx, vy, vz, blk.sx[t], blk.sy[t], blk.sz[t], nx, ny, nz);

    // Eq. 8: in contact |F_v| at h_min (along n̂), apart |F_v|/|r| (times r): one evaluation,
    // its divisor chosen per lane (each lane's result is the one its case reads).
    double v = 0.0;
    if constexpr (kVdw) v = c.laws.vdw.pair_over(ra, rb, dist - rsum, touch ? 1.0 : dist);

    // The laws of the contact (contact_forces, as the scalar path calls it; the lanes apart
    // compute it too and discard it).
    double hx = blk.hx[t], hy = blk.hy[t], hz = blk.hz[t];
    double mstar = 0.0;
    if constexpr (kImp) mstar = blk.ma[t] * blk.mb[t] / (blk.ma[t] + blk.mb[t]);
    const ContactForces<double> cf = contact_forces<F, N, LinearSpring>(
        c.laws, ra * rb / rsum, overlap, cv.normal, mstar, v, nx, ny, nz, cv.tx, cv.ty, cv.tz, c.dt_s, hx, hy, hz);
    const double fsx = cf.fsx, fsy = cf.fsy, fsz = cf.fsz;

    // Sum as evaluate() composes it: normal + tangential (+ the attraction).
    double fx = cf.normal * nx + fsx, fy = cf.normal * ny + fsy, fz = cf.normal * nz + fsz;
    if constexpr (kVdw || N::adhesive) {
      fx += -cf.attraction * nx;
      fy += -cf.attraction * ny;
      fz += -cf.attraction * nz;
    }
    double ox = 0.0, oy = 0.0, oz = 0.0;  // apart but in range: Eq. 8 alone
    if constexpr (kVdw) {
      ox = -v * rx;
      oy = -v * ry;
      oz = -v * rz;
    }
    const bool apart_in_range = in_range && !touch;
    blk.fx[t] = touch ? fx : (kVdw && apart_in_range ? ox : 0.0);
    blk.fy[t] = touch ? fy : (kVdw && apart_in_range ? oy : 0.0);
    blk.fz[t] = touch ? fz : (kVdw && apart_in_range ? oz : 0.0);
    blk.tx[t] = touch ? ny * fsz - nz * fsy : 0.0;
    blk.ty[t] = touch ? nz * fsx - nx * fsz : 0.0;
    blk.tz[t] = touch ? nx * fsy - ny * fsx : 0.0;
    blk.roll[t] = kRoll && touch ? cf.load : 0.0;
    blk.hx[t] = touch ? hx : 0.0;  // apart: the history is erased
    blk.hy[t] = touch ? hy : 0.0;
    blk.hz[t] = touch ? hz : 0.0;
    if constexpr (kImp) {  // read by the implicit dashpot only
      blk.nx[t] = nx;
      blk.ny[t] = ny;
      blk.nz[t] = nz;
      blk.dashpot_c[t] = touch ? cf.dashpot : 0.0;
    }
    // (Padding lanes, t ≥ valid, repeat lane 0: they may not count twice; a maximum is unmoved.)
    max_ov = std::max(max_ov, touch ? overlap / std::min(ra, rb) : 0.0);
    contacts += touch && t < n_valid ? 1 : 0;
    if constexpr (kImp) blk.touching[t] = touch ? 1 : 0;
  }
  return {max_ov, contacts};
}

using BlockEvaluator = BlockStats (*)(PairBlock&, int, int, BlockConstants);

// evaluate_block of F for the scene's normal law (with_normal_law: the one place that maps
// the choice to a type) and tangential law, chosen once a call. Only the laws F uses are told
// apart: one instance where F has no normal or no tangential law.
template <unsigned F>
BlockEvaluator block_evaluator(const Laws& laws) {
  constexpr bool kNorm = (F & kNormal) != 0u, kTan = kNorm && (F & kTangential) != 0u;
  if constexpr (!kNorm) {
    return &evaluate_block<F, HertzLaw, false>;
  } else {
    return with_normal_law(laws.normal_law, [&](auto law) -> BlockEvaluator {
      using N = decltype(law);
      if constexpr (kTan) return laws.linear_spring ? &evaluate_block<F, N, true> : &evaluate_block<F, N, false>;
      else return &evaluate_block<F, N, false>;
    });
  }
}

// The AVX2 forms (packing, range test, gather, one thread's sums), unless the caller asks
// for the portable ones (ForceInputs::portable_forms).
inline bool use_avx2(bool portable) {
  static const bool cpu_avx2 = __builtin_cpu_supports("avx2");
  return cpu_avx2 && !portable;
}

// Particles [lo, hi) into `state` (sized N); with `reference` (3 per particle), returns an
// upper bound of the largest |x − x_ref|², m² (it decides only when to check the close pairs
// again: ClosePairs).
double pack_state_one_at_a_time(const ForceInputs& in, PairState* state, std::int64_t lo, std::int64_t hi,
                                const double* reference) {
  const Particles& p = *in.particles;
  double max_d2 = 0.0;
  for (std::int64_t a = lo; a < hi; ++a) {
    const Vec3& x = p.position[a];
    const Vec3& v = in.velocity[a];
    const Vec3& w = in.angular_velocity[a];
    const double r = p.radius[a];
    state[a] = {x.x(), x.y(), x.z(), r, v.x(), v.y(), v.z(), p.mass[a], r * w.x(), r * w.y(), r * w.z(), 0.0};
    if (reference != nullptr) {
      const double dx = x.x() - reference[3 * a], dy = x.y() - reference[3 * a + 1], dz = x.z() - reference[3 * a + 2];
      max_d2 = std::max(max_d2, (dx * dx + dy * dy) + dz * dz);
    }
  }
  return max_d2;
}

// The same with AVX2, a particle's three quarters from three masked loads (lane 3 of a Vec3
// load is not read); the bound is Σ_c max_a (x_c − x_ref,c)², which is ≥ max_a |x − x_ref|².
// The stored values have the bits of the scalar form's (the same products r ω).
[[gnu::target("avx2"), gnu::noinline]] double pack_state_avx2(const ForceInputs& in, PairState* state,
                                                               std::int64_t lo, std::int64_t hi,
                                                               const double* reference) {
  const Particles& p = *in.particles;
  const double* x = p.position.data()->data();
  const double* v = in.velocity->data();
  const double* w = in.angular_velocity->data();
  const double* r = p.radius.data();
  const double* mass = p.mass.data();
  const __m256i xyz = _mm256_set_epi64x(0, -1, -1, -1);
  __m256d moved = _mm256_setzero_pd();
  for (std::int64_t a = lo; a < hi; ++a) {
    const __m256d x4 = _mm256_maskload_pd(x + 3 * a, xyz), r4 = _mm256_broadcast_sd(r + a);
    _mm256_store_pd(&state[a].x, _mm256_blend_pd(x4, r4, 0b1000));
    _mm256_store_pd(&state[a].vx, _mm256_blend_pd(_mm256_maskload_pd(v + 3 * a, xyz), _mm256_broadcast_sd(mass + a), 0b1000));
    _mm256_store_pd(&state[a].rwx, _mm256_mul_pd(r4, _mm256_maskload_pd(w + 3 * a, xyz)));  // lane 3: R·0
    if (reference != nullptr) {
      const __m256d d = _mm256_sub_pd(x4, _mm256_maskload_pd(reference + 3 * a, xyz));
      moved = _mm256_max_pd(moved, _mm256_mul_pd(d, d));
    }
  }
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, moved);
  return (lanes[0] + lanes[1]) + lanes[2];
}

double pack_state(const ForceInputs& in, PairState* state, std::int64_t lo, std::int64_t hi, const double* reference,
                  bool portable) {
  return use_avx2(portable) ? pack_state_avx2(in, state, lo, hi, reference)
                            : pack_state_one_at_a_time(in, state, lo, hi, reference);
}

// ClosePairs::margin_m as a fraction of the smallest radius: the pairs it adds (0.28 a
// particle in a settled 1000 µm bed at 0.01, on 2.49 touching and 3.95 listed) against how
// often the particles' motion forces a new check.
constexpr double kCloseMarginRadii = 0.01;

// Whether `close` still holds for this list and these positions (max_moved_sq: the largest
// squared displacement since its check; pack_state).
bool close_pairs_hold(const ClosePairs& close, const PairList& list, std::int64_t n, double max_moved_sq) {
  return close.list == &list && list.identity != 0 && close.identity == list.identity &&
         close.reference.size() == static_cast<std::size_t>(3 * n) &&
         max_moved_sq < 0.0625 * close.margin_m * close.margin_m;
}

// The positions' key for close_pairs_hold's displacement (nullptr: no valid reference).
const double* close_reference(const ClosePairs& close, const PairList& list, std::int64_t n) {
  return close_pairs_hold(close, list, n, 0.0) ? close.reference.data() : nullptr;
}

// Which pairs run_block evaluates: every pair of its range, or those listed (ClosePairs).
enum class Lanes { all, listed };

// The range test of check_close_pairs: pairs k0 .. k0 + len within the force range (the
// cut-off given with the margin added) written to the block's lanes 0, 1, … (their
// differences rx, ry, rz and lane_pair), in pair order; returns how many. Two forms, the same
// decisions and the same stored bits (the same operations on each pair): one pair at a time,
// and four (AVX2: positions and radii as one load per particle, the four kept lanes
// compacted by a table instead of one store per pair and lane).
struct RangeTest {
  const PairState* state;
  const std::int32_t* pi;
  const std::int32_t* pj;
  const double* shx;
  const double* shy;
  double cutoff_gap_m;

  // Pairs t0 .. len of the block, the first m lanes already written. Without a branch: every
  // pair is written to lane m, and m moves on only if it is in range.
  int one_at_a_time(PairBlock& blk, std::int64_t k0, int m, int t0, int len) const {
    for (int t = t0; t < len; ++t) {
      const std::int64_t k = k0 + t;
      const PairState& A = state[pi[k]];
      const PairState& B = state[pj[k]];
      const double rx = (A.x - B.x) + shx[k], ry = (A.y - B.y) + shy[k], rz = A.z - B.z;
      const double dist2 = (rx * rx + ry * ry) + rz * rz;
      const double range = (A.r + B.r) + cutoff_gap_m;
      blk.rx[m] = rx;
      blk.ry[m] = ry;
      blk.rz[m] = rz;
      blk.lane_pair[m] = t;
      m += dist2 <= range * range ? 1 : 0;
    }
    return m;
  }

  [[gnu::target("avx2"), gnu::noinline]] int four_at_a_time(PairBlock& blk, std::int64_t k0, int len) const;
};

// For each 4-bit mask of kept lanes: the kept lanes first (as 32-bit halves of doubles, for
// vpermd), their lane numbers, and their count.
struct Compaction {
  alignas(32) std::int32_t halves[8];
  alignas(16) std::int32_t lanes[4];
  int count;
};
constexpr std::array<Compaction, 16> compaction_table() {
  std::array<Compaction, 16> table{};
  for (int mask = 0; mask < 16; ++mask) {
    int n = 0;
    for (int lane = 0; lane < 4; ++lane)
      if ((mask >> lane & 1) != 0) {
        table[mask].halves[2 * n] = 2 * lane;
        table[mask].halves[2 * n + 1] = 2 * lane + 1;
        table[mask].lanes[n] = lane;
        ++n;
      }
    table[mask].count = n;
  }
  return table;
}
constexpr std::array<Compaction, 16> kCompaction = compaction_table();

// The lanes of v in the order `halves` gives (Compaction::halves).
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d compact(__m256d v, __m256i halves) {
  return _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(v), halves));
}

// A group of four stores whole vectors at lane m (m ≤ t, so lanes m .. m + 3 < len ≤ kBlock):
// the lanes past the kept ones are overwritten by the next group or never read.
int RangeTest::four_at_a_time(PairBlock& blk, std::int64_t k0, int len) const {
  const __m256d cutoff = _mm256_set1_pd(cutoff_gap_m);
  int m = 0, t = 0;
  for (; t + 4 <= len; t += 4) {
    const std::int64_t k = k0 + t;
    __m256d e[4];  // (x_a − x_b, y_a − y_b, z_a − z_b, R_a + R_b) per pair
    for (int q = 0; q < 4; ++q) {
      const __m256d a = _mm256_load_pd(&state[pi[k + q]].x), b = _mm256_load_pd(&state[pj[k + q]].x);
      e[q] = _mm256_blend_pd(_mm256_sub_pd(a, b), _mm256_add_pd(a, b), 0b1000);
    }
    __m256d col[4];
    transpose4(e, col);
    const __m256d rx = _mm256_add_pd(col[0], _mm256_loadu_pd(shx + k));
    const __m256d ry = _mm256_add_pd(col[1], _mm256_loadu_pd(shy + k));
    const __m256d rz = col[2];
    const __m256d range = _mm256_add_pd(col[3], cutoff);
    const __m256d dist2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(rx, rx), _mm256_mul_pd(ry, ry)),
                                        _mm256_mul_pd(rz, rz));
    const int kept = _mm256_movemask_pd(_mm256_cmp_pd(dist2, _mm256_mul_pd(range, range), _CMP_LE_OQ));
    const Compaction& to = kCompaction[kept];
    const __m256i halves = _mm256_load_si256(reinterpret_cast<const __m256i*>(to.halves));
    _mm256_storeu_pd(blk.rx + m, compact(rx, halves));
    _mm256_storeu_pd(blk.ry + m, compact(ry, halves));
    _mm256_storeu_pd(blk.rz + m, compact(rz, halves));
    const __m128i lanes = _mm_load_si128(reinterpret_cast<const __m128i*>(to.lanes));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(blk.lane_pair + m), _mm_add_epi32(lanes, _mm_set1_epi32(t)));
    m += to.count;
  }
  return one_at_a_time(blk, k0, m, t, len);
}

// run_block's gather, four lanes at a time (AVX2): r = x_a − x_b + shift, the radii,
// v_a − v_b and R_a ω_a + R_b ω_b of lanes 0 .. m (lane t is pair k0 + lane_pair[t] if
// `listed`, else k0 + t); returns how many lanes it did (a multiple of 4), the rest are
// run_block's. The same operations on each pair as run_block's scalar loop.
[[gnu::target("avx2"), gnu::noinline]] int gather_four_at_a_time(const PairState* state, const PairList& list,
                                                                   PairBlock& blk, std::int64_t k0, int m,
                                                                   bool listed) {
  const std::int32_t* pi = list.i.data();
  const std::int32_t* pj = list.j.data();
  const double* shx = list.shift_x.data();
  const double* shy = list.shift_y.data();
  int t = 0;
  for (; t + 4 <= m; t += 4) {
    __m256d d[4], v[4], s[4], b[4];  // (x_a − x_b, R_a), (v_a − v_b, ·), (R_a ω_a + R_b ω_b, ·), (x_b, R_b)
    std::int64_t k[4];
    for (int q = 0; q < 4; ++q) {
      k[q] = k0 + (listed ? blk.lane_pair[t + q] : t + q);
      const PairState& A = state[pi[k[q]]];
      const PairState& B = state[pj[k[q]]];
      const __m256d a = _mm256_load_pd(&A.x);
      b[q] = _mm256_load_pd(&B.x);
      d[q] = _mm256_blend_pd(_mm256_sub_pd(a, b[q]), a, 0b1000);
      v[q] = _mm256_sub_pd(_mm256_load_pd(&A.vx), _mm256_load_pd(&B.vx));
      s[q] = _mm256_add_pd(_mm256_load_pd(&A.rwx), _mm256_load_pd(&B.rwx));
    }
    const __m256d sx4 = listed ? _mm256_set_pd(shx[k[3]], shx[k[2]], shx[k[1]], shx[k[0]]) : _mm256_loadu_pd(shx + k[0]);
    const __m256d sy4 = listed ? _mm256_set_pd(shy[k[3]], shy[k[2]], shy[k[1]], shy[k[0]]) : _mm256_loadu_pd(shy + k[0]);
    __m256d col[4];
    transpose4(d, col);
    _mm256_store_pd(blk.rx + t, _mm256_add_pd(col[0], sx4));
    _mm256_store_pd(blk.ry + t, _mm256_add_pd(col[1], sy4));
    _mm256_store_pd(blk.rz + t, col[2]);
    _mm256_store_pd(blk.ra + t, col[3]);
    transpose4(b, col);
    _mm256_store_pd(blk.rb + t, col[3]);
    transpose4(v, col);
    _mm256_store_pd(blk.vx + t, col[0]), _mm256_store_pd(blk.vy + t, col[1]), _mm256_store_pd(blk.vz + t, col[2]);
    transpose4(s, col);
    _mm256_store_pd(blk.sx + t, col[0]), _mm256_store_pd(blk.sy + t, col[1]), _mm256_store_pd(blk.sz + t, col[2]);
  }
  return t;
}

// Pairs k0 .. k0 + len of the list (Lanes::all), or the `len` pairs `listed` (k0 = 0,
// Lanes::listed), are gathered into `blk`, evaluated, and each hands its results to
// `take(k, t)` (t: its lane in `blk`), in pair order. A pair evaluated out of range gets zero
// force, torque and rolling term and an erased history.
//
// Why only the close pairs, where they are known: a pair left out is one the laws would have
// given a zero force, torque and rolling term and an erased history (check_close_pairs erased
// it, and it has stayed out of range since), which is what the caller's sums see now. Leaving
// out a +0 term changes no bit: x + (+0) differs from x only for x = −0, and a sum that
// starts at +0 is never −0 (in round-to-nearest a + b is −0 only if both are, and an exact
// cancellation gives +0).
template <unsigned F, Lanes Mode, class Take>
inline void run_block(BlockEvaluator evaluate, const BlockConstants& c, const PairState* state, PairList& list, PairBlock& blk,
                      std::int64_t k0, int len, const std::int32_t* listed, bool portable_forms,
                      double& max_ov, std::int64_t& contacts, Take&& take) {
  const std::int32_t* pi = list.i.data();
  const std::int32_t* pj = list.j.data();
  const double* shx = list.shift_x.data();
  const double* shy = list.shift_y.data();
  const Vec3* hist = list.history.data();
  const int m = len;
  if constexpr (Mode == Lanes::listed)
    for (int t = 0; t < m; ++t) blk.lane_pair[t] = listed[t];
  const int gathered =
      use_avx2(portable_forms) ? gather_four_at_a_time(state, list, blk, k0, m, Mode == Lanes::listed) : 0;
  for (int t = 0; t < m; ++t) {
    const int q = Mode != Lanes::all ? blk.lane_pair[t] : t;
    const std::int64_t k = k0 + q;
    const PairState& A = state[pi[k]];
    const PairState& B = state[pj[k]];
    if constexpr (Mode == Lanes::all) blk.lane_pair[t] = t;
    if constexpr ((F & kImplicitDashpot) != 0u) {
      blk.ma[t] = A.m;
      blk.mb[t] = B.m;
    }
    if (t >= gathered) {
      blk.rx[t] = (A.x - B.x) + shx[k];
      blk.ry[t] = (A.y - B.y) + shy[k];
      blk.rz[t] = A.z - B.z;
      blk.ra[t] = A.r;
      blk.rb[t] = B.r;
      blk.vx[t] = A.vx - B.vx;
      blk.vy[t] = A.vy - B.vy;
      blk.vz[t] = A.vz - B.vz;
      blk.sx[t] = A.rwx + B.rwx;
      blk.sy[t] = A.rwy + B.rwy;
      blk.sz[t] = A.rwz + B.rwz;
    }
    blk.hx[t] = hist[k].x();
    blk.hy[t] = hist[k].y();
    blk.hz[t] = hist[k].z();
  }
  // Lanes up to a multiple of 8 get copies of lane 0 (results unused): the vector loop then
  // has no scalar remainder, which costs a whole vector pass per leftover lane.
  const int padded = m == 0 ? 0 : std::min(kBlock, (m + 7) & ~7);
  for (int t = m; t < padded; ++t) {
    blk.rx[t] = blk.rx[0], blk.ry[t] = blk.ry[0], blk.rz[t] = blk.rz[0];
    blk.ra[t] = blk.ra[0], blk.rb[t] = blk.rb[0];
    if constexpr ((F & kImplicitDashpot) != 0u) blk.ma[t] = blk.ma[0], blk.mb[t] = blk.mb[0];
    blk.vx[t] = blk.vx[0], blk.vy[t] = blk.vy[0], blk.vz[t] = blk.vz[0];
    blk.sx[t] = blk.sx[0], blk.sy[t] = blk.sy[0], blk.sz[t] = blk.sz[0];
    blk.hx[t] = blk.hx[0], blk.hy[t] = blk.hy[0], blk.hz[t] = blk.hz[0];
  }
  const BlockStats bs = m > 0 ? evaluate(blk, padded, m, c) : BlockStats{0.0, 0};
  max_ov = std::max(max_ov, bs.max_overlap_fraction);
  contacts += bs.contacts;
  Vec3* history = list.history.data();
  double* dashpot_c = list.dashpot_coefficient.data();
  Vec3* contact_normal = list.contact_normal.data();
  for (int t = 0; t < m; ++t) {
    const std::int64_t k = k0 + blk.lane_pair[t];
    history[k] = Vec3(blk.hx[t], blk.hy[t], blk.hz[t]);
    if constexpr ((F & kImplicitDashpot) != 0u) {
      dashpot_c[k] = blk.dashpot_c[t];
      // (contact_normal is read only where dashpot_c != 0.)
      if (blk.touching[t] != 0) contact_normal[k] = Vec3(blk.nx[t], blk.ny[t], blk.nz[t]);
    }
    take(k, t);
  }
}

// One thread's running totals of the current particle i (pair_kernel_run).
struct RunningSums {
  std::int32_t i = -1;
  PairSums sums{Vec3::Zero(), Vec3::Zero(), 0.0};
};

// One thread's sums of pair k's lane t, the scalar form (add_to_sums_avx2 is its AVX2 form):
// b's force takes −F, i's running totals +F; run.i's totals go back to `sums` when i changes.
inline void add_to_sums(const PairBlock& blk, const std::int32_t* pi, const std::int32_t* pj, std::int64_t k, int t,
                        PairSums* sums, RunningSums& run) {
  const std::int32_t a = pi[k], b = pj[k];
  if (a != run.i) {
    if (run.i >= 0) sums[run.i] = run.sums;
    run.i = a;
    run.sums = sums[a];
  }
  const Vec3 force(blk.fx[t], blk.fy[t], blk.fz[t]), nxfs(blk.tx[t], blk.ty[t], blk.tz[t]);
  PairSums& sb = sums[b];
  sb.force -= force;
  run.sums.force += force;
  sb.n_cross_fs += nxfs;
  run.sums.n_cross_fs += nxfs;
  sb.rolling += blk.roll[t];
  run.sums.rolling += blk.roll[t];
}

// One thread's sums of a block's m evaluated lanes (lane t: pair k0 + lane_pair[t]), AVX2:
// the scalar take of pair_kernel_run with each record as two 4-lane values. A pair's
// (F, n̂ × F_s, |F_n|) is transposed from the block's columns; b's force gets s + (−F), the
// bits of s − F (IEEE subtraction is the addition of the negation).
[[gnu::target("avx2"), gnu::noinline]] void add_to_sums_avx2(const PairBlock& blk, const std::int32_t* pi,
                                                               const std::int32_t* pj, std::int64_t k0, int m,
                                                               PairSums* sums, RunningSums& run) {
  const auto half = [](PairSums& s, int h) { return reinterpret_cast<double*>(&s) + 4 * h; };
  const __m256d negate_force = _mm256_set_pd(0.0, -0.0, -0.0, -0.0);  // sign flips in lanes 0–2
  std::int32_t run_i = run.i;
  __m256d run0 = _mm256_load_pd(half(run.sums, 0)), run1 = _mm256_load_pd(half(run.sums, 1));
  for (int t0 = 0; t0 < m; t0 += 4) {  // (lanes up to a multiple of 8 exist: padded)
    __m256d lo[4], hi[4];  // (F, n̂×F_s x) and (n̂×F_s y, z, |F_n|, 0) of lanes t0 .. t0 + 3
    {
      const __m256d fx = _mm256_load_pd(blk.fx + t0), fy = _mm256_load_pd(blk.fy + t0);
      const __m256d fz = _mm256_load_pd(blk.fz + t0), tx = _mm256_load_pd(blk.tx + t0);
      const __m256d ty = _mm256_load_pd(blk.ty + t0), tz = _mm256_load_pd(blk.tz + t0);
      const __m256d roll = _mm256_load_pd(blk.roll + t0), zero = _mm256_setzero_pd();
      transpose4({fx, fy, fz, tx}, lo);
      transpose4({ty, tz, roll, zero}, hi);
    }
    const int lanes = std::min(4, m - t0);
    for (int q = 0; q < lanes; ++q) {
      const std::int64_t k = k0 + blk.lane_pair[t0 + q];
      const std::int32_t a = pi[k], b = pj[k];
      if (a != run_i) {
        if (run_i >= 0) {
          _mm256_store_pd(half(sums[run_i], 0), run0);
          _mm256_store_pd(half(sums[run_i], 1), run1);
        }
        run_i = a;
        run0 = _mm256_load_pd(half(sums[a], 0));
        run1 = _mm256_load_pd(half(sums[a], 1));
      }
      PairSums& sb = sums[b];
      _mm256_store_pd(half(sb, 0), _mm256_add_pd(_mm256_load_pd(half(sb, 0)), _mm256_xor_pd(lo[q], negate_force)));
      _mm256_store_pd(half(sb, 1), _mm256_add_pd(_mm256_load_pd(half(sb, 1)), hi[q]));
      run0 = _mm256_add_pd(run0, lo[q]);
      run1 = _mm256_add_pd(run1, hi[q]);
    }
  }
  run.i = run_i;
  _mm256_store_pd(half(run.sums, 0), run0);
  _mm256_store_pd(half(run.sums, 1), run1);
}

// A new check of the close pairs (ClosePairs): those within the force range + margin, found
// by the range test with the margin added to the cut-off; each other pair gets what the laws
// give a pair out of range (history and dashpot coefficient zeroed; `skip` zeroes its output).
template <unsigned F, class Skip>
void check_close_pairs(const BlockConstants& c, const PairState* state, std::int64_t n, PairList& list,
                       ClosePairs& close, bool portable_forms, PairBlock& blk, Skip&& skip) {
  double r_min = std::numeric_limits<double>::infinity();
  close.reference.resize(static_cast<std::size_t>(3 * n));
  for (std::int64_t a = 0; a < n; ++a) {
    r_min = std::min(r_min, state[a].r);
    close.reference[3 * a] = state[a].x, close.reference[3 * a + 1] = state[a].y, close.reference[3 * a + 2] = state[a].z;
  }
  close.margin_m = kCloseMarginRadii * r_min;
  close.list = &list;
  close.identity = list.identity;
  close.pairs.clear();
  const RangeTest test{state, list.i.data(), list.j.data(), list.shift_x.data(), list.shift_y.data(),
                       c.cutoff_gap_m + close.margin_m};
  const bool avx2 = use_avx2(portable_forms);
  const std::int64_t np = static_cast<std::int64_t>(list.size());
  for (std::int64_t k0 = 0; k0 < np; k0 += kBlock) {
    const int len = static_cast<int>(std::min<std::int64_t>(kBlock, np - k0));
    const int m = avx2 ? test.four_at_a_time(blk, k0, len) : test.one_at_a_time(blk, k0, 0, 0, len);
    std::int64_t next = k0;
    for (int t = 0; t <= m; ++t) {
      const std::int64_t k = t < m ? k0 + blk.lane_pair[t] : k0 + len;
      for (; next < k; ++next) {
        list.history[next].setZero();
        if constexpr ((F & kImplicitDashpot) != 0u) list.dashpot_coefficient[next] = 0.0;
        skip(next);
      }
      if (t < m) close.pairs.push_back(static_cast<std::int32_t>(k));
      next = k + 1;
    }
  }
}

template <unsigned F, bool Filter>
void pair_kernel_run(const Laws& laws, const ForceInputs& in, PairList& list, PairResults& results,
                      ForceStats& stats, int threads) {
  const BlockConstants c{laws, in.dt_history, (F & kVanDerWaals) != 0u ? laws.vdw.cutoff_gap_m : 0.0};
  const BlockEvaluator evaluate = block_evaluator<F>(laws);
  const std::int64_t n = static_cast<std::int64_t>(in.particles->size());
  // With the range test first, only the close pairs (ClosePairs), in blocks of kBlock of them.
  ClosePairs& close = results.close;
  const double* reference = Filter ? close_reference(close, list, n) : nullptr;
  const auto pairs = [&] { return static_cast<std::int64_t>(Filter ? close.pairs.size() : list.size()); };
  const auto blocks = [&] { return (pairs() + kBlock - 1) / kBlock; };
  const auto block_length = [&](std::int64_t block) {
    return static_cast<int>(std::min<std::int64_t>(kBlock, pairs() - block * kBlock));
  };
  constexpr Lanes kMode = Filter ? Lanes::listed : Lanes::all;
  // listed: pair indices from the close list, k0 = 0; all: pairs block·kBlock onwards.
  const auto first_pair = [](std::int64_t block) { return kMode == Lanes::listed ? 0 : block * kBlock; };
  const auto listed = [&](std::int64_t block) {
    return kMode == Lanes::listed ? close.pairs.data() + block * kBlock : nullptr;
  };
  results.partner_state.resize(static_cast<std::size_t>(n));
  PairState* packed = results.partner_state.data();
  const PairState* st = packed;
  double max_ov = 0.0;
  std::int64_t contacts = 0;
  if (threads == 1) {
    const double moved_sq = pack_state(in, packed, 0, n, reference, in.portable_forms);
    PairBlock blk;
    if (Filter && !close_pairs_hold(close, list, n, moved_sq)) {
      check_close_pairs<F>(c, st, n, list, close, in.portable_forms, blk, [](std::int64_t) {});
      close.per_pair_zeroed = false;
    }
    // Summed per particle as the pairs go by (PairResults). The totals of the current i stay
    // in registers while its pairs go by (they are consecutive) and are stored when the next
    // i begins; they start from its pairs as j, all earlier in the list (i < j in every pair),
    // so the order of the sum is the CSR order.
    results.sums.assign(static_cast<std::size_t>(n), PairSums{Vec3::Zero(), Vec3::Zero(), 0.0});
    PairSums* sums = results.sums.data();
    const std::int32_t* pi = list.i.data();
    const std::int32_t* pj = list.j.data();
    RunningSums run;
    const bool avx2 = use_avx2(in.portable_forms);
    for (std::int64_t block = 0; block < blocks(); ++block) {
      if (avx2) {
        run_block<F, kMode>(evaluate, c, st, list, blk, first_pair(block), block_length(block), listed(block),
                            in.portable_forms, max_ov, contacts, [](std::int64_t, int) {});
        add_to_sums_avx2(blk, pi, pj, first_pair(block), block_length(block), sums, run);
        continue;
      }
      run_block<F, kMode>(evaluate, c, st, list, blk, first_pair(block), block_length(block), listed(block),
                          in.portable_forms, max_ov, contacts,
                          [&](std::int64_t k, int t) { add_to_sums(blk, pi, pj, k, t, sums, run); });
    }
    if (run.i >= 0) sums[run.i] = run.sums;
  } else {
    results.per_pair.resize(list.size());
    PairOut* out = results.per_pair.data();
    const auto zero = [out](std::int64_t k) { out[k] = PairOut{Vec3::Zero(), Vec3::Zero(), 0.0}; };
    // Each thread's displacement bound, in the calling thread's scratch (no allocation after
    // the first step; the region's threads see it through `moved`, not as their own).
    thread_local std::vector<double> moved_scratch;
    moved_scratch.assign(static_cast<std::size_t>(threads), 0.0);
    double* const moved = moved_scratch.data();
#pragma omp parallel num_threads(threads) reduction(max : max_ov) reduction(+ : contacts)
    {
      // Each thread packs its share of the particles (serial, the other thread waited a
      // twelfth of a step at N = 8192), then all blocks need all of them.
      const auto [lo, hi] = thread_share(n, omp_get_thread_num(), omp_get_num_threads());
      moved[omp_get_thread_num()] = pack_state(in, packed, lo, hi, reference, in.portable_forms);
#pragma omp barrier
      PairBlock blk;
      if constexpr (Filter) {
#pragma omp single
        if (!close.per_pair_zeroed || !close_pairs_hold(close, list, n, *std::max_element(moved, moved + threads))) {
          check_close_pairs<F>(c, st, n, list, close, in.portable_forms, blk, zero);
          close.per_pair_zeroed = true;
        }
      }
#pragma omp for schedule(static)
      for (std::int64_t block = 0; block < blocks(); ++block) {
        run_block<F, kMode>(evaluate, c, st, list, blk, first_pair(block), block_length(block), listed(block), in.portable_forms, max_ov, contacts, [&](std::int64_t k, int t) {
          out[k].force = Vec3(blk.fx[t], blk.fy[t], blk.fz[t]);
          out[k].n_cross_fs = Vec3(blk.tx[t], blk.ty[t], blk.tz[t]);
          out[k].rolling = blk.roll[t];
        });
      }
    }
  }
  stats.max_overlap_fraction = std::max(stats.max_overlap_fraction, max_ov);
  stats.contacts += contacts;
}

// Particles the step wave moves and packs at a time: a few cache lines of each stage's arrays.
constexpr std::int64_t kWaveChunk = 256;

// The step wave (interactions.hpp, WaveStages): pair_kernel_run's one-thread loop, with
// stage 1 and the packing run just ahead of the pairs and the particles finished behind them.
// The close pairs are not checked: the caller knows that they hold (close_pairs_will_hold).
// A particle's sums are complete once the loop has passed it as i: every pair that adds to it
// has an i no larger (i < j), and the list is sorted by i.
template <unsigned F, bool Filter>
void pair_wave_run(const Laws& laws, const ForceInputs& in, PairList& list, PairResults& results, ForceStats& stats,
                   WaveStages& stages) {
  const BlockConstants c{laws, in.dt_history, (F & kVanDerWaals) != 0u ? laws.vdw.cutoff_gap_m : 0.0};
  const BlockEvaluator evaluate = block_evaluator<F>(laws);
  const std::int64_t n = static_cast<std::int64_t>(in.particles->size());
  ClosePairs& close = results.close;
  const double* reference = Filter ? close_reference(close, list, n) : nullptr;
  const std::int64_t pairs = static_cast<std::int64_t>(Filter ? close.pairs.size() : list.size());
  constexpr Lanes kMode = Filter ? Lanes::listed : Lanes::all;
  results.partner_state.resize(static_cast<std::size_t>(n));
  results.sums.resize(static_cast<std::size_t>(n));
  PairState* packed = results.partner_state.data();
  PairSums* sums = results.sums.data();
  const std::int32_t* pi = list.i.data();
  const std::int32_t* pj = list.j.data();
  if (results.wave_list == 0 || results.wave_list != list.identity || results.wave_reach.size() != static_cast<std::size_t>(n)) {
    results.wave_reach.assign(static_cast<std::size_t>(n), 0);
    for (std::size_t k = 0; k < list.size(); ++k)  // (sorted by i: j of i's last pair is its largest)
      results.wave_reach[pi[k]] = std::max(results.wave_reach[pi[k]], pj[k]);
    std::int32_t upto = 0;
    for (std::int64_t a = 0; a < n; ++a) {
      upto = std::max({upto, static_cast<std::int32_t>(a), results.wave_reach[a]});
      results.wave_reach[a] = upto;
    }
    results.wave_list = list.identity;
  }
  const std::int32_t* reach = results.wave_reach.data();
  std::int64_t ready = 0, done = 0;  // [0, ready) moved, packed and zeroed; [0, done) finished
  const auto make_ready = [&](std::int64_t upto) {
    while (ready < upto) {
      const std::int64_t hi = std::min(n, std::max(upto, ready + kWaveChunk));
      stages.drift(ready, hi);
      pack_state(in, packed, ready, hi, reference, in.portable_forms);
      std::fill(sums + ready, sums + hi, PairSums{Vec3::Zero(), Vec3::Zero(), 0.0});
      ready = hi;
    }
  };
  const auto finish_below = [&](std::int64_t upto) {
    if (upto > done) {
      stages.finish(done, upto);
      done = upto;
    }
  };
  double max_ov = 0.0;
  std::int64_t contacts = 0;
  PairBlock blk;
  RunningSums run;
  const bool avx2 = use_avx2(in.portable_forms);
  for (std::int64_t k0 = 0; k0 < pairs; k0 += kBlock) {
    const int len = static_cast<int>(std::min<std::int64_t>(kBlock, pairs - k0));
    const std::int32_t* lst = Filter ? close.pairs.data() + k0 : nullptr;
    const std::int64_t first = Filter ? 0 : k0;
    make_ready(static_cast<std::int64_t>(reach[pi[Filter ? lst[len - 1] : k0 + len - 1]]) + 1);
    if (avx2) {
      run_block<F, kMode>(evaluate, c, packed, list, blk, first, len, lst, in.portable_forms, max_ov, contacts,
                          [](std::int64_t, int) {});
      add_to_sums_avx2(blk, pi, pj, first, len, sums, run);
    } else {
      run_block<F, kMode>(evaluate, c, packed, list, blk, first, len, lst, in.portable_forms, max_ov, contacts,
                          [&](std::int64_t k, int t) { add_to_sums(blk, pi, pj, k, t, sums, run); });
    }
    // (run.i's own totals are still in `run`; a few particles a call would cost more in calls
    // than the finished lines save.)
    if (run.i >= done + kWaveChunk) finish_below(run.i);
  }
  make_ready(n);
  if (run.i >= 0) sums[run.i] = run.sums;
  finish_below(n);
  stats.max_overlap_fraction = std::max(stats.max_overlap_fraction, max_ov);
  stats.contacts += contacts;
}

template <unsigned F>
void pair_wave_impl(const Laws& laws, const ForceInputs& in, PairList& list, PairResults& results, ForceStats& stats,
                    WaveStages& stages) {
  if (in.range_test_first)
    pair_wave_run<F, true>(laws, in, list, results, stats, stages);
  else
    pair_wave_run<F, false>(laws, in, list, results, stats, stages);
}

template <std::size_t... I>
constexpr std::array<PairWave, sizeof...(I)> wave_table(std::index_sequence<I...>) {
  return {&pair_wave_impl<I>...};
}

// The range test first or not: the same results, only the cost differs (ForceInputs).
template <unsigned F>
void pair_kernel_impl(const Laws& laws, const ForceInputs& in, PairList& list, PairResults& results,
                      ForceStats& stats, int threads) {
  if (in.range_test_first)
    pair_kernel_run<F, true>(laws, in, list, results, stats, threads);
  else
    pair_kernel_run<F, false>(laws, in, list, results, stats, threads);
}

template <std::size_t... I>
constexpr std::array<PairKernel, sizeof...(I)> pair_table(std::index_sequence<I...>) {
  return {&pair_kernel_impl<I>...};
}

}  // namespace

PairKernel pair_kernel(unsigned flags) {
  static constexpr auto table = pair_table(std::make_index_sequence<kAllLaws>{});
  return table.at(flags);
}

PairWave pair_wave(unsigned flags) {
  static constexpr auto table = wave_table(std::make_index_sequence<kAllLaws>{});
  return table.at(flags);
}

bool close_pairs_will_hold(const ClosePairs& close, const PairList& list, std::int64_t n, const double lanes[3]) {
  return close_pairs_hold(close, list, n, (lanes[0] + lanes[1]) + lanes[2]);  // summed as pack_state_avx2 sums
}

}  // namespace packsim

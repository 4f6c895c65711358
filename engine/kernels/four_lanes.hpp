// Four doubles (x, y, z, 0) moved and added as one value: Wide4 (one AVX register) or Pair4
// (two SSE2 registers), both stored as a Slot.
//
// Why: a kernel that gathers positions by index spends most of its instructions loading and
// storing coordinates one at a time; as one value a position or a shift is one load. Each
// lane does the IEEE operation the scalar code would, so both forms give the same bits:
//  - Wide4 (GCC's vector extension) in code built for AVX2 (gnu::target("avx2"));
//  - Pair4 elsewhere: without AVX GCC lowers a Wide4 to memory operations, slower than scalar
//    code.
// A kernel picks one per call (__builtin_cpu_supports); lane 3 is padding.
#pragma once
#include <cstring>

namespace packsim {

using Wide4 = double __attribute__((vector_size(32)));
// GCC warns that a Wide4 argument or result would be passed differently with AVX than without:
// every function that takes one is inlined into a kernel built for AVX2, so no call passes one.
// (The pragma holds in the files that include this one: far_kernel.cpp, pair_kernel.cpp.)
#pragma GCC diagnostic ignored "-Wpsabi"

using Lane2 = double __attribute__((vector_size(16)));
struct Pair4 {
  Lane2 xy, zw;
  friend Pair4 operator+(Pair4 a, Pair4 b) { return {a.xy + b.xy, a.zw + b.zw}; }
  friend Pair4 operator-(Pair4 a, Pair4 b) { return {a.xy - b.xy, a.zw - b.zw}; }
  friend Pair4 operator*(Pair4 a, Pair4 b) { return {a.xy * b.xy, a.zw * b.zw}; }
  friend Pair4 operator*(double m, Pair4 b) { return {m * b.xy, m * b.zw}; }
  Pair4& operator+=(Pair4 b) { return *this = *this + b; }
  Pair4& operator-=(Pair4 b) { return *this = *this - b; }
};

using Mask4 = long long __attribute__((vector_size(32)));  // a Wide4 comparison: −1 or 0 per lane

inline double lane(const Wide4& v, int c) { return v[c]; }
inline double lane(const Pair4& v, int c) { return c < 2 ? v.xy[c] : v.zw[c - 2]; }

// The memory form (32-byte aligned: without AVX enabled GCC aligns a Wide4 to 16 bytes only,
// and std::vector ignores an alignment attribute on its element type).
struct alignas(32) Slot {
  double c[4];
};

// The 4×4 transpose, out[c] = (r[0][c], r[1][c], r[2][c], r[3][c]): four rows (x, y, z, w)
// as their columns, or columns back to rows. (An __m256d is a Wide4: the pair kernel's
// intrinsics pass theirs.) Inlined, an output the caller leaves unused costs nothing.
inline void transpose4(const Wide4 (&r)[4], Wide4 (&out)[4]) {
  const Wide4 xz01 = __builtin_shuffle(r[0], r[1], Mask4{0, 4, 2, 6}), yw01 = __builtin_shuffle(r[0], r[1], Mask4{1, 5, 3, 7});
  const Wide4 xz23 = __builtin_shuffle(r[2], r[3], Mask4{0, 4, 2, 6}), yw23 = __builtin_shuffle(r[2], r[3], Mask4{1, 5, 3, 7});
  out[0] = __builtin_shuffle(xz01, xz23, Mask4{0, 1, 4, 5});
  out[1] = __builtin_shuffle(yw01, yw23, Mask4{0, 1, 4, 5});
  out[2] = __builtin_shuffle(xz01, xz23, Mask4{2, 3, 6, 7});
  out[3] = __builtin_shuffle(yw01, yw23, Mask4{2, 3, 6, 7});
}

// Whether any lane of `m` is true: one test of the lanes' sign bits (vmovmskpd). For the
// AVX2 kernels only (built for AVX: it inlines into them); written as m[0] | … | m[3], GCC
// went through the stack.
[[gnu::target("avx"), gnu::always_inline]] inline bool any(Mask4 m) {
  return __builtin_ia32_movmskpd256(reinterpret_cast<Wide4>(m)) != 0;
}

// 1.0 where `m` is true, 0.0 elsewhere.
inline Wide4 one_where(Mask4 m) {
  const Wide4 one = {1.0, 1.0, 1.0, 1.0};
  return reinterpret_cast<Wide4>(m & reinterpret_cast<Mask4>(one));
}

template <class L>
inline L load(const Slot& s);
template <>
inline Wide4 load<Wide4>(const Slot& s) {
  Wide4 v;
  std::memcpy(&v, s.c, sizeof v);
  return v;
}
template <>
inline Pair4 load<Pair4>(const Slot& s) {  // (through memcpy GCC kept Pair4 values in memory)
  return {Lane2{s.c[0], s.c[1]}, Lane2{s.c[2], s.c[3]}};
}
inline void store(Slot& s, const Wide4& v) { std::memcpy(s.c, &v, sizeof v); }
inline void store(Slot& s, const Pair4& v) {
  s.c[0] = v.xy[0], s.c[1] = v.xy[1], s.c[2] = v.zw[0], s.c[3] = v.zw[1];
}

}  // namespace packsim

// Verlet pair lists built from a cell list, periodic in x and y, with per-pair contact history.
//
// Pairs whose minimum-image centre distance is below the reach
//   reach = 2R + vdW cut-off + skin
// (unequal sizes: below their own R_i + R_j + vdW cut-off + skin, the cells sized from the
// largest sphere's reach) are listed, in two parts decided at the build:
//  - near pairs, distance < R_i + R_j + skin: the pairs that may touch before the next build.
//    Listed once (i < j), sorted by (i, j), with the contact history and the per-pair outputs
//    of the pair kernel; every law acts on them.
//  - far pairs, the rest: they cannot touch before the next build (below), so only van der
//    Waals acts on them. Listed per particle in both directions (a full list in CSR form): each
//    particle sums its own far attraction in list order, with no per-pair store and the same
//    bits for any thread count. At 1 µm they are ~90 % of the listed pairs (cut-off 1.7 d).
// The list is rebuilt when some particle has moved more than skin/2 since the build: two
// particles then approach each other by less than `skin`, so a pair beyond the reach cannot
// enter the force range unlisted, and a far pair cannot reach contact. Each pair stores the
// periodic shift that turns x_i − x_j into the minimum image at build time; positions are
// wrapped into [0, L) only at a build, so the shift stays valid until the next one. Contact
// history (the tangential displacement ξ_s) lives with the near pair and is carried to the new
// list by (i, j) key (contact_history.hpp): rebuilds and wraps keep it.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/particles.hpp"

namespace packsim {

struct PairList {
  std::vector<std::int32_t> i, j;        // i < j, lexicographically sorted
  std::vector<double> shift_x, shift_y;  // add to (x_i − x_j): minimum image, m
  std::vector<Vec3> history;             // ξ_s of the pair, m (zero when not in contact)

  // Per-particle index (CSR): the pairs of particle p are entry[start[p] .. start[p+1]),
  // in increasing pair order (an entry is the pair index k). Pairs with p == j (i < p) come
  // first, up to middle[p]; from there on p == i.
  std::vector<std::int32_t> start, middle, entry;

  // Implicit dashpot (integrator.scheme: implicit_dashpot) only, written by the pair kernel:
  // c of each touching pair (0 otherwise) and its n̂, at x(t+dt).
  std::vector<double> dashpot_coefficient;
  std::vector<Vec3> contact_normal;

  // Far pairs (van der Waals only): particle p's are far_j[far_start[p] .. far_start[p+1]),
  // sorted by index. The shift to add to (x_p − x_j) is one of −L, 0, L per axis, so it is
  // kept as a one-byte image code (far_shift_table() decodes it): at 1 µm the far list is ~45
  // entries a particle and most of what a step reads, and two doubles made it 4 times larger.
  std::vector<std::int32_t> far_start, far_j;
  std::vector<std::int32_t> far_middle;  // p's first entry with j > p (a one-thread step starts there)
  std::vector<std::uint8_t> far_image;  // (k_x + 1) + 3 (k_y + 1), shift = −k L, k = round(r/L)
  double box_m = 0.0;                   // L, m (the far shifts' unit)

  std::vector<Vec3> reference_position;  // positions at the build (displacement check)
  double reach_m = 0.0;
  std::int64_t builds = 0;
  // Unique to each build (rebuild_pair_list) and each restored list in this process, kept by
  // copies; 0 for a list made by hand. What a cache of a list's pairs checks it against
  // (builds alone repeats: a restored list has the count of the run it came from).
  std::uint64_t identity = 0;

  // The shifts of a code, m: the −L round(r/L) the build computed, with a zero stored as +0;
  // r + (+0) has the bits of r + (−0) for every r but r = −0, for which the build's zero was
  // +0 too: the same sums to the bit. A table of the nine (x, y) pairs: the kernel decodes an entry
  // with one indexed load, no arithmetic.
  struct FarShift {
    double x, y;
  };
  std::array<FarShift, 9> far_shift_table() const {
    std::array<FarShift, 9> t{};
    const double s[3] = {box_m, 0.0, -box_m};
    for (int c = 0; c < 9; ++c) t[c] = {s[c % 3], s[c / 3]};
    return t;
  }
  static std::uint8_t far_image_code(int kx, int ky) { return static_cast<std::uint8_t>((kx + 1) + 3 * (ky + 1)); }

  // far_middle from far_start and far_j (each row sorted, without p itself).
  void index_far_rows() {
    const std::size_t n = far_start.empty() ? 0 : far_start.size() - 1;
    far_middle.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      std::int32_t q = far_start[p];
      while (q < far_start[p + 1] && far_j[q] < static_cast<std::int32_t>(p)) ++q;
      far_middle[p] = q;
    }
  }

  std::size_t size() const { return i.size(); }            // near pairs
  std::size_t far_size() const { return far_j.size() / 2; }  // far pairs (each listed twice)
};

// Wraps x, y into [0, L) (counting images), rebuilds `list` for the current positions and
// carries the history of pairs that are in both the old and the new near list.
// Throws InstabilityError (stability.hpp) if a position is not finite.
// Far pairs are listed only if `list_far` (the scene has particle van der Waals: otherwise
// they carry no force, and a build looks at each pair from one end only).
// A fresh PairList::identity (thread-safe).
std::uint64_t next_list_identity();

void rebuild_pair_list(PairList& list, Particles& particles, double box_length_m, double reach_m,
                       double skin_m, bool list_far);

}  // namespace packsim

// Synthetic packings, in units of d (radius 0.5): crystals for tests and fixtures, random
// packings for the benchmark and for checks when no engine packing is at hand.
#pragma once
#include <cstdint>

#include "packstat/packing.hpp"

namespace packstat {

// FCC with cubic cell a = √2 d (touching spheres), nx × ny × nz cells, box nx·a × ny·a, the
// (001) layers at z = 0.5 + k a/2. `shift` (x, y) moves the whole lattice laterally (wrapped)
// so that particles straddle the periodic boundary.
Packing fcc_lattice(int nx, int ny, int nz, double shift_x = 0.0, double shift_y = 0.0);

// Simple cubic, spacing d, nx × ny × nz, layers at z = 0.5 + k.
Packing simple_cubic_lattice(int nx, int ny, int nz, double shift_x = 0.0, double shift_y = 0.0);

// About n spheres on an FCC lattice dilated to the given porosity (0.26 < ε), each displaced
// uniformly by up to the amount that keeps all spheres apart; a near-cubic box, periodic in
// x and y, resting on the floor.
Packing jittered_lattice(std::size_t n, double porosity, std::uint64_t seed);

// Ballistic deposition with sticking at first contact (Vold): spheres dropped one by one at
// random (x, y) fall straight down and stop at the first sphere or the floor they touch. A
// random loose adhesive-like packing (porosity about 0.85, mean coordination about 2).
Packing ballistic_deposition(std::size_t n, double lx, double ly, std::uint64_t seed);

}  // namespace packstat

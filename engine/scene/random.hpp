// Portable uniform random numbers from std::mt19937_64 (whose output the standard fixes).
//
// std::uniform_real_distribution may differ between standard libraries; this conversion
// does not: the top 53 bits of one 64-bit draw, scaled by 2^-53, give a double in [0, 1).
#pragma once
#include <random>

namespace packsim {

inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace packsim

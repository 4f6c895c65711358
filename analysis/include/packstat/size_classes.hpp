// Particle sizes of a packing: the size classes whose coordination numbers are reported apart
// (size_classes.csv), and the size distribution of the packing, of the sample and, where the
// file says, of the scene that made it (size_distribution.csv).
//
// Classes: a packing of at most kMaxDiscreteClasses distinct diameters (monosized, a binary or
// any discrete mixture) has one class per diameter; any other (a lognormal) has
// kQuantileClasses classes of equal numbers by rank of diameter over the whole packing
// (quintiles by number), so that each class's N̄ has the same count behind it.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "packstat/packing.hpp"

namespace packstat {

inline constexpr std::size_t kMaxDiscreteClasses = 8;
inline constexpr std::size_t kQuantileClasses = 5;

struct SizeClass {
  double diameter_lo = 0.0, diameter_hi = 0.0;  // smallest and largest diameter in it (packing's units)
  double diameter_mean = 0.0;                   // number mean over the packing's members
  std::size_t n_packing = 0, n_sample = 0;
  double coordination_mean = 0.0;  // over the sample's members (NaN if none)
};

// The classes of `p` and each particle's class (class_of, size N); the coordination means from
// per-particle counts over the reference particles `sample`.
std::vector<SizeClass> size_classes(const Packing& p, const std::vector<int>& sample,
                                    const std::vector<int>& coordination, std::vector<int>* class_of = nullptr);

// Summary of a set of diameters: quantiles by number (nearest rank: the smallest D with at
// least a fraction q of the set at or below it), moments and geometric standard deviation.
struct SizeStats {
  std::string population;  // packing | sample | scene
  std::size_t n = 0;       // 0 for the scene (a distribution)
  double d_min = 0.0, d10 = 0.0, d50 = 0.0, d90 = 0.0, d_max = 0.0;
  double number_mean = 0.0, sauter_mean = 0.0;  // ⟨D⟩, ⟨D³⟩/⟨D²⟩
  double geometric_std = 1.0;                   // exp(std of ln D)
};
SizeStats size_stats(const std::string& population, std::vector<double> diameters);

}  // namespace packstat

// The packing every measure reads: sphere centres and radii in a box periodic in x and y with a
// flat floor at z = 0 and an open top, plus (from the engine's HDF5 file only) the per-particle
// force sums of docs/model.md "Force ratios, Eqs. 11 and 12" / docs/interfaces.md §2.
//
// The measures take a packing in units of the mean diameter d (see in_diameter_units): all
// their lengths, cut-offs and bin widths are then in d, as the paper's are.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace packstat {

using Vec3 = Eigen::Vector3d;

// Per-particle force magnitudes, all in the same force unit (N in the HDF5 file).
struct ForceSums {
  std::vector<double> weight;       // m_i g
  std::vector<double> vdw_net;      // |Σ_j F_v,ij|       (floor included as a j)
  std::vector<double> vdw_sum;      // Σ_j |F_v,ij|
  std::vector<double> contact_net;  // |Σ_j (F_n + F_s)_ij|
  std::vector<double> contact_sum;  // Σ_j |F_n + F_s|_ij
};

struct Packing {
  std::vector<Vec3> position;  // centres; x in [0, lx), y in [0, ly) after wrap_lateral; floor z = 0
  std::vector<double> radius;
  double lx = 0.0;  // periodic box lengths, same unit as position
  double ly = 0.0;
  std::optional<ForceSums> forces;
  // Metres per length unit of `position` (1 for the engine's file, 1/d after in_diameter_units
  // of it); NaN when unknown (a text packing in "any consistent unit").
  double length_unit_m = std::numeric_limits<double>::quiet_NaN();
  // The scene's size distribution as packsim wrote it (/scene@size_distribution, YAML; empty
  // when the file has none): what the packing was drawn from (size_classes.hpp).
  std::string size_distribution_yaml;

  std::size_t size() const { return position.size(); }
};

// Mean diameter 2<r>.
double mean_diameter(const Packing& p);

// A copy with every length divided by the mean diameter (forces are untouched: only ratios of
// them are used). `length_unit_m` becomes metres per d.
Packing in_diameter_units(const Packing& p);

// Wrap x and y into [0, L).
void wrap_lateral(Packing& p);

// Throws InputError naming `source` and the culprit: no particles, sizes that disagree,
// non-finite or non-positive values, a non-positive box, a centre below the floor.
void validate(const Packing& p, const std::string& source);

}  // namespace packstat

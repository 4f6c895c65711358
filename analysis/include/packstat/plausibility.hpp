// Is a packing one packstat can measure? Checks run after reading and before any measure, so
// that nonsense input (a box narrower than a sphere, duplicated spheres, positions and radii
// in different units) is refused with its cause instead of giving impossible numbers or
// exhausting the machine.
#pragma once
#include <string>

#include "packstat/packing.hpp"

namespace packstat {

// Spheres may overlap by at most this fraction of the smaller radius (DEM contacts overlap by
// far less; a duplicated sphere overlaps by 2).
constexpr double kMaxOverlapFraction = 0.5;
// The neighbour grid has about (L_x / d)(L_y / d)(bed height / d) cells, a packing about one
// sphere a cell (a ballistic deposit, porosity 0.85, 0.3). Beyond this many cells a sphere (or
// kMinGridCells, whichever is more) the input is taken to be in inconsistent units: the work
// and memory grow with the cells (positions in µm read as m: minutes and gigabytes).
constexpr double kMaxGridCellsPerSphere = 1000.0;
constexpr double kMinGridCells = 1e6;

// Where the box lengths come from, for the messages (e.g. "attribute /box@length_x").
struct BoxNames {
  std::string x = "box length x", y = "box length y";
};

// Throws InputError naming `source` and what is wrong: a box side below one mean diameter,
// a neighbour grid beyond its limit (naming the box side or the bed height at fault),
// or two spheres overlapping by more than kMaxOverlapFraction of the smaller radius.
// `p` is as read (after validate and wrap_lateral).
void check_plausible(const Packing& p, const std::string& source, const BoxNames& names);

// Throws InputError unless 0 <= porosity < 1 (a porosity outside is the sign of a packing
// that is not one: overlapping spheres, a box that is too small).
void check_porosity(double porosity, const std::string& source);

}  // namespace packstat

// Reading packings: the engine's HDF5 file (docs/interfaces.md §2) and the plain-text packing
// (§3). Every failure is an InputError that names the file and the culprit (dataset path,
// attribute, line number).
#pragma once
#include <string>

#include "packstat/packing.hpp"

namespace packstat {

// The HDF5 packing: /particles/position (N,3), /particles/radius (N), /box attributes
// length_x, length_y (required), floor_z (default 0), periodic_x/periodic_y (must be 1 if
// present); with read_forces also /particles/weight and the four force datasets (N).
// z is returned relative to the floor; x, y wrapped into [0, L). Length unit: m.
// A sealed file whose seal fails is refused; one changed through HDF5 after packsim wrote it
// (an attribute added with h5py, its datasets' data as written: file_integrity.hpp's
// ModifiedError) is refused too unless `accept_modified` (packstat --accept-modified).
Packing read_hdf5_packing(const std::string& path, bool read_forces = true, bool accept_modified = false);

// "box LX LY" then one "x y z r" line a particle; '#' starts a comment. Unit unknown.
Packing read_text_packing(const std::string& path);

// By extension: .h5/.hdf5 → HDF5, anything else → text (a file whose first bytes are the
// HDF5 signature is read as HDF5 whatever its name).
Packing read_packing(const std::string& path, bool read_forces = true, bool accept_modified = false);

// Writes the plain-text format (with the given comment lines, each prefixed by '#').
void write_text_packing(const Packing& p, const std::string& path, const std::string& comment);

}  // namespace packstat

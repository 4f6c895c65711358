// Sealed HDF5 files: a checksum over every byte of the file, checked before HDF5 parses it.
//
// packsim writes its packing files and checkpoints as [integrity header][HDF5 file]: the
// header is an HDF5 user block (512·2^k bytes, so any HDF5 reader opens the file as usual)
// holding ASCII lines
//   finepack-integrity 2             (1: an older checksum, still read; file_integrity.cpp)
//   userblock <bytes>
//   image <bytes> <checksum>         the HDF5 part (everything after the header)
//   dataset <offset> <bytes> <checksum> <name>   the raw data of each non-empty dataset
//   header <checksum>                the lines above
// and NUL padding. A damaged byte anywhere (header, padding, HDF5 metadata, attributes, data)
// or a truncated or extended file fails the check; the dataset lines name the dataset whose
// data is damaged. HDF5's own parser is never given a damaged file: it can crash or hang
// on one (fuzz/known_upstream).
#pragma once
#include <hdf5.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace finepack {

class IntegrityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The seal no longer matches, but the header is intact, the file is longer than written
// with its HDF5 part changed (not only bytes appended), and the data of every dataset packsim
// wrote is where it was and as it was: the file was changed through HDF5 after it was
// written (an attribute or object added, as h5py does when a user annotates a packing).
class ModifiedError : public IntegrityError {
 public:
  using IntegrityError::IntegrityError;
};

// The sealed bytes of an HDF5 file built in memory by `fill` (which creates groups, datasets
// and attributes in the file it is given; it must not close the file). Throws
// std::runtime_error if HDF5 fails.
std::vector<char> sealed_hdf5(const std::function<void(hid_t file)>& fill);

// The most datasets whose lines fit the largest integrity header (1 MiB) when no dataset's
// full name is longer than `longest_name` characters: sealed_hdf5 fails beyond it, so a
// writer checks its count before the work that would fill the file.
std::size_t max_sealed_datasets(std::size_t longest_name);

enum class Seal { sealed, unsealed };

// Checks `path` before it is opened with HDF5. Returns Seal::sealed if the header and every
// checksum agree, Seal::unsealed if the file does not begin with the header's first line
// (nor with something within 4 bytes of it): a plain HDF5 file, or not HDF5 at all. Throws IntegrityError with a message naming the damaged part ("the data of dataset
// /particles/mass", "the integrity header", "the HDF5 metadata or attributes, ...", or
// "truncated or extended"); callers add the file's name and "damaged". A file changed through
// HDF5 with its datasets' data intact throws ModifiedError instead ("changed after packsim
// wrote it ..."), which a caller may accept knowingly (packstat --accept-modified).
Seal verify_sealed(const std::string& path);

// "" if `path` (followed through symbolic links) is a regular file, else what it is ("is a
// folder", "is a character device", "does not exist", ...): the readers refuse anything but
// a regular file before they open it (a device such as /dev/zero never ends, a FIFO blocks).
std::string not_a_regular_file(const std::string& path);

// Rewrites the header of a sealed file after it was changed through HDF5 (tests that edit a
// file on purpose use it to reach the checks behind the seal). Throws std::runtime_error.
void reseal_file(const std::string& path);

}  // namespace finepack

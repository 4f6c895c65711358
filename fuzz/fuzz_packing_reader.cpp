// libFuzzer target: the bytes as a packing file, through packstat's readers.
//
// The readers take a path (HDF5 reads files), so each input is written to a per-process
// temporary file and read three ways: as a text packing, as an HDF5 packing with and without
// the force datasets, and through read_packing (dispatch by signature). The contract under test
// (analysis/README.md, "Exit status"): every bad input ends as a packstat::InputError; any other
// exception, a crash, a hang, a leak (ASan/LSan) or an open HDF5 identifier left behind is a
// finding. A packing that is accepted must satisfy what the measures assume of it (checked
// below), so a reader that lets a bad value through is a finding too.
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "packstat/errors.hpp"
#include "packstat/io.hpp"

namespace {

std::string temp_path(const char* ext) {
  // /dev/shm when there is one: no disk traffic per input.
  const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return std::string(dir) + "/fuzz_packing_reader." + std::to_string(getpid()) + ext;
}

void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_packing_reader: %s\n", what);
  std::abort();
}

// What every measure relies on (packing.hpp): N > 0, sizes agree, finite positions with x, y in
// [0, L) and z >= 0, radii > 0, a positive finite box, force sums finite and >= 0 (weight > 0).
void check_accepted(const packstat::Packing& p) {
  const std::size_t n = p.size();
  if (n == 0 || p.radius.size() != n) finding("accepted a packing with no or mismatched particles");
  if (!(std::isfinite(p.lx) && p.lx > 0 && std::isfinite(p.ly) && p.ly > 0))
    finding("accepted a bad box");
  for (std::size_t i = 0; i < n; ++i) {
    const auto& x = p.position[i];
    if (!x.allFinite()) finding("accepted a non-finite position");
    if (!(x.x() >= 0 && x.x() < p.lx && x.y() >= 0 && x.y() < p.ly))
      finding("accepted a position outside [0, L) after wrapping");
    if (!(x.z() >= 0)) finding("accepted a centre below the floor");
    if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0)) finding("accepted a bad radius");
  }
  if (p.forces) {
    const auto& f = *p.forces;
    for (const auto* v : {&f.weight, &f.vdw_net, &f.vdw_sum, &f.contact_net, &f.contact_sum}) {
      if (v->size() != n) finding("accepted force sums of the wrong length");
      for (double x : *v)
        if (!(std::isfinite(x) && x >= 0)) finding("accepted a bad force sum");
    }
    for (double w : f.weight)
      if (!(w > 0)) finding("accepted a zero weight");
  }
}

template <class Read>
void expect_value_or_input_error(Read read) {
  try {
    check_accepted(read());
  } catch (const packstat::InputError&) {
    // the documented outcome of bad input
  }
  // Anything else escapes to libFuzzer as an uncaught exception: a finding.
  if (H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) != 0) finding("an HDF5 identifier was left open");
}

}  // namespace

// libhdf5 allocates its per-thread error stack lazily, on the first error, and keeps it where
// LeakSanitizer cannot see it (thread-specific data): libFuzzer's per-input leak check would
// report that as a leak of the first input that makes HDF5 fail. So fail once here, first.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5open();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5Fis_hdf5("/nonexistent/fuzz_packing_reader");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string txt = temp_path(".txt"), h5 = temp_path(".h5");
  write_file(txt, data, size);
  write_file(h5, data, size);
  expect_value_or_input_error([&] { return packstat::read_text_packing(txt); });
  expect_value_or_input_error([&] { return packstat::read_hdf5_packing(h5, true); });
  expect_value_or_input_error([&] { return packstat::read_hdf5_packing(h5, false); });
  expect_value_or_input_error([&] { return packstat::read_packing(txt, true); });
  return 0;
}

// HDF5 writing helpers shared by the packing file and the checkpoint: datasets, scalar
// attributes and groups, every HDF5 failure turned into an exception naming the object.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "forces/contact_geometry.hpp"

namespace packsim {
struct TimeseriesSample;
}

namespace packsim::h5 {

// `id` if it is valid, else throws "HDF5: cannot create <what>".
hid_t created(hid_t id, const std::string& what);
// Throws "HDF5: cannot write <what>" if `status` is an error.
void written(herr_t status, const std::string& what);

// A dataset of `rows` (× `cols` if cols > 0) elements of `type` from `data`.
void write_dataset(hid_t parent, const char* name, hid_t type, const void* data, hsize_t rows,
                   hsize_t cols = 0);
void write_dataset(hid_t parent, const char* name, const std::vector<Vec3>& v);  // (N, 3)
void write_dataset(hid_t parent, const char* name, const std::vector<double>& v);
void write_dataset(hid_t parent, const char* name, const std::vector<std::int32_t>& v);

// Scalar attributes (strings as variable-length UTF-8).
void write_attr(hid_t obj, const char* name, hid_t type, const void* value);
void write_attr(hid_t obj, const char* name, double v);
void write_attr(hid_t obj, const char* name, std::int64_t v);
void write_attr(hid_t obj, const char* name, const std::string& v);

// Group `timeseries` under parent: time, kinetic_energy, max_speed (T), contacts (T, i64).
void write_timeseries(hid_t parent, const std::vector<TimeseriesSample>& samples);

// A new group; the caller closes it.
hid_t create_group(hid_t parent, const char* name);

}  // namespace packsim::h5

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

// Units: a dataset given a `unit` carries it as a string attribute `unit` (UDUNITS spelling,
// "1" for a count or a ratio, as H5MD and CF do); a numeric attribute given one carries it as
// a sibling string attribute `<name>_unit`, since HDF5 attributes have no attributes.

// A dataset of `rows` (× `cols` if cols > 0) elements of `type` from `data`.
void write_dataset(hid_t parent, const char* name, hid_t type, const void* data, hsize_t rows,
                   hsize_t cols = 0, const char* unit = nullptr);
void write_dataset(hid_t parent, const char* name, const std::vector<Vec3>& v, const char* unit = nullptr);  // (N, 3)
void write_dataset(hid_t parent, const char* name, const std::vector<double>& v, const char* unit = nullptr);
void write_dataset(hid_t parent, const char* name, const std::vector<std::int32_t>& v, const char* unit = nullptr);

// Scalar attributes (strings as variable-length UTF-8).
void write_attr(hid_t obj, const char* name, hid_t type, const void* value);
void write_attr(hid_t obj, const char* name, double v, const char* unit = nullptr);
void write_attr(hid_t obj, const char* name, std::int64_t v, const char* unit = nullptr);
void write_attr(hid_t obj, const char* name, const std::string& v);

// Group `timeseries` under parent: time, kinetic_energy, max_speed (T), contacts (T, i64),
// each with its unit.
void write_timeseries(hid_t parent, const std::vector<TimeseriesSample>& samples);

// A new group; the caller closes it.
hid_t create_group(hid_t parent, const char* name);

}  // namespace packsim::h5

// HDF5 writing helpers (see hdf5_write.hpp). Handles are closed on every path, errors too.
#include "io/hdf5_write.hpp"

#include <stdexcept>

#include "run/simulation.hpp"

namespace packsim::h5 {

hid_t created(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot create " + what);
  return id;
}

void written(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot write " + what);
}

void write_dataset(hid_t parent, const char* name, hid_t type, const void* data, hsize_t rows,
                   hsize_t cols, const char* unit) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = created(H5Screate_simple(cols ? 2 : 1, dims, nullptr), name);
  const hid_t set = H5Dcreate2(parent, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) {
    H5Sclose(space);
    created(set, name);
  }
  const herr_t st = rows > 0 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  try {
    if (unit != nullptr && st >= 0) write_attr(set, "unit", std::string(unit));
  } catch (...) {
    H5Dclose(set);
    H5Sclose(space);
    throw;
  }
  H5Dclose(set);
  H5Sclose(space);
  written(st, name);
}

void write_dataset(hid_t parent, const char* name, const std::vector<Vec3>& v, const char* unit) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
  write_dataset(parent, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 3, unit);
}
void write_dataset(hid_t parent, const char* name, const std::vector<double>& v, const char* unit) {
  write_dataset(parent, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 0, unit);
}
void write_dataset(hid_t parent, const char* name, const std::vector<std::int32_t>& v, const char* unit) {
  write_dataset(parent, name, H5T_NATIVE_INT32, v.data(), v.size(), 0, unit);
}

void write_attr(hid_t obj, const char* name, hid_t type, const void* value) {
  const hid_t space = created(H5Screate(H5S_SCALAR), name);
  const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = a >= 0 ? H5Awrite(a, type, value) : -1;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  written(st, name);
}
namespace {
void write_unit_attr(hid_t obj, const char* name, const char* unit) {
  if (unit != nullptr) write_attr(obj, (std::string(name) + "_unit").c_str(), std::string(unit));
}
}  // namespace

void write_attr(hid_t obj, const char* name, double v, const char* unit) {
  write_attr(obj, name, H5T_NATIVE_DOUBLE, &v);
  write_unit_attr(obj, name, unit);
}
void write_attr(hid_t obj, const char* name, std::int64_t v, const char* unit) {
  write_attr(obj, name, H5T_NATIVE_INT64, &v);
  write_unit_attr(obj, name, unit);
}
void write_attr(hid_t obj, const char* name, const std::string& v) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const char* p = v.c_str();
  try {
    write_attr(obj, name, type, &p);
  } catch (...) {
    H5Tclose(type);
    throw;
  }
  H5Tclose(type);
}

hid_t create_group(hid_t parent, const char* name) {
  return created(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name);
}

void write_timeseries(hid_t parent, const std::vector<TimeseriesSample>& ts) {
  std::vector<double> t(ts.size()), ke(ts.size()), vmax(ts.size());
  std::vector<std::int64_t> nc(ts.size());
  for (std::size_t k = 0; k < ts.size(); ++k) {
    t[k] = ts[k].time_s;
    ke[k] = ts[k].kinetic_energy_j;
    vmax[k] = ts[k].max_speed_m_s;
    nc[k] = ts[k].contacts;
  }
  const hid_t g = create_group(parent, "timeseries");
  try {
    write_dataset(g, "time", t, "s");
    write_dataset(g, "kinetic_energy", ke, "J");
    write_dataset(g, "max_speed", vmax, "m/s");
    write_dataset(g, "contacts", H5T_NATIVE_INT64, nc.data(), nc.size(), 0, "1");
  } catch (...) {
    H5Gclose(g);
    throw;
  }
  H5Gclose(g);
}

}  // namespace packsim::h5

// Test helper: writes a packing file with the layout of docs/interfaces.md §2 (the parts
// packstat reads), optionally broken in one named way.
#pragma once
#include <hdf5.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "packstat/packing.hpp"

namespace testh5 {

struct Spec {
  std::vector<packstat::Vec3> position;  // m
  std::vector<double> radius, weight, vdw_net, vdw_sum, contact_net, contact_sum;
  double lx = 0, ly = 0;
  std::set<std::string> omit;  // dataset paths (or "/box@length_x") to leave out
  int position_columns = 3;    // 2: a wrong shape
  std::string format = "finepack-packing";
};

inline void write_1d(hid_t g, const char* name, const std::vector<double>& v) {
  hsize_t dims[1] = {v.size()};
  hid_t sp = H5Screate_simple(1, dims, nullptr);
  hid_t ds = H5Dcreate2(g, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(ds);
  H5Sclose(sp);
}

inline void attr_double(hid_t obj, const char* name, double v) {
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  H5Sclose(sp);
}

inline void attr_int(hid_t obj, const char* name, long long v) {
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, H5T_STD_I64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_LLONG, &v);
  H5Aclose(a);
  H5Sclose(sp);
}

inline void attr_string(hid_t obj, const char* name, const std::string& s) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);  // as packsim writes it
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  const char* c = s.c_str();
  H5Awrite(a, t, &c);
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}

inline void write(const std::string& path, const Spec& s) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  attr_string(f, "format", s.format);
  attr_int(f, "format_version", 1);
  hid_t g = H5Gcreate2(f, "/particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  auto want = [&](const std::string& p) { return s.omit.count(p) == 0; };
  if (want("/particles/position")) {
    const int c = s.position_columns;
    std::vector<double> flat;
    for (const auto& x : s.position)
      for (int k = 0; k < c; ++k) flat.push_back(x[k]);
    hsize_t dims[2] = {s.position.size(), static_cast<hsize_t>(c)};
    hid_t sp = H5Screate_simple(2, dims, nullptr);
    hid_t ds = H5Dcreate2(g, "position", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data());
    H5Dclose(ds);
    H5Sclose(sp);
  }
  const std::pair<const char*, const std::vector<double>*> sets[] = {
      {"radius", &s.radius},           {"weight", &s.weight},
      {"vdw_force_net", &s.vdw_net},   {"vdw_force_sum", &s.vdw_sum},
      {"contact_force_net", &s.contact_net}, {"contact_force_sum", &s.contact_sum}};
  for (const auto& [name, v] : sets)
    if (want(std::string("/particles/") + name)) write_1d(g, name, *v);
  H5Gclose(g);
  hid_t b = H5Gcreate2(f, "/box", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (want("/box@length_x")) attr_double(b, "length_x", s.lx);
  if (want("/box@length_y")) attr_double(b, "length_y", s.ly);
  attr_double(b, "floor_z", 0.0);
  attr_int(b, "periodic_x", 1);
  attr_int(b, "periodic_y", 1);
  H5Gclose(b);
  H5Fclose(f);
}

}  // namespace testh5

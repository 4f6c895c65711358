// A part's checkpoint state in an HDF5 group: the typed reader of a group's datasets and
// attributes (Reader: each failure names the dataset; read_checkpoint adds the file's name),
// the writing helpers (hdf5_write.hpp), and the state functions of the parts that are plain
// data, each in its part's *_state.cpp (Simulation's own members: simulation_state.cpp). The layout is checkpoint.cpp's.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "integrate/dashpot_implicit.hpp"
#include "io/hdf5_write.hpp"
#include "neighbour/neighbour_list.hpp"
#include "core/particles.hpp"

namespace packsim {
namespace state {


using h5::write_attr;
using h5::write_dataset;

// A refusal naming what is wrong (read_checkpoint adds the file's name).
[[noreturn]] inline void fail(const std::string& what) { throw std::runtime_error(what); }

// A group handle closed on scope exit.
struct Group {
  hid_t id;
  Group(hid_t parent, const char* name, bool create)
      : id(create ? H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)
                  : H5Gopen2(parent, name, H5P_DEFAULT)) {
    if (id < 0) throw std::runtime_error(std::string(create ? "cannot create " : "no group ") + name);
  }
  ~Group() { H5Gclose(id); }
  Group(const Group&) = delete;
  Group& operator=(const Group&) = delete;
};

template <class T>
T get_attr(hid_t obj, const std::string& where, const char* name, hid_t type) {
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("no attribute " + where + "@" + name);
  T v{};
  const hid_t space = H5Aget_space(a);
  const bool scalar = space >= 0 && H5Sget_simple_extent_npoints(space) == 1;
  if (space >= 0) H5Sclose(space);
  const herr_t st = scalar ? H5Aread(a, type, &v) : -1;
  H5Aclose(a);
  if (st < 0) throw std::runtime_error("cannot read attribute " + where + "@" + name);
  return v;
}
inline double attr_double(hid_t o, const std::string& w, const char* n) { return get_attr<double>(o, w, n, H5T_NATIVE_DOUBLE); }
inline std::int64_t attr_int(hid_t o, const std::string& w, const char* n) {
  return get_attr<std::int64_t>(o, w, n, H5T_NATIVE_INT64);
}
inline std::string attr_string(hid_t obj, const std::string& where, const char* name) {
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("no attribute " + where + "@" + name);
  const hid_t type = H5Aget_type(a);
  const bool ok = type >= 0 && H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0;
  char* value = nullptr;
  herr_t st = -1;
  if (ok) {
    const hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, H5T_VARIABLE);
    H5Tset_cset(mem, H5T_CSET_UTF8);
    st = H5Aread(a, mem, &value);
    H5Tclose(mem);
  }
  if (type >= 0) H5Tclose(type);
  H5Aclose(a);
  if (st < 0) throw std::runtime_error("cannot read attribute " + where + "@" + name + " as text");
  std::string s = value ? value : "";
  H5free_memory(value);
  return s;
}

// How an element type is read: its HDF5 memory type and the columns of one row (0: a 1-D
// dataset; Vec3: rows x 3 doubles).
template <class T>
struct Element;
template <>
struct Element<double> {
  using Raw = double;
  static hid_t type() { return H5T_NATIVE_DOUBLE; }
  static constexpr hsize_t cols = 0;
};
template <>
struct Element<std::int32_t> {
  using Raw = std::int32_t;
  static hid_t type() { return H5T_NATIVE_INT32; }
  static constexpr hsize_t cols = 0;
};
template <>
struct Element<std::int64_t> {
  using Raw = std::int64_t;
  static hid_t type() { return H5T_NATIVE_INT64; }
  static constexpr hsize_t cols = 0;
};
template <>
struct Element<Vec3> {
  using Raw = double;
  static hid_t type() { return H5T_NATIVE_DOUBLE; }
  static constexpr hsize_t cols = 3;
};

// The datasets of one group of a checkpoint, read by name and element type, each checked for
// its shape; every refusal names the dataset ("/pairs/start"; read_checkpoint adds the file's
// name) and what is wrong with it. `where` is the group's path ("" for the file's root).
class Reader {
 public:
  Reader(hid_t group, std::string where) : group_(group), where_(std::move(where)) {}

  hid_t id() const { return group_; }
  std::string path(const char* name) const { return where_ + "/" + name; }

  // The length of a 1-D dataset (the first dimension of a 2-D one): a list's own size.
  hsize_t rows(const char* name) const {
    const hid_t set = open(name);
    hsize_t dims[2] = {0, 0};
    const int rank = extent(set, dims);
    H5Dclose(set);
    if (rank < 1) fail("dataset " + path(name) + " has the wrong shape");
    return dims[0];
  }

  // Exactly `rows` elements of T (a Vec3: rows x 3).
  template <class T>
  std::vector<T> read(const char* name, hsize_t rows) const {
    constexpr hsize_t cols = Element<T>::cols;
    const hid_t set = open(name);
    hsize_t dims[2] = {0, 0};
    const int rank = extent(set, dims);
    if (rank != (cols ? 2 : 1) || dims[0] != rows || (cols && dims[1] != cols)) {
      H5Dclose(set);
      fail("dataset " + path(name) + " has the wrong shape (expected " + std::to_string(rows) +
           (cols ? " x " + std::to_string(cols) : std::string()) + ")");
    }
    std::vector<typename Element<T>::Raw> raw(rows * (cols ? cols : 1));
    const herr_t st = raw.empty() ? 0 : H5Dread(set, Element<T>::type(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data());
    H5Dclose(set);
    if (st < 0) fail("cannot read " + path(name));
    if constexpr (cols == 0) {
      return raw;
    } else {
      std::vector<T> v(rows);
      for (hsize_t k = 0; k < rows; ++k) v[k] = T(raw[3 * k], raw[3 * k + 1], raw[3 * k + 2]);
      return v;
    }
  }

  // State a run may not hold yet: empty, or exactly `rows` elements.
  template <class T>
  std::vector<T> read_empty_or(const char* name, hsize_t rows) const {
    const hsize_t m = this->rows(name);
    if (m != 0 && m != rows) fail("dataset " + path(name) + " has the wrong length");
    return read<T>(name, m);
  }

  double attr_double(const char* name) const { return state::attr_double(group_, where_, name); }
  std::int64_t attr_int(const char* name) const { return state::attr_int(group_, where_, name); }

  // Indices that must lie in [lo, hi): `what` says of what ("a pair", "a particle").
  template <class T>
  void check_indices(const char* name, const std::vector<T>& v, std::int64_t lo, std::int64_t hi, const char* what) const {
    for (const T e : v)
      if (!(e >= lo && e < hi)) fail(path(name) + " holds " + what + " index out of range");
  }

 private:
  hid_t open(const char* name) const {
    const hid_t set = H5Dopen2(group_, name, H5P_DEFAULT);
    if (set < 0) fail("no dataset " + path(name));
    return set;
  }
  // The dataset's rank (-1 if it has none of at most 2 dimensions) and dimensions.
  static int extent(hid_t set, hsize_t dims[2]) {
    const hid_t space = H5Dget_space(set);
    const int rank = space >= 0 && H5Sget_simple_extent_ndims(space) <= 2
                         ? H5Sget_simple_extent_dims(space, dims, nullptr) : -1;
    if (space >= 0) H5Sclose(space);
    return rank;
  }

  hid_t group_;
  std::string where_;
};

}  // namespace state

// /particles: every per-particle array the step reads. load checks the shapes and that
// positions are finite and radii and masses positive.
void save_particles(hid_t group, const Particles& p);
Particles load_particles(hid_t group, hsize_t n);

// /pairs: the near and far lists with their build's reference positions, ξ_s and the pair
// kernel's per-pair outputs the implicit dashpot reads. load checks every index and order.
void save_pair_list(hid_t group, const PairList& list);
PairList load_pair_list(hid_t group, hsize_t n, double box_m);

// /dashpot_warm: the last conjugate-gradient impulses (integrator.dashpot_warm_start).
void save_dashpot_warm(hid_t group, const ImplicitDashpot& dashpot);
void load_dashpot_warm(hid_t group, ImplicitDashpot& dashpot, std::size_t pairs, std::size_t n);

}  // namespace packsim

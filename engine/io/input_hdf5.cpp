// Reading the particle state back from a packing file (for `packsim bench --from`).
#include <hdf5.h>

#include <stdexcept>
#include <vector>

#include "io/file_integrity.hpp"
#include "io/output.hpp"

namespace packsim {
namespace {

std::vector<double> read_doubles(hid_t file, const std::string& path, const char* name, hsize_t cols) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(path + ": no dataset " + name);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  if (rank != (cols ? 2 : 1) || (cols && dims[1] != cols)) {
    H5Dclose(set);
    throw std::runtime_error(path + ": dataset " + name + " has the wrong shape");
  }
  std::vector<double> v(dims[0] * (cols ? cols : 1));
  const herr_t status = v.empty() ? 0 : H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  if (status < 0) throw std::runtime_error(path + ": cannot read " + name);
  return v;
}

}  // namespace

Particles read_particles_hdf5(const std::string& path, double density_kg_m3) {
  if (const std::string what = finepack::not_a_regular_file(path); !what.empty())
    throw SceneError(path + ": " + what + " (--from needs a packing file)");
  try {
    finepack::verify_sealed(path);  // before HDF5 parses it; an unsealed file (another writer) is read as is
  } catch (const finepack::IntegrityError& e) {
    throw SceneError(path + ": damaged file: " + e.what());
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw SceneError(path + ": cannot open as HDF5");
  Particles p;
  try {
    const auto x = read_doubles(file, path, "/particles/position", 3);
    const auto v = read_doubles(file, path, "/particles/velocity", 3);
    const auto w = read_doubles(file, path, "/particles/angular_velocity", 3);
    const auto r = read_doubles(file, path, "/particles/radius", 0);
    if (x.size() != v.size() || x.size() != w.size() || x.size() != 3 * r.size())
      throw std::runtime_error(path + ": particle datasets differ in length");
    for (std::size_t i = 0; i < r.size(); ++i)
      p.add(Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]), r[i], density_kg_m3,
            Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]), Vec3(w[3 * i], w[3 * i + 1], w[3 * i + 2]));
  } catch (const std::runtime_error& e) {
    H5Fclose(file);
    throw SceneError(e.what());
  }
  H5Fclose(file);
  return p;
}

}  // namespace packsim

// Reader of the engine's packing file (docs/interfaces.md §2), with the HDF5 C API.
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <sstream>
#include <utility>
#include <vector>

#include "io/file_integrity.hpp"
#include "packstat/errors.hpp"
#include "packstat/io.hpp"

namespace packstat {
namespace {

// Owns one HDF5 identifier; closes it with the matching H5*close.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

struct Reader {
  std::string file;
  hid_t fid;

  [[noreturn]] void fail(const std::string& what) const { throw InputError(file + ": " + what); }

  // Does every component of the absolute path exist? (H5Lexists on a path through a missing
  // group is an error, so walk it.)
  bool exists(const std::string& path) const {
    std::size_t pos = 1;
    while (true) {
      const auto next = path.find('/', pos);
      const std::string prefix = path.substr(0, next);
      if (H5Lexists(fid, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      if (next == std::string::npos) return true;
      pos = next + 1;
    }
  }

  // A floating-point dataset of shape (n) (cols == 0) or (n, cols); n = -1: any n.
  std::vector<double> dataset(const std::string& path, long long n, int cols,
                              std::size_t* rows_out = nullptr) const {
    if (!exists(path)) fail("missing dataset " + path);
    Handle ds(H5Dopen2(fid, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) fail(path + " is not a dataset");
    Handle type(H5Dget_type(ds.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("dataset " + path + " is not numeric");
    Handle space(H5Dget_space(ds.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 0};
    const int want_rank = cols == 0 ? 1 : 2;
    if (rank != want_rank) {
      std::ostringstream m;
      m << "dataset " << path << " has rank " << rank << ", expected shape "
        << (cols == 0 ? "(N)" : "(N," + std::to_string(cols) + ")");
      fail(m.str());
    }
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    if ((cols != 0 && dims[1] != static_cast<hsize_t>(cols)) ||
        (n >= 0 && dims[0] != static_cast<hsize_t>(n))) {
      std::ostringstream m;
      m << "dataset " << path << " has shape (" << dims[0];
      if (rank == 2) m << "," << dims[1];
      m << "), expected (" << (n >= 0 ? std::to_string(n) : std::string("N"));
      if (cols != 0) m << "," << cols;
      m << ")";
      fail(m.str());
    }
    // Allocate only what the file can hold: a corrupt or hostile header may declare any shape
    // (found by fuzz/fuzz_packing_reader: a (2^40, 3) dataset in a 12 kB file). Without filters
    // the stored bytes must cover every element; a compressed dataset is trusted as declared.
    const hsize_t per_row = static_cast<hsize_t>(cols == 0 ? 1 : cols) * H5Tget_size(type.get());
    const hsize_t elements = dims[0] * static_cast<hsize_t>(cols == 0 ? 1 : cols);
    {
      Handle dcpl(H5Dget_create_plist(ds.get()), H5Pclose);
      if (dims[0] != 0 &&
          (dims[0] > std::numeric_limits<hsize_t>::max() / std::max<hsize_t>(per_row, 8) ||
           (dcpl.valid() && H5Pget_nfilters(dcpl.get()) == 0 &&
            H5Dget_storage_size(ds.get()) < dims[0] * per_row))) {
        std::ostringstream m;
        m << "dataset " << path << " declares " << dims[0] << " rows but the file does not hold them"
          << " (truncated or corrupt file)";
        fail(m.str());
      }
    }
    std::vector<double> v;
    try {
      v.resize(static_cast<std::size_t>(elements));
    } catch (const std::bad_alloc&) {  // a compressed dataset may still declare any shape
      std::ostringstream m;
      m << "dataset " << path << " declares " << dims[0] << " rows, more than memory holds";
      fail(m.str());
    }
    if (!v.empty() &&
        H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail("cannot read dataset " + path);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!std::isfinite(v[k])) {
        std::ostringstream m;
        m << "dataset " << path << " holds a non-finite value (" << v[k] << ") at row "
          << (cols == 0 ? k : k / cols);
        fail(m.str());
      }
    }
    if (rows_out) *rows_out = static_cast<std::size_t>(dims[0]);
    return v;
  }

  bool has_attribute(const std::string& object, const std::string& name) const {
    if (object != "/" && !exists(object)) return false;
    return H5Aexists_by_name(fid, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
  }

  double attribute(const std::string& object, const std::string& name) const {
    const std::string where = (object == "/" ? "" : object) + "@" + name;
    if (object != "/" && !exists(object)) fail("missing group " + object + " (needed for " + where + ")");
    if (!has_attribute(object, name)) fail("missing attribute " + where);
    Handle a(H5Aopen_by_name(fid, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    if (!a.valid()) fail("cannot open attribute " + where);
    Handle type(H5Aget_type(a.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("attribute " + where + " is not numeric");
    Handle space(H5Aget_space(a.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) fail("attribute " + where + " is not a scalar");
    double v = 0.0;
    if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("cannot read attribute " + where);
    if (!std::isfinite(v)) fail("attribute " + where + " is not finite");
    return v;
  }

  // A scalar string attribute. The checks matter for hostile files: H5Aread writes every
  // element of the attribute's dataspace, so an array of strings would overrun one buffer, and
  // a corrupt fixed-length type may claim any size.
  std::string string_attribute(const std::string& object, const std::string& name) const {
    const std::string where = (object == "/" ? "" : object) + "@" + name;
    Handle a(H5Aopen_by_name(fid, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    if (!a.valid()) fail("cannot open attribute " + where);
    Handle type(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING) fail("attribute " + where + " is not a string");
    Handle space(H5Aget_space(a.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) fail("attribute " + where + " is not a scalar");
    if (H5Tis_variable_str(type.get()) > 0) {
      Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(mem.get(), H5T_VARIABLE);
      H5Tset_cset(mem.get(), H5Tget_cset(type.get()));  // ASCII or UTF-8: no conversion between them
      char* s = nullptr;
      if (H5Aread(a.get(), mem.get(), &s) < 0 || s == nullptr) fail("cannot read attribute " + where);
      std::string out(s);
      H5free_memory(s);
      return out;
    }
    const std::size_t size = H5Tget_size(type.get());
    if (size == 0 || size > kMaxStringBytes) {
      std::ostringstream m;
      m << "attribute " << where << " is a string of " << size << " bytes (at most "
        << kMaxStringBytes << " expected)";
      fail(m.str());
    }
    std::string out(size, '\0');
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), size);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    if (H5Aread(a.get(), mem.get(), out.data()) < 0) fail("cannot read attribute " + where);
    out.resize(out.find('\0') == std::string::npos ? out.size() : out.find('\0'));
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
  }

  // The string attributes packstat reads are short names ("finepack-packing").
  static constexpr std::size_t kMaxStringBytes = 1 << 16;
};

}  // namespace

Packing read_hdf5_packing(const std::string& path, bool read_forces, bool accept_modified) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our messages, not the HDF5 error stack
  {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError(path + ": no such file (or not readable)");
    std::fclose(f);
  }
  try {
    finepack::verify_sealed(path);  // every byte, before HDF5 parses any; unsealed files pass
  } catch (const finepack::ModifiedError& e) {
    if (!accept_modified)
      throw InputError(path + ": " + e.what() + "; packstat analyses a packing as packsim wrote it: to analyse "
                       "this one as it is now, pass --accept-modified");
  } catch (const finepack::IntegrityError& e) {
    throw InputError(path + ": damaged file: " + e.what());
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": not an HDF5 file");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw InputError(path + ": cannot open as HDF5");
  Reader r{path, file.get()};

  if (r.has_attribute("/", "format")) {
    const std::string format = r.string_attribute("/", "format");
    if (format != "finepack-packing")
      r.fail("root attribute format is '" + format + "', expected 'finepack-packing'");
  }
  if (r.has_attribute("/", "format_version")) {
    const double v = r.attribute("/", "format_version");
    if (v != 1.0) r.fail("format_version " + std::to_string(v) + " is not supported (1 is)");
  }

  Packing p;
  p.length_unit_m = 1.0;
  std::size_t n = 0;
  const auto pos = r.dataset("/particles/position", -1, 3, &n);
  if (n == 0) r.fail("dataset /particles/position holds no particles");
  p.radius = r.dataset("/particles/radius", static_cast<long long>(n), 0);
  p.lx = r.attribute("/box", "length_x");
  p.ly = r.attribute("/box", "length_y");
  // Named here: validate() below can only say "box lengths" (it also serves text packings).
  for (const auto& [name, v] : {std::pair{"length_x", p.lx}, std::pair{"length_y", p.ly}}) {
    if (!(v > 0.0)) {
      std::ostringstream m;
      m << "attribute /box@" << name << " is " << v << ", must be > 0";
      r.fail(m.str());
    }
  }
  const double floor_z = r.has_attribute("/box", "floor_z") ? r.attribute("/box", "floor_z") : 0.0;
  for (const char* axis : {"periodic_x", "periodic_y"}) {
    if (r.has_attribute("/box", axis) && r.attribute("/box", axis) != 1.0)
      r.fail(std::string("attribute /box@") + axis + " is 0: packstat needs a box periodic in x and y");
  }
  p.position.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    p.position[i] = Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2] - floor_z);

  if (r.has_attribute("/scene", "size_distribution"))
    p.size_distribution_yaml = r.string_attribute("/scene", "size_distribution");
  if (read_forces) {
    ForceSums f;
    const auto N = static_cast<long long>(n);
    f.weight = r.dataset("/particles/weight", N, 0);
    f.vdw_net = r.dataset("/particles/vdw_force_net", N, 0);
    f.vdw_sum = r.dataset("/particles/vdw_force_sum", N, 0);
    f.contact_net = r.dataset("/particles/contact_force_net", N, 0);
    f.contact_sum = r.dataset("/particles/contact_force_sum", N, 0);
    p.forces = std::move(f);
  }
  wrap_lateral(p);
  validate(p, path);
  return p;
}

}  // namespace packstat

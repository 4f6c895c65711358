// Hostile input to packstat's readers, beyond test_cli.cpp's bad-input cases: files from
// another program, truncated files, bad values, shapes and lengths in every dataset it reads,
// bad box attributes, and malformed text packings. Each case asserts what analysis/README.md
// promises: a message naming the file and the culprit (dataset, attribute, file:line), exit
// status 2, and no output folder (nor a temporary one) left behind.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "h5_writer.hpp"
#include "packstat/cli.hpp"
#include "packstat/generate.hpp"

using namespace packstat;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("packstat_hostile_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs `packstat FILE -o DIR/out` and checks exit 2, every culprit in the message, no output.
void expect_refused(const fs::path& file, const std::vector<std::string>& culprits) {
  const fs::path out = file.parent_path() / "out";
  std::ostringstream o, e;
  const int rc = cli_main({file.string(), "-o", out.string()}, o, e);
  const std::string err = e.str();
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find(file.string()), std::string::npos) << "file not named in: " << err;
  for (const auto& c : culprits)
    EXPECT_NE(err.find(c), std::string::npos) << "'" << c << "' not in: " << err;
  EXPECT_EQ(o.str(), "");
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(file.parent_path()))
    EXPECT_NE(entry.path().filename().string().rfind("out.", 0), 0u) << "left behind: " << entry.path();
}

// A small FCC bed (64 spheres of d = 10 µm) with every dataset packstat reads.
testh5::Spec good_spec() {
  const Packing p = fcc_lattice(2, 2, 4);
  const double d = 1e-5;
  testh5::Spec s;
  s.lx = p.lx * d;
  s.ly = p.ly * d;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.position.push_back(p.position[i] * d);
    s.radius.push_back(p.radius[i] * d);
    s.weight.push_back(1e-11);
    s.vdw_net.push_back(1e-9);
    s.vdw_sum.push_back(3e-9);
    s.contact_net.push_back(1e-10);
    s.contact_sum.push_back(2e-9);
  }
  return s;
}

fs::path write_spec(const std::string& name, const testh5::Spec& s) {
  const fs::path f = fresh_dir(name) / "p.h5";
  testh5::write(f.string(), s);
  return f;
}

// Edits of a written file with the HDF5 C API: replace a dataset or attribute by another.
struct Edit {
  hid_t f;
  explicit Edit(const fs::path& file) : f(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT)) {}
  ~Edit() { H5Fclose(f); }
  void remove(const char* path) {
    if (H5Lexists(f, path, H5P_DEFAULT) > 0) H5Ldelete(f, path, H5P_DEFAULT);
  }
  // write = false: declared but never written (no storage: what a killed writer may leave).
  void dataset(const char* path, const std::vector<hsize_t>& dims, std::vector<double> v = {},
               bool write = true) {
    remove(path);
    hsize_t n = 1;
    for (hsize_t x : dims) n *= x;
    v.resize(n, 1e-6);
    hid_t sp = dims.empty() ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t ds = H5Dcreate2(f, path, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (n > 0 && write) H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Dclose(ds);
    H5Sclose(sp);
  }
  void string_dataset(const char* path) {
    remove(path);
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, 4);
    hsize_t dims[1] = {64};
    hid_t sp = H5Screate_simple(1, dims, nullptr);
    hid_t ds = H5Dcreate2(f, path, t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(ds);
    H5Sclose(sp);
    H5Tclose(t);
  }
  void group(const char* path) {
    remove(path);
    H5Gclose(H5Gcreate2(f, path, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  }
  hid_t open(const char* object) { return H5Oopen(f, object, H5P_DEFAULT); }
  void drop_attr(hid_t o, const char* name) {
    if (H5Aexists(o, name) > 0) H5Adelete(o, name);
  }
  void attr(const char* object, const char* name, double v) {
    hid_t o = open(object);
    drop_attr(o, name);
    testh5::attr_double(o, name, v);
    H5Oclose(o);
  }
  void attr_string(const char* object, const char* name, const std::string& s) {
    hid_t o = open(object);
    drop_attr(o, name);
    testh5::attr_string(o, name, s);
    H5Oclose(o);
  }
  void attr_pair(const char* object, const char* name) {
    hid_t o = open(object);
    drop_attr(o, name);
    hsize_t dims[1] = {2};
    const double v[2] = {1e-5, 1e-5};
    hid_t sp = H5Screate_simple(1, dims, nullptr);
    hid_t a = H5Acreate2(o, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, v);
    H5Aclose(a);
    H5Sclose(sp);
    H5Oclose(o);
  }
};

fs::path write_text(const std::string& name, const std::string& text) {
  const fs::path f = fresh_dir(name) / "p.txt";
  std::ofstream(f, std::ios::binary) << text;
  return f;
}

}  // namespace

// ---- files from another program -------------------------------------------------------------

TEST(HostileInput, ForeignHdf5FileWithoutOurLayout) {
  // What an imaging program might write: one dataset, one group, no `format` attribute.
  const fs::path f = fresh_dir("foreign") / "image.h5";
  hid_t fid = H5Fcreate(f.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hsize_t dims[2] = {16, 16};
  std::vector<unsigned char> pixels(256, 7);
  hid_t sp = H5Screate_simple(2, dims, nullptr);
  hid_t ds = H5Dcreate2(fid, "image", H5T_STD_U8LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(ds, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, pixels.data());
  H5Dclose(ds);
  H5Sclose(sp);
  H5Gclose(H5Gcreate2(fid, "metadata", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Fclose(fid);
  expect_refused(f, {"missing dataset /particles/position"});
}

TEST(HostileInput, ForeignFileWithTransposedPositions) {
  // Another program's (3, N) layout of the same names, and no `format` attribute.
  const fs::path f = write_spec("transposed", good_spec());
  {
    Edit e(f);
    hid_t root = e.open("/");
    e.drop_attr(root, "format");
    e.drop_attr(root, "format_version");
    H5Oclose(root);
    e.dataset("/particles/position", {3, 64});
  }
  expect_refused(f, {"/particles/position", "shape (3,64)", "(N,3)"});
}

TEST(HostileInput, FormatAttributeNotAString) {
  const fs::path f = write_spec("formatnum", good_spec());
  Edit(f).attr("/", "format", 1.0);
  expect_refused(f, {"format", "not a string"});
}

TEST(HostileInput, UnsupportedFormatVersion) {
  const fs::path f = write_spec("version", good_spec());
  Edit(f).attr("/", "format_version", 2.0);
  expect_refused(f, {"format_version"});
}

TEST(HostileInput, MissingBoxGroup) {
  const fs::path f = write_spec("nobox", good_spec());
  Edit(f).remove("/box");
  expect_refused(f, {"/box", "length_x"});
}

// ---- truncated files: the first k bytes of a valid one -----------------------------------------

TEST(HostileInput, TruncatedHdf5Files) {
  const fs::path good = write_spec("truncated", good_spec());
  const auto size = static_cast<std::size_t>(fs::file_size(good));
  std::string bytes(size, '\0');
  std::ifstream(good, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
  // The signature only, inside the superblock, just past it, mid-file, all but the last byte.
  for (const std::size_t k : {std::size_t{8}, std::size_t{40}, std::size_t{600}, size / 2, size - 1}) {
    SCOPED_TRACE("first " + std::to_string(k) + " of " + std::to_string(size) + " bytes");
    const fs::path f = good.parent_path() / ("first_" + std::to_string(k) + ".h5");
    std::ofstream(f, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(k));
    expect_refused(f, {});
    fs::remove(f);
  }
}

TEST(HostileInput, Hdf5SignatureInATextFile) {
  // read_packing trusts the signature over the name: a .txt starting with it is read as HDF5.
  const fs::path f = write_text("signature", std::string("\x89HDF\r\n\x1a\n", 8) + "box 4 4\n");
  expect_refused(f, {"HDF5"});
}

// ---- bad values in the datasets -----------------------------------------------------------------

TEST(HostileInput, NaNPosition) {
  testh5::Spec s = good_spec();
  s.position[5].z() = kNaN;
  expect_refused(write_spec("nanpos", s), {"/particles/position", "non-finite", "row 5"});
}

TEST(HostileInput, NegativeRadius) {
  testh5::Spec s = good_spec();
  s.radius[3] = -5e-6;
  expect_refused(write_spec("negr", s), {"/particles/radius", "particle 3", "> 0"});
}

TEST(HostileInput, ZeroRadius) {
  testh5::Spec s = good_spec();
  s.radius[0] = 0.0;
  expect_refused(write_spec("zeror", s), {"/particles/radius", "particle 0"});
}

TEST(HostileInput, NegativeWeight) {
  testh5::Spec s = good_spec();
  s.weight[1] = -1e-11;
  expect_refused(write_spec("negw", s), {"/particles/weight", "particle 1"});
}

TEST(HostileInput, NaNWeight) {
  testh5::Spec s = good_spec();
  s.weight[9] = kNaN;
  expect_refused(write_spec("nanw", s), {"/particles/weight", "row 9"});
}

TEST(HostileInput, NegativeForceSum) {
  testh5::Spec s = good_spec();
  s.contact_sum[4] = -1e-9;
  expect_refused(write_spec("negf", s), {"/particles/contact_force_sum", "particle 4"});
}

TEST(HostileInput, NaNForceNet) {
  testh5::Spec s = good_spec();
  s.vdw_net[2] = kNaN;
  expect_refused(write_spec("nanf", s), {"/particles/vdw_force_net", "row 2"});
}

TEST(HostileInput, CentreBelowTheFloor) {
  testh5::Spec s = good_spec();
  s.position[6].z() = -1e-5;
  expect_refused(write_spec("below", s), {"particle 6", "below the floor"});
}

// ---- bad box attributes --------------------------------------------------------------------------

TEST(HostileInput, NegativeBoxLength) {
  const fs::path f = write_spec("negbox", good_spec());
  Edit(f).attr("/box", "length_x", -1e-5);
  expect_refused(f, {"/box@length_x", "> 0"});
}

TEST(HostileInput, ZeroBoxLength) {
  const fs::path f = write_spec("zerobox", good_spec());
  Edit(f).attr("/box", "length_y", 0.0);
  expect_refused(f, {"/box@length_y", "> 0"});
}

TEST(HostileInput, NaNBoxLength) {
  const fs::path f = write_spec("nanbox", good_spec());
  Edit(f).attr("/box", "length_y", kNaN);
  expect_refused(f, {"/box@length_y", "not finite"});
}

TEST(HostileInput, BoxLengthAString) {
  const fs::path f = write_spec("strbox", good_spec());
  Edit(f).attr_string("/box", "length_x", "40 um");
  expect_refused(f, {"/box@length_x", "not numeric"});
}

TEST(HostileInput, BoxLengthAnArray) {
  const fs::path f = write_spec("arrbox", good_spec());
  Edit(f).attr_pair("/box", "length_x");
  expect_refused(f, {"/box@length_x", "not a scalar"});
}

TEST(HostileInput, NonPeriodicBox) {
  const fs::path f = write_spec("periodic", good_spec());
  Edit(f).attr("/box", "periodic_y", 0.0);
  expect_refused(f, {"/box@periodic_y"});
}

TEST(HostileInput, NaNFloorHeight) {
  const fs::path f = write_spec("floorz", good_spec());
  Edit(f).attr("/box", "floor_z", kNaN);
  expect_refused(f, {"/box@floor_z", "not finite"});
}

// ---- wrong shapes, mismatched lengths, wrong kinds of object -------------------------------------

TEST(HostileInput, PositionOfRankOne) {
  const fs::path f = write_spec("rank1", good_spec());
  Edit(f).dataset("/particles/position", {192});
  expect_refused(f, {"/particles/position", "rank 1", "(N,3)"});
}

TEST(HostileInput, PositionOfRankThree) {
  const fs::path f = write_spec("rank3", good_spec());
  Edit(f).dataset("/particles/position", {64, 3, 1});
  expect_refused(f, {"/particles/position", "rank 3"});
}

TEST(HostileInput, ScalarPosition) {
  const fs::path f = write_spec("rank0", good_spec());
  Edit(f).dataset("/particles/position", {});
  expect_refused(f, {"/particles/position", "rank 0"});
}

TEST(HostileInput, PositionWithFourColumns) {
  const fs::path f = write_spec("cols4", good_spec());
  Edit(f).dataset("/particles/position", {64, 4});
  expect_refused(f, {"/particles/position", "shape (64,4)"});
}

TEST(HostileInput, RadiusAsAColumn) {
  const fs::path f = write_spec("radcol", good_spec());
  Edit(f).dataset("/particles/radius", {64, 1});
  expect_refused(f, {"/particles/radius", "rank 2", "(N)"});
}

TEST(HostileInput, WeightLongerThanPositions) {
  const fs::path f = write_spec("longw", good_spec());
  Edit(f).dataset("/particles/weight", {65});
  expect_refused(f, {"/particles/weight", "shape (65)", "expected (64)"});
}

TEST(HostileInput, ForceSumShorterThanPositions) {
  const fs::path f = write_spec("shortf", good_spec());
  Edit(f).dataset("/particles/contact_force_net", {63});
  expect_refused(f, {"/particles/contact_force_net", "shape (63)"});
}

TEST(HostileInput, RadiusOfStrings) {
  const fs::path f = write_spec("strrad", good_spec());
  Edit(f).string_dataset("/particles/radius");
  expect_refused(f, {"/particles/radius", "not numeric"});
}

TEST(HostileInput, RadiusIsAGroup) {
  const fs::path f = write_spec("grprad", good_spec());
  Edit(f).group("/particles/radius");
  expect_refused(f, {"/particles/radius", "not a dataset"});
}

TEST(HostileInput, DatasetDeclaredButNeverWritten) {
  // Its shape promises 64 × 3 values the file does not hold: refused before allocating them
  // (found by fuzzing: a corrupt header declaring 2^40 rows).
  const fs::path f = write_spec("unwritten", good_spec());
  Edit(f).dataset("/particles/position", {64, 3}, {}, false);
  expect_refused(f, {"/particles/position", "does not hold them"});
}

TEST(HostileInput, EmptyParticles) {
  const fs::path f = write_spec("empty", good_spec());
  {
    Edit e(f);
    e.dataset("/particles/position", {0, 3});
    e.dataset("/particles/radius", {0});
  }
  expect_refused(f, {"/particles/position", "no particles"});
}

// ---- text packings ---------------------------------------------------------------------------------

TEST(HostileInput, TextBoxWithOneLength) {
  expect_refused(write_text("box1", "box 4\n0.5 0.5 0.5 0.5\n"), {"p.txt:1", "box LX LY"});
}

TEST(HostileInput, TextBoxNotANumber) {
  expect_refused(write_text("boxnan", "box nan 4\n0.5 0.5 0.5 0.5\n"), {"p.txt:1", "box LX LY"});
}

TEST(HostileInput, TextNegativeBox) {
  expect_refused(write_text("boxneg", "box -4 4\n0.5 0.5 0.5 0.5\n"), {"p.txt:1", "box lengths"});
}

TEST(HostileInput, TextBoxWithExtraField) {
  expect_refused(write_text("boxextra", "box 4 4 4\n0.5 0.5 0.5 0.5\n"), {"p.txt:1", "'4'"});
}

TEST(HostileInput, TextSecondBoxLine) {
  expect_refused(write_text("box2", "box 4 4\n0.5 0.5 0.5 0.5\nbox 5 5\n"), {"p.txt:3", "second 'box'"});
}

TEST(HostileInput, TextRowWithThreeFields) {
  expect_refused(write_text("row3", "box 4 4\n0.5 0.5 0.5\n"), {"p.txt:2", "x y z r"});
}

TEST(HostileInput, TextRowWithFiveFields) {
  expect_refused(write_text("row5", "box 4 4\n0.5 0.5 0.5 0.5 7\n"), {"p.txt:2", "x y z r"});
}

TEST(HostileInput, TextNaNRadius) {
  expect_refused(write_text("nanr", "box 4 4\n0.5 0.5 0.5 nan\n"), {"p.txt:2"});
}

TEST(HostileInput, TextOverflowingNumber) {
  expect_refused(write_text("overflow", "box 4 4\n0.5 0.5 1e999 0.5\n"), {"p.txt:2"});
}

TEST(HostileInput, TextZeroRadius) {
  expect_refused(write_text("zeror", "box 4 4\n0.5 0.5 0.5 0.5\n1.5 1.5 0.5 0\n"), {"p.txt:3", "radius"});
}

TEST(HostileInput, TextCentreBelowTheFloor) {
  expect_refused(write_text("below", "box 4 4\n0.5 0.5 -1 0.5\n"), {"particle 0", "below the floor"});
}

TEST(HostileInput, TextBoxButNoParticles) {
  expect_refused(write_text("noparticles", "# header\nbox 4 4\n# nothing else\n"), {"no particles"});
}

TEST(HostileInput, TextEmptyFile) {
  expect_refused(write_text("emptyfile", ""), {"box LX LY"});
}

TEST(HostileInput, TextBinaryGarbage) {
  expect_refused(write_text("garbage", std::string("\x01\x02\x00\xff\xfe\n", 6)), {"p.txt:1", "x y z r"});
}

TEST(HostileInput, DirectoryAsPacking) {
  const fs::path d = fresh_dir("directory") / "packing.h5";
  fs::create_directories(d);
  std::ostringstream o, e;
  EXPECT_EQ(cli_main({d.string(), "-o", (d.parent_path() / "out").string()}, o, e), 2);
  EXPECT_NE(e.str().find("is a directory"), std::string::npos) << e.str();
  EXPECT_FALSE(fs::exists(d.parent_path() / "out"));
}

// ---- packings that read well but are not packings -------------------------------------

TEST(HostileInput, BoxOfAMillionMetres) {
  const fs::path f = write_spec("megabox", good_spec());
  Edit(f).attr("/box", "length_x", 1e6);
  expect_refused(f, {"/box@length_x", "neighbour grid"});
}

TEST(HostileInput, BoxNarrowerThanASphere) {
  for (const double lx : {5e-6, 1e-12}) {
    const fs::path f = write_spec("narrowbox", good_spec());
    Edit(f).attr("/box", "length_x", lx);
    expect_refused(f, {"/box@length_x", "narrower than a sphere"});
  }
}

TEST(HostileInput, DuplicatedSpheres) {
  testh5::Spec s = good_spec();
  const std::size_t n = s.position.size();
  s.position.push_back(s.position[3]);
  s.radius.push_back(s.radius[3]);
  for (auto* v : {&s.weight, &s.vdw_net, &s.vdw_sum, &s.contact_net, &s.contact_sum}) v->push_back(v->back());
  expect_refused(write_spec("duplicate", s), {"spheres 3 and " + std::to_string(n), "overlap"});
}

TEST(HostileInput, PositionsInMicrometresRadiiInMetres) {
  testh5::Spec s = good_spec();
  for (auto& x : s.position) x.z() *= 1e6;
  expect_refused(write_spec("micrometres", s), {"neighbour grid", "bed height"});
}

// Sealed HDF5 files (see file_integrity.hpp).
//
// Version 2's checksum takes the file as 64-bit little-endian words w (the last one padded
// with zeros, then the byte count as one more word) and steps h = mix(h ^ w), mix being
// SplitMix64's finaliser: a bijection with full avalanche. Each step is a bijection of h for a
// given w and of w for a given h, so any one changed word changes the result, and changes in
// several words cancel with probability 2^-64 whatever their bits. Version 1 (FNV-1a over the
// same words, h = (h ^ w) * p) is read still, for the files it sealed: a multiply carries a
// change only towards the high bits, so a change confined to a word's top bits stays there
// and a second one can cancel it (two flips of bit 63 always do; the checkpoint fuzz driver
// found such a pair).
#include "io/file_integrity.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace finepack {
namespace {

constexpr char kMagic[] = "finepack-integrity 2\n";
constexpr char kMagicV1[] = "finepack-integrity 1\n";
constexpr std::size_t kMaxHeader = std::size_t{1} << 20;

std::uint64_t mix(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::uint64_t checksum(const char* data, std::size_t n) {
  std::uint64_t h = 0x6a09e667f3bcc908ull;  // any fixed start
  std::size_t k = 0;
  for (; k + 8 <= n; k += 8) {
    std::uint64_t w;
    std::memcpy(&w, data + k, 8);
    h = mix(h ^ w);
  }
  if (k < n) {
    std::uint64_t w = 0;
    std::memcpy(&w, data + k, n - k);
    h = mix(h ^ w);
  }
  return mix(h ^ static_cast<std::uint64_t>(n));
}

std::uint64_t checksum_v1(const char* data, std::size_t n) {
  std::uint64_t h = 14695981039346656037ull;
  const std::uint64_t p = 1099511628211ull;
  std::size_t k = 0;
  for (; k + 8 <= n; k += 8) {
    std::uint64_t w;
    std::memcpy(&w, data + k, 8);
    h = (h ^ w) * p;
  }
  for (; k < n; ++k) h = (h ^ static_cast<unsigned char>(data[k])) * p;
  return h;
}

std::string hex(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

struct DataRange {
  std::uint64_t offset = 0, bytes = 0;  // in the sealed file
  std::string name;
};

// The raw-data ranges of every non-empty contiguous dataset of an open file, as file offsets
// (H5Dget_offset counts the user block).
herr_t collect(hid_t group, const char* name, const H5L_info_t*, void* out) {
  const hid_t set = H5Dopen2(group, name, H5P_DEFAULT);
  if (set < 0) return 0;  // a group
  const haddr_t at = H5Dget_offset(set);
  const hsize_t bytes = H5Dget_storage_size(set);
  H5Dclose(set);
  if (at != HADDR_UNDEF && bytes > 0)
    static_cast<std::vector<DataRange>*>(out)->push_back({at, bytes, std::string("/") + name});
  return 0;
}

std::vector<DataRange> data_ranges(hid_t file) {
  std::vector<DataRange> r;
  if (H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC, collect, &r) < 0)
    throw std::runtime_error("HDF5: cannot list the datasets of the file");
  return r;
}

// The header for `image` (the HDF5 part) placed after a user block of `userblock` bytes;
// empty if it does not fit.
std::string header(std::size_t userblock, const std::vector<char>& image, const std::vector<DataRange>& ranges) {
  std::ostringstream h;
  h << kMagic << "userblock " << userblock << "\n"
    << "image " << image.size() << " " << hex(checksum(image.data(), image.size())) << "\n";
  for (const DataRange& d : ranges) {
    if (d.offset < userblock || d.offset - userblock + d.bytes > image.size())
      throw std::runtime_error("HDF5: dataset " + d.name + " lies outside the file image");
    h << "dataset " << d.offset << " " << d.bytes << " "
      << hex(checksum(image.data() + (d.offset - userblock), d.bytes)) << " " << d.name << "\n";
  }
  std::string text = h.str();
  text += "header " + hex(checksum(text.data(), text.size())) + "\n";
  return text.size() < userblock ? text : std::string();
}

std::vector<char> with_header(const std::string& text, std::size_t userblock, const std::vector<char>& image) {
  std::vector<char> out(userblock, '\0');
  std::memcpy(out.data(), text.data(), text.size());
  out.insert(out.end(), image.begin(), image.end());
  return out;
}

// The file's bytes as its size says: a regular file only, so the read ends (a device such as
// /dev/zero would fill the memory), and never more than it had when opened.
std::vector<char> read_all(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw IntegrityError("cannot be read: " + std::string(std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw IntegrityError("is not a regular file");
  }
  std::vector<char> bytes(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t r = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      const int err = errno;
      ::close(fd);
      throw IntegrityError("cannot be read: " + std::string(std::strerror(err)));
    }
    if (r == 0) break;  // shrunk since the fstat: the size check below calls it truncated
    got += static_cast<std::size_t>(r);
  }
  ::close(fd);
  bytes.resize(got);
  return bytes;
}

[[noreturn]] void damaged(const std::string& what) {
  throw IntegrityError(what + " (the checksum does not match the one written with the file)");
}

}  // namespace

std::size_t max_sealed_datasets(std::size_t longest_name) {
  // "dataset <offset> <bytes> <16 hex> <name>\n" with 20-digit numbers, and room for the
  // magic, userblock, image and header lines.
  const std::size_t line = 8 + 20 + 1 + 20 + 1 + 16 + 1 + longest_name + 1;
  constexpr std::size_t fixed = 256;
  return (kMaxHeader - 1 - fixed) / line;
}

std::vector<char> sealed_hdf5(const std::function<void(hid_t)>& fill) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  static int serial = 0;  // the core driver's files are named, though never on disk
  for (std::size_t userblock = 512; userblock <= kMaxHeader; userblock *= 2) {
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS), fcpl = H5Pcreate(H5P_FILE_CREATE);
    H5Pset_fapl_core(fapl, std::size_t{1} << 20, 0);  // memory only: no disk error inside HDF5
    H5Pset_userblock(fcpl, userblock);
    const std::string name = "finepack-sealed-" + std::to_string(++serial);
    const hid_t file = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fapl);
    H5Pclose(fcpl);
    if (file < 0) throw std::runtime_error("HDF5: cannot create a file in memory");
    std::vector<char> image;
    std::vector<DataRange> ranges;
    try {
      fill(file);
      if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("HDF5: cannot flush the file");
      ranges = data_ranges(file);
      const ssize_t n = H5Fget_file_image(file, nullptr, 0);
      if (n <= 0) throw std::runtime_error("HDF5: cannot get the file image");
      image.resize(static_cast<std::size_t>(n));
      if (H5Fget_file_image(file, image.data(), image.size()) != n)
        throw std::runtime_error("HDF5: cannot get the file image");
    } catch (...) {
      H5Fclose(file);
      throw;
    }
    if (H5Fclose(file) < 0) throw std::runtime_error("HDF5: cannot close the file in memory");
    const std::string text = header(userblock, image, ranges);
    if (!text.empty()) return with_header(text, userblock, image);
  }
  throw std::runtime_error("HDF5: too many datasets for the integrity header");
}

Seal verify_sealed(const std::string& path) {
  const std::vector<char> f = read_all(path);
  const std::size_t magic = sizeof kMagic - 1;
  // Ours if the first line is the magic of a version, or nearly (a flip in it is damage, not
  // another format); anything else (plain HDF5, text, junk) is left to the caller's own checks.
  const bool v1 = f.size() >= magic && std::memcmp(f.data(), kMagicV1, magic) == 0;
  std::size_t same = 0;
  for (std::size_t k = 0; k < std::min(magic, f.size()); ++k) same += f[k] == kMagic[k];
  if (same < magic - 4) return Seal::unsealed;
  if (same != magic && !v1) throw IntegrityError("the integrity header's first line");
  const auto sum_of = v1 ? checksum_v1 : checksum;
  // The header is the text up to the first NUL; its last line checks the lines before it.
  const std::size_t end = std::find(f.begin(), f.end(), '\0') - f.begin();
  const std::string text(f.data(), end);
  const std::size_t last = text.rfind("header ", text.size() >= 2 ? text.size() - 2 : 0);
  if (last == std::string::npos || text.back() != '\n' ||
      text.compare(last, std::string::npos, "header " + hex(sum_of(text.data(), last)) + "\n") != 0)
    damaged("the integrity header");
  std::istringstream in(text.substr(magic, last - magic));
  std::string word;
  std::size_t userblock = 0, image_bytes = 0;
  std::string image_sum;
  if (!(in >> word >> userblock) || word != "userblock" || !(in >> word >> image_bytes >> image_sum) || word != "image")
    damaged("the integrity header");
  if (userblock <= end || userblock > f.size()) damaged("the integrity header");
  for (std::size_t k = end; k < userblock; ++k)
    if (f[k] != '\0') damaged("the integrity header's padding");
  const bool same_size = f.size() == userblock + image_bytes;
  if (same_size && hex(sum_of(f.data() + userblock, image_bytes)) == image_sum) return Seal::sealed;
  // Which dataset? The damaged data is named; else it is in HDF5's own structures.
  std::string bad;
  std::size_t datasets = 0;
  std::uint64_t offset = 0, bytes = 0;
  std::string sum, name;
  while (in >> word >> offset >> bytes >> sum && std::getline(in >> std::ws, name)) {
    if (word != "dataset" || offset < userblock || offset > f.size() || bytes > f.size() - offset) {
      bad += (bad.empty() ? "" : ", ") + (word == "dataset" ? name : std::string("(a dataset line)"));
      continue;
    }
    ++datasets;
    if (hex(sum_of(f.data() + offset, bytes)) != sum) bad += (bad.empty() ? "" : ", ") + name;
  }
  // Longer than written, its HDF5 structures changed (not only bytes appended), and every
  // dataset's data as written: what HDF5 does when an attribute or object is added.
  if (bad.empty() && datasets > 0 && f.size() > userblock + image_bytes &&
      hex(sum_of(f.data() + userblock, image_bytes)) != image_sum)
    throw ModifiedError("changed after packsim wrote it (" + std::to_string(f.size()) + " bytes, " +
                        std::to_string(userblock + image_bytes) +
                        " written, the HDF5 structures changed and the data of its " + std::to_string(datasets) +
                        " datasets as written): as when an attribute or object is added through HDF5, e.g. "
                        "with h5py");
  if (!same_size)
    throw IntegrityError("truncated or extended: " + std::to_string(f.size()) + " bytes, " +
                         std::to_string(userblock + image_bytes) + " written" +
                         (bad.empty() ? "" : "; the data of dataset " + bad + " changed"));
  damaged(bad.empty() ? "the HDF5 metadata or attributes, outside every dataset's data"
                      : "the data of dataset " + bad);
}

std::string not_a_regular_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errno == ENOENT ? "does not exist" : "cannot be read: " + std::string(std::strerror(errno));
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "is a folder, not a file";
  if (S_ISCHR(st.st_mode)) return "is a character device, not a regular file";
  if (S_ISBLK(st.st_mode)) return "is a block device, not a regular file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO, not a regular file";
  return "is not a regular file";
}

void reseal_file(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error(path + ": cannot open as HDF5");
  hsize_t userblock = 0;
  const hid_t fcpl = H5Fget_create_plist(file);
  H5Pget_userblock(fcpl, &userblock);
  H5Pclose(fcpl);
  std::vector<DataRange> ranges;
  try {
    ranges = data_ranges(file);
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  H5Fclose(file);
  std::vector<char> f = read_all(path);
  if (userblock == 0 || f.size() < userblock) throw std::runtime_error(path + ": not a sealed file");
  const std::vector<char> image(f.begin() + static_cast<std::ptrdiff_t>(userblock), f.end());
  const std::string text = header(userblock, image, ranges);
  if (text.empty()) throw std::runtime_error(path + ": the new header does not fit the user block");
  f = with_header(text, userblock, image);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(f.data(), static_cast<std::streamsize>(f.size()));
  if (!out.flush()) throw std::runtime_error(path + ": cannot rewrite");
}

}  // namespace finepack

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <sys/stat.h>

#include "packstat/errors.hpp"
#include "packstat/io.hpp"

namespace packstat {

Packing read_text_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the packing file (does it exist?)");
  Packing p;
  bool have_box = false;
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream s(line);
    std::string first;
    if (!(s >> first)) continue;  // blank or comment
    const std::string where = path + ":" + std::to_string(lineno) + ": ";
    if (first == "box") {
      if (have_box) throw InputError(where + "a second 'box' line");
      if (!(s >> p.lx >> p.ly)) throw InputError(where + "expected 'box LX LY'");
      std::string extra;
      if (s >> extra) throw InputError(where + "unexpected '" + extra + "' after 'box LX LY'");
      if (!(std::isfinite(p.lx) && p.lx > 0 && std::isfinite(p.ly) && p.ly > 0))
        throw InputError(where + "box lengths must be finite and > 0");
      have_box = true;
      continue;
    }
    std::istringstream row(line);
    double x, y, z, r;
    std::string extra;
    if (!(row >> x >> y >> z >> r) || (row >> extra))
      throw InputError(where + "expected 'x y z r' (four numbers), got '" + line + "'");
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(r)))
      throw InputError(where + "non-finite value in particle row");
    if (!(r > 0)) throw InputError(where + "radius must be > 0");
    p.position.emplace_back(x, y, z);
    p.radius.push_back(r);
  }
  if (!have_box) throw InputError(path + ": no 'box LX LY' line");
  if (p.position.empty()) throw InputError(path + ": no particles");
  wrap_lateral(p);
  validate(p, path);
  return p;
}

void write_text_packing(const Packing& p, const std::string& path, const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  std::istringstream c(comment);
  std::string line;
  while (std::getline(c, line)) out << "# " << line << "\n";
  out << std::setprecision(17);
  out << "box " << p.lx << " " << p.ly << "\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << p.position[i].x() << " " << p.position[i].y() << " " << p.position[i].z() << " "
        << p.radius[i] << "\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

Packing read_packing(const std::string& path, bool read_forces, bool accept_modified) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path + ": no such file");
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a packing file");
  // A device or FIFO would be read without end (/dev/zero) or block (a FIFO without writer).
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": is not a regular file (a device, FIFO or socket), not a packing file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (permission?)");
  char sig[8] = {0};
  in.read(sig, 8);
  static const char kHdf5Signature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  // packsim's sealed files begin with their integrity header (engine/io/file_integrity.hpp).
  const bool hdf5_signature = in.gcount() == 8 && (std::equal(sig, sig + 8, kHdf5Signature) ||
                                                   std::equal(sig, sig + 8, "finepack"));
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (hdf5_signature || ext == ".h5" || ext == ".hdf5") return read_hdf5_packing(path, read_forces, accept_modified);
  return read_text_packing(path);
}

}  // namespace packstat

// ParaView files of a run: VTK XML PolyData (.vtp) with raw appended binary arrays, and a
// .pvd collection that ParaView opens as one time series.
//
// Raw appended data: the XML names each array with an offset into the block after
// `<AppendedData encoding="raw">_`, where each array is a UInt64 byte count followed by its
// little-endian bytes. Doubles so round-trip exactly, and a 1024-particle file is a fifth of
// its ASCII size. Every particle is a vertex cell, which ParaView's Point Gaussian needs.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "io/output.hpp"

namespace packsim {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

// One PolyData piece built array by array, then emitted as XML + appended block.
class VtpPiece {
 public:
  VtpPiece(std::size_t points, std::size_t verts, std::size_t lines)
      : points_(points), verts_(verts), lines_(lines) {}

  void point_data(const char* name, const std::vector<double>& v) { add(point_data_, name, "Float64", 1, v.data(), v.size() * 8); }
  void point_data(const char* name, const std::vector<Vec3>& v) { add(point_data_, name, "Float64", 3, v.data(), v.size() * 24); }
  void point_data(const char* name, const std::vector<std::int64_t>& v) { add(point_data_, name, "Int64", 1, v.data(), v.size() * 8); }
  void points(const std::vector<Vec3>& v) { add(points_xml_, "position", "Float64", 3, v.data(), v.size() * 24); }
  // Cells of `section` ("Verts" or "Lines"): connectivity and end offsets.
  void cells(const char* section, const std::vector<std::int64_t>& connectivity, const std::vector<std::int64_t>& offsets) {
    std::string& xml = std::strcmp(section, "Verts") == 0 ? verts_xml_ : lines_xml_;
    add(xml, "connectivity", "Int64", 1, connectivity.data(), connectivity.size() * 8);
    add(xml, "offsets", "Int64", 1, offsets.data(), offsets.size() * 8);
  }

  std::string bytes(const char* scalars, const char* vectors) const {
    std::ostringstream o;
    o << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << points_ << "\" NumberOfVerts=\"" << verts_
      << "\" NumberOfLines=\"" << lines_ << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    o << "<PointData";
    if (scalars != nullptr) o << " Scalars=\"" << scalars << "\"";
    if (vectors != nullptr) o << " Vectors=\"" << vectors << "\"";
    o << ">\n" << point_data_ << "</PointData>\n<Points>\n" << points_xml_ << "</Points>\n";
    if (!verts_xml_.empty()) o << "<Verts>\n" << verts_xml_ << "</Verts>\n";
    if (!lines_xml_.empty()) o << "<Lines>\n" << lines_xml_ << "</Lines>\n";
    o << "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
    std::string out = o.str();
    out += appended_;
    out += "\n</AppendedData>\n</VTKFile>\n";
    return out;
  }

 private:
  void add(std::string& xml, const char* name, const char* type, int components, const void* data, std::size_t size) {
    char head[256];
    std::snprintf(head, sizeof head,
                  "<DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"appended\" offset=\"%zu\"/>\n",
                  type, name, components, appended_.size());
    xml += head;
    const std::uint64_t n = size;  // the hosts this builds for are little-endian (x86-64, arm64)
    appended_.append(reinterpret_cast<const char*>(&n), sizeof n);
    appended_.append(static_cast<const char*>(data), size);
  }

  std::size_t points_, verts_, lines_;
  std::string point_data_, points_xml_, verts_xml_, lines_xml_, appended_;
};

std::vector<std::int64_t> ids(std::size_t n) {
  std::vector<std::int64_t> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = static_cast<std::int64_t>(k);
  return v;
}

// Particles as points, each its own vertex cell, `id` = its index in the packing file.
VtpPiece particle_piece(const std::vector<Vec3>& position, const std::vector<double>& radius) {
  const std::size_t n = position.size();
  VtpPiece piece(n, n, 0);
  piece.point_data("id", ids(n));
  piece.point_data("radius", radius);
  piece.points(position);
  std::vector<std::int64_t> ends(n);
  for (std::size_t k = 0; k < n; ++k) ends[k] = static_cast<std::int64_t>(k + 1);
  piece.cells("Verts", ids(n), ends);
  return piece;
}

std::string file_name_of(const std::string& path) { return std::filesystem::path(path).filename().string(); }

}  // namespace

std::string output_stem(const std::string& h5) {
  if (h5.size() > 3 && h5.compare(h5.size() - 3, 3, ".h5") == 0) return h5.substr(0, h5.size() - 3);
  return h5;
}

std::string vtp_path_for(const std::string& h5) { return output_stem(h5) + ".vtp"; }
std::string pvd_path_for(const std::string& h5) { return output_stem(h5) + ".pvd"; }
std::string box_vtp_path_for(const std::string& h5) { return output_stem(h5) + "_box.vtp"; }
std::string snapshot_vtp_path_for(const std::string& h5, std::size_t k) {
  char tail[32];
  std::snprintf(tail, sizeof tail, "_%04zu.vtp", k);
  return output_stem(h5) + tail;
}

bool is_paraview_file_of(const std::string& h5, const std::string& name) {
  const std::string stem = file_name_of(output_stem(h5));
  if (name == stem + ".vtp" || name == stem + ".pvd" || name == stem + "_box.vtp") return true;
  // stem_NNNN.vtp
  if (name.size() != stem.size() + 9 || name.compare(0, stem.size(), stem) != 0) return false;
  if (name[stem.size()] != '_' || name.compare(name.size() - 4, 4, ".vtp") != 0) return false;
  for (std::size_t k = stem.size() + 1; k < stem.size() + 5; ++k)
    if (name[k] < '0' || name[k] > '9') return false;
  return true;
}

std::string particles_vtp_text(const Particles& p) {
  VtpPiece piece = particle_piece(p.position, p.radius);
  piece.point_data("velocity", p.velocity);
  piece.point_data("angular_velocity", p.angular_velocity);
  return piece.bytes("radius", "velocity");
}

std::string snapshot_vtp_text(const Snapshot& snap) {
  return particle_piece(snap.position, snap.radius).bytes("radius", nullptr);
}

std::string box_vtp_text(double length_m, double height_m) {
  // The periodic cell's 12 edges: floor at z = 0, x and y in [0, L).
  std::vector<Vec3> corner;
  for (int k = 0; k < 8; ++k)
    corner.emplace_back((k & 1) ? length_m : 0.0, (k & 2) ? length_m : 0.0, (k & 4) ? height_m : 0.0);
  std::vector<std::int64_t> connectivity, ends;
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1)
      if ((a & bit) == 0) {
        connectivity.push_back(a);
        connectivity.push_back(a | bit);
        ends.push_back(static_cast<std::int64_t>(connectivity.size()));
      }
  VtpPiece piece(8, 0, ends.size());
  piece.points(corner);
  piece.cells("Lines", connectivity, ends);
  return piece.bytes(nullptr, nullptr);
}

std::vector<ParaViewFile> paraview_files(const std::string& h5, const Simulation& sim, double box_length_m) {
  std::vector<ParaViewFile> files;
  const std::vector<Snapshot>& snaps = sim.snapshots();
  const Particles& p = sim.particles();
  // The box as tall as the highest sphere top over the run (the column at its start).
  double height = 0.0;
  const auto raise = [&height](const std::vector<Vec3>& x, const std::vector<double>& r) {
    for (std::size_t i = 0; i < x.size(); ++i) height = std::max(height, x[i].z() + r[i]);
  };
  raise(p.position, p.radius);
  for (const Snapshot& s : snaps) raise(s.position, s.radius);

  std::ostringstream pvd;
  pvd.precision(17);
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  // The particles only: a block of lines beside them would take Point Gaussian's settings too.
  const auto entry = [&pvd](double t, const std::string& particles) {
    pvd << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << particles << "\"/>\n";
  };
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    if (snaps[k].time_s >= sim.time_s()) continue;  // the final state is the last entry
    const std::string path = snapshot_vtp_path_for(h5, k);
    files.push_back({path, snapshot_vtp_text(snaps[k])});
    entry(snaps[k].time_s, file_name_of(path));
  }
  files.push_back({vtp_path_for(h5), particles_vtp_text(p)});
  entry(sim.time_s(), file_name_of(vtp_path_for(h5)));
  pvd << "</Collection>\n</VTKFile>\n";
  files.push_back({box_vtp_path_for(h5), box_vtp_text(box_length_m, height)});
  files.push_back({pvd_path_for(h5), pvd.str()});
  return files;
}

}  // namespace packsim

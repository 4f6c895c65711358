// ParaView particles file: VTK XML PolyData (.vtp), ASCII, one vertex per particle.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "output.hpp"

namespace packsim {

std::string vtp_path_for(const std::string& h5) {
  if (h5.size() > 3 && h5.compare(h5.size() - 3, 3, ".h5") == 0) return h5.substr(0, h5.size() - 3) + ".vtp";
  return h5 + ".vtp";
}

void write_particles_vtp(const std::string& path, const Particles& p) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream o(tmp);
    if (!o) throw std::runtime_error(path + ": cannot create the output file");
    o.precision(17);
    const std::size_t n = p.size();
    o << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n"
      << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (double r : p.radius) o << r << "\n";
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& v : p.velocity) o << v.x() << " " << v.y() << " " << v.z() << "\n";
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"angular_velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& v : p.angular_velocity) o << v.x() << " " << v.y() << " " << v.z() << "\n";
    o << "</DataArray>\n</PointData>\n<Points>\n"
      << "<DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& x : p.position) o << x.x() << " " << x.y() << " " << x.z() << "\n";
    o << "</DataArray>\n</Points>\n<Verts>\n"
      << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) o << k << "\n";
    o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) o << k + 1 << "\n";
    o << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    if (!o) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": cannot write the output file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot finish the output file");
  }
}

}  // namespace packsim

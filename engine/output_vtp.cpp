// ParaView particles file: VTK XML PolyData (.vtp), ASCII, one vertex per particle.
#include <sstream>

#include "output.hpp"
#include "pending_file.hpp"

namespace packsim {

std::string vtp_path_for(const std::string& h5) {
  if (h5.size() > 3 && h5.compare(h5.size() - 3, 3, ".h5") == 0) return h5.substr(0, h5.size() - 3) + ".vtp";
  return h5 + ".vtp";
}

std::string particles_vtp_text(const Particles& p) {
  {
    std::ostringstream o;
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
    return o.str();
  }
}

void write_particles_vtp(const std::string& path, const Particles& p) {
  PendingFile file(path, particles_vtp_text(p));
  file.commit();
}

}  // namespace packsim

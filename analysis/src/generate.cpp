#include "packstat/generate.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace packstat {

namespace {
Packing lattice(const std::vector<Vec3>& basis, double a, int nx, int ny, int nz, double a_z,
                double sx, double sy) {
  Packing p;
  p.lx = nx * a;
  p.ly = ny * a;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const Vec3& b : basis) {
          p.position.emplace_back(i * a + b.x() + sx, j * a + b.y() + sy, 0.5 + k * a_z + b.z());
          p.radius.push_back(0.5);
        }
  wrap_lateral(p);
  return p;
}
}  // namespace

Packing fcc_lattice(int nx, int ny, int nz, double sx, double sy) {
  const double a = std::sqrt(2.0);
  const std::vector<Vec3> basis{{0, 0, 0}, {a / 2, a / 2, 0}, {a / 2, 0, a / 2}, {0, a / 2, a / 2}};
  return lattice(basis, a, nx, ny, nz, a, sx, sy);
}

Packing simple_cubic_lattice(int nx, int ny, int nz, double sx, double sy) {
  return lattice({{0, 0, 0}}, 1.0, nx, ny, nz, 1.0, sx, sy);
}

Packing jittered_lattice(std::size_t n, double porosity, std::uint64_t seed) {
  const double fcc_solid = std::acos(-1.0) / (3.0 * std::sqrt(2.0));
  if (!(porosity > 1.0 - fcc_solid && porosity < 1.0))
    throw std::invalid_argument("jittered_lattice: porosity must lie in (0.2595, 1)");
  // Dilate the touching FCC lattice by s; a displacement of up to j per axis keeps every pair
  // apart when s − 2√3 j >= 1.
  const double s = std::cbrt(fcc_solid / (1.0 - porosity));
  const double jit = 0.95 * (s - 1.0) / (2.0 * std::sqrt(3.0));
  const int m = std::max(1, static_cast<int>(std::lround(std::cbrt(n / 4.0))));
  const int k = std::max(1, static_cast<int>(std::lround(n / (4.0 * m * m))));
  const double a = std::sqrt(2.0) * s;
  const std::vector<Vec3> basis{{0, 0, 0}, {a / 2, a / 2, 0}, {a / 2, 0, a / 2}, {0, a / 2, a / 2}};
  Packing p = lattice(basis, a, m, m, k, a, 0.0, 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jit, jit);
  for (auto& x : p.position) x += Vec3(u(rng), u(rng), jit + u(rng));
  wrap_lateral(p);
  return p;
}

Packing ballistic_deposition(std::size_t n, double lx, double ly, std::uint64_t seed) {
  Packing p;
  p.lx = lx;
  p.ly = ly;
  const int nx = std::max(1, static_cast<int>(std::floor(lx))), ny = std::max(1, static_cast<int>(std::floor(ly)));
  const double wx = lx / nx, wy = ly / ny;  // >= 1 = d: the 3×3 columns hold every sphere within d
  std::vector<std::vector<int>> column(static_cast<std::size_t>(nx) * ny);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, lx), uy(0.0, ly);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = ux(rng), y = uy(rng);
    const int cx = std::min(nx - 1, static_cast<int>(x / wx)), cy = std::min(ny - 1, static_cast<int>(y / wy));
    // Falling straight down from above, the sphere first touches the candidate whose contact
    // height z_j + √(d² − ρ²) is the highest (ρ: lateral distance), or the floor (z = 1/2).
    double z = 0.5;
    for (int ax = -1; ax <= 1; ++ax)
      for (int ay = -1; ay <= 1; ++ay) {
        const int c = ((cy + ay + ny) % ny) * nx + (cx + ax + nx) % nx;
        for (int j : column[c]) {
          double dx = p.position[j].x() - x, dy = p.position[j].y() - y;
          dx -= lx * std::round(dx / lx);
          dy -= ly * std::round(dy / ly);
          const double rho2 = dx * dx + dy * dy;
          if (rho2 < 1.0) z = std::max(z, p.position[j].z() + std::sqrt(1.0 - rho2));
        }
      }
    p.position.emplace_back(x, y, z);
    p.radius.push_back(0.5);
    column[cy * nx + cx].push_back(static_cast<int>(i));
  }
  return p;
}

}  // namespace packstat

// Random sequential insertion of the initial column (see initial_state.hpp).
#include "scene/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "scene/random.hpp"
#include "scene/size_distribution.hpp"

namespace packsim {

double column_height_m(const Scene& s) {
  const double d = s.diameter_m, L = s.width_diameters * d;
  if (s.size_distribution == SizeDistribution::monosized)
    return static_cast<double>(s.count) * (M_PI / 6.0) * d * d * d / ((1.0 - s.initial_porosity) * L * L);
  return column_height_m(s, particle_diameters(s));
}

double column_height_m(const Scene& s, const std::vector<double>& diameters_m) {
  const double d = s.diameter_m, L = s.width_diameters * d;
  // Equal spheres (a lognormal of σ_g = 1 too): the monosized formula, to the bit.
  if (!diameters_m.empty() && std::all_of(diameters_m.begin(), diameters_m.end(), [d](double D) { return D == d; }))
    return static_cast<double>(diameters_m.size()) * (M_PI / 6.0) * d * d * d / ((1.0 - s.initial_porosity) * L * L);
  double volume = 0.0;
  for (double D : diameters_m) volume += (M_PI / 6.0) * D * D * D;
  return volume / ((1.0 - s.initial_porosity) * L * L);
}

double earliest_rest_time_s(const Scene& s) {
  if (!s.gravity || !(s.gravity_m_s2 > 0.0)) return 0.0;
  constexpr double kRandomClosePorosity = 0.36;
  const double H = column_height_m(s);
  const double bed = H * (1.0 - s.initial_porosity) / (1.0 - kRandomClosePorosity);
  const double fall = std::max(0.0, H - bed - s.diameter_m);  // top centre H − R onto bed + R
  return std::sqrt(2.0 * fall / s.gravity_m_s2) + s.window_s.value_or(0.0);
}

Particles initial_column(const Scene& s) {
  // Diameters largest first (particle_diameters): the large spheres find room while the
  // column is empty. Monosized: d for all, and the arithmetic below is the one the engine has
  // always used (R + R = d exactly), so the positions of a seed keep their bits.
  const bool mono = s.size_distribution == SizeDistribution::monosized;
  const std::vector<double> D = particle_diameters(s);
  const double d = s.diameter_m, L = s.width_diameters * d;
  const double d_max = mono ? d : *std::max_element(D.begin(), D.end());
  const double H = mono ? column_height_m(s) : column_height_m(s, D);
  if (H < d_max)
    throw SceneError(std::string("scene: initial.porosity: the column is lower than one ") +
                     (mono ? "diameter" : "largest diameter"));
  const auto n = static_cast<std::size_t>(s.count);

  // A uniform grid of cells of side >= the largest diameter makes each check look at 27
  // cells only.
  const int nxy = std::max(1, static_cast<int>(std::floor(L / d_max)));
  const int nz = std::max(1, static_cast<int>(std::floor(H / d_max)));
  const double cxy = L / nxy, cz = H / nz;
  std::vector<std::vector<std::int32_t>> cells(static_cast<std::size_t>(nxy) * nxy * nz);
  auto cell_of = [&](int ix, int iy, int iz) -> std::vector<std::int32_t>& {
    return cells[(static_cast<std::size_t>(iz) * nxy + iy) * nxy + ix];
  };

  std::mt19937_64 rng(s.seed);
  Particles p;
  const std::size_t max_tries = 1000 * n + 100000;
  std::size_t tries = 0;
  while (p.size() < n) {
    if (++tries > max_tries)
      throw SceneError("scene: initial.porosity: could not insert " + std::to_string(n) +
                       " non-overlapping spheres (placed " + std::to_string(p.size()) + ")");
    const double R = 0.5 * D[p.size()];
    const Vec3 x(uniform01(rng) * L, uniform01(rng) * L, R + uniform01(rng) * (H - 2.0 * R));
    const int ix = std::min(nxy - 1, static_cast<int>(x.x() / cxy));
    const int iy = std::min(nxy - 1, static_cast<int>(x.y() / cxy));
    const int iz = std::min(nz - 1, static_cast<int>(x.z() / cz));
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz) {
      const int jz = iz + dz;
      if (jz < 0 || jz >= nz) continue;
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const int jx = ((ix + dx) % nxy + nxy) % nxy, jy = ((iy + dy) % nxy + nxy) % nxy;
          for (std::int32_t k : cell_of(jx, jy, jz)) {
            Vec3 r = x - p.position[k];
            r.x() -= L * std::round(r.x() / L);  // minimum image in x and y
            r.y() -= L * std::round(r.y() / L);
            const double touch = R + p.radius[k];
            if (r.squaredNorm() < touch * touch) {
              free = false;
              break;
            }
          }
        }
    }
    if (!free) continue;
    cell_of(ix, iy, iz).push_back(static_cast<std::int32_t>(p.size()));
    p.add(x, R, s.material.density_kg_m3);
  }
  if (s.initial_random_speed_m_s > 0.0) {
    // A stream of its own, so that the positions of a seed do not depend on this key.
    std::mt19937_64 vrng(s.seed ^ 0x9e3779b97f4a7c15ull);
    for (Vec3& v : p.velocity) {
      // A uniform direction: z uniform in [−1, 1], azimuth uniform (Archimedes).
      const double cz = 2.0 * uniform01(vrng) - 1.0, phi = 2.0 * M_PI * uniform01(vrng);
      const double sxy = std::sqrt(std::max(0.0, 1.0 - cz * cz));
      v = s.initial_random_speed_m_s * Vec3(sxy * std::cos(phi), sxy * std::sin(phi), cz);
    }
  }
  return p;
}

}  // namespace packsim

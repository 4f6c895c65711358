#include "packstat/cell_list.hpp"

#include <algorithm>

namespace packstat {

CellList::CellList(const std::vector<Vec3>& pos, double lx, double ly, double cell_size)
    : pos_(pos), lx_(lx), ly_(ly) {
  nx_ = std::max(1, static_cast<int>(std::floor(lx / cell_size)));
  ny_ = std::max(1, static_cast<int>(std::floor(ly / cell_size)));
  wx_ = lx / nx_;
  wy_ = ly / ny_;
  double zmin = 0.0, zmax = 0.0;
  if (!pos.empty()) {
    zmin = zmax = pos[0].z();
    for (const auto& x : pos) {
      zmin = std::min(zmin, x.z());
      zmax = std::max(zmax, x.z());
    }
  }
  z0_ = zmin;
  wz_ = cell_size;
  nz_ = std::max(1, static_cast<int>(std::floor((zmax - zmin) / wz_)) + 1);
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_ * nz_;
  start_.assign(ncell + 1, 0);
  std::vector<int> cell_of(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const int cx = cell_coord(pos[i].x(), wx_, nx_);
    const int cy = cell_coord(pos[i].y(), wy_, ny_);
    const int cz = std::min(nz_ - 1, static_cast<int>(std::floor((pos[i].z() - z0_) / wz_)));
    cell_of[i] = (cz * ny_ + cy) * nx_ + cx;
    ++start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  index_.resize(pos.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < pos.size(); ++i) index_[fill[cell_of[i]]++] = static_cast<int>(i);
}

}  // namespace packstat

// A cell list over a box periodic in x and y and open in z: finds every neighbour image within
// a cut-off in O(1) per particle. Cells are at least `cell_size` wide; a query visits the
// cells within ceil(cutoff / width) of its own, wrapping in x and y and adding the box length
// to the image each time it wraps, so a box narrower than 2·cutoff yields every image (the
// same particle possibly several times, at different shifts), as a periodic system has.
#pragma once
#include <cmath>
#include <vector>

#include "packstat/packing.hpp"

namespace packstat {

class CellList {
 public:
  // `pos`: x in [0, lx), y in [0, ly); any z. The list keeps a reference to `pos`.
  CellList(const std::vector<Vec3>& pos, double lx, double ly, double cell_size);

  // Calls f(j, d, r2) for every particle j and periodic image of it whose centre lies within
  // `cutoff` of p (r2 = |d|² < cutoff²), d = image of j − p. The query particle itself appears
  // with d = 0 and r2 = 0; callers skip it.
  template <class F>
  void for_each_within(const Vec3& p, double cutoff, F&& f) const {
    const double c2 = cutoff * cutoff;
    const int kx = static_cast<int>(std::ceil(cutoff / wx_));
    const int ky = static_cast<int>(std::ceil(cutoff / wy_));
    const int kz = static_cast<int>(std::ceil(cutoff / wz_));
    const int ix = cell_coord(p.x(), wx_, nx_);
    const int iy = cell_coord(p.y(), wy_, ny_);
    const int iz = static_cast<int>(std::floor((p.z() - z0_) / wz_));
    const int z_from = std::max(0, iz - kz);
    const int z_to = std::min(nz_ - 1, iz + kz);
    for (int ax = ix - kx; ax <= ix + kx; ++ax) {
      const int wrapx = floor_div(ax, nx_);
      const int cx = ax - wrapx * nx_;
      const double sx = wrapx * lx_ - p.x();
      for (int ay = iy - ky; ay <= iy + ky; ++ay) {
        const int wrapy = floor_div(ay, ny_);
        const int cy = ay - wrapy * ny_;
        const double sy = wrapy * ly_ - p.y();
        for (int cz = z_from; cz <= z_to; ++cz) {
          const int cell = (cz * ny_ + cy) * nx_ + cx;
          for (int k = start_[cell]; k < start_[cell + 1]; ++k) {
            const int j = index_[k];
            const Vec3& q = pos_[j];
            const Vec3 d(q.x() + sx, q.y() + sy, q.z() - p.z());
            const double r2 = d.squaredNorm();
            if (r2 < c2) f(j, d, r2);
          }
        }
      }
    }
  }

 private:
  static int floor_div(int a, int n) { return a >= 0 ? a / n : -((-a + n - 1) / n); }
  static int cell_coord(double x, double w, int n) {
    int i = static_cast<int>(std::floor(x / w));
    return std::min(std::max(i, 0), n - 1);
  }

  const std::vector<Vec3>& pos_;
  double lx_, ly_, z0_ = 0.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  double wx_ = 1.0, wy_ = 1.0, wz_ = 1.0;
  std::vector<int> start_;  // cell c holds index_[start_[c] .. start_[c+1])
  std::vector<int> index_;
};

}  // namespace packstat

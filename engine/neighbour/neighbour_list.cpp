// Cell list → Verlet pair list (see neighbour_list.hpp).
#include "neighbour/neighbour_list.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "neighbour/contact_history.hpp"
#include "scene/stability.hpp"

namespace packsim {
namespace {

// Wrapped cell indices of offsets −1, 0, +1 along a periodic axis of n cells, without
// repeats (n = 1 or 2 would otherwise visit a cell twice). A fixed array: as a std::vector
// (12 allocations a particle a build) its malloc and free were 2.6 % of a coarse settling run.
struct CellRange {
  int cell[3];
  int count = 0;
  const int* begin() const { return cell; }
  const int* end() const { return cell + count; }
};
CellRange periodic_neighbours(int c, int n) {
  CellRange out;
  for (int d = -1; d <= 1; ++d) {
    const int k = ((c + d) % n + n) % n;
    if (std::find(out.begin(), out.end(), k) == out.end()) out.cell[out.count++] = k;
  }
  return out;
}

}  // namespace

void rebuild_pair_list(PairList& list, Particles& p, double L, double reach, double skin, bool list_far) {
  const std::size_t n = p.size();
  double zmin = 0.0, zmax = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    Vec3& x = p.position[k];
    if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(x.z()))
      throw InstabilityError("particle " + std::to_string(k) +
                             " has a non-finite position: the time step is too large; set a "
                             "smaller time_step.value_s or time_step.safety_factor");
    const double fx = std::floor(x.x() / L), fy = std::floor(x.y() / L);
    x.x() -= fx * L;
    x.y() -= fy * L;
    if (x.x() >= L) x.x() -= L;  // −1e-20 + L rounds to L
    if (x.y() >= L) x.y() -= L;
    p.image_x[k] += static_cast<std::int32_t>(fx);
    p.image_y[k] += static_cast<std::int32_t>(fy);
    zmin = k == 0 ? x.z() : std::min(zmin, x.z());
    zmax = k == 0 ? x.z() : std::max(zmax, x.z());
  }

  // Cells of side >= reach: every listed pair lies in neighbouring cells.
  const int nxy = std::max(1, static_cast<int>(std::floor(L / reach)));
  int nz = std::max(1, static_cast<int>(std::floor((zmax - zmin) / reach)));
  nz = std::min<long long>(nz, 4 * static_cast<long long>(n) / (nxy * nxy) + 1);
  const double cxy = L / nxy, cz = std::max((zmax - zmin) / nz, reach);
  auto cell_index = [&](const Vec3& x) {
    const int ix = std::min(nxy - 1, static_cast<int>(x.x() / cxy));
    const int iy = std::min(nxy - 1, static_cast<int>(x.y() / cxy));
    const int iz = std::min(nz - 1, static_cast<int>((x.z() - zmin) / cz));
    return (static_cast<std::size_t>(iz) * nxy + iy) * nxy + ix;
  };
  const std::size_t ncells = static_cast<std::size_t>(nxy) * nxy * nz;
  std::vector<std::int32_t> cell_start(ncells + 1, 0), cell_items(n), cell_of(n);
  for (std::size_t k = 0; k < n; ++k) {
    cell_of[k] = static_cast<std::int32_t>(cell_index(p.position[k]));
    ++cell_start[cell_of[k] + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start[c + 1] += cell_start[c];
  {
    std::vector<std::int32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) cell_items[fill[cell_of[k]]++] = static_cast<std::int32_t>(k);
  }

  std::vector<std::int32_t> ni, nj;
  std::vector<double> sx, sy;
  ni.reserve(list.i.size() + n);
  nj.reserve(list.i.size() + n);
  sx.reserve(list.i.size() + n);
  sy.reserve(list.i.size() + n);
  std::vector<std::int32_t> far_start(n + 1, 0), far_j;
  std::vector<std::uint8_t> far_image;
  far_j.reserve(list.far_j.size() + n);
  far_image.reserve(list.far_j.size() + n);
  // Near pairs keep their shifts in metres (the pair kernel adds them); far pairs the image
  // code their kernel decodes (PairList::far_image).
  struct NearCandidate { std::int32_t j; double sx, sy; };
  struct FarCandidate { std::int32_t j; std::uint8_t image; };
  std::vector<NearCandidate> near;
  std::vector<FarCandidate> far;
  const double reach2 = reach * reach;
  // Unequal sizes: a pair is listed within its own reach, R_a + R_b + (reach − 2 R_max): the
  // cut-off and the skin beyond its own contact distance. The cells stay sized from the
  // largest sphere; without this a small sphere would list every small one within the large
  // spheres' reach (at a size ratio of 10, ~100 times the far pairs it needs).
  double r_max = 0.0;
  for (std::size_t k = 0; k < n; ++k) r_max = std::max(r_max, p.radius[k]);
  const bool equal_radii = std::all_of(p.radius.begin(), p.radius.end(), [r_max](double r) { return r == r_max; });
  const double reach_margin = reach - 2.0 * r_max;
  for (std::size_t a = 0; a < n; ++a) {
    const Vec3& xa = p.position[a];
    const std::size_t c = static_cast<std::size_t>(cell_of[a]);
    const int ix = static_cast<int>(c % nxy), iy = static_cast<int>((c / nxy) % nxy),
              iz = static_cast<int>(c / (static_cast<std::size_t>(nxy) * nxy));
    near.clear();
    far.clear();
    for (int jz = std::max(0, iz - 1); jz <= std::min(nz - 1, iz + 1); ++jz)
      for (int jy : periodic_neighbours(iy, nxy))
        for (int jx : periodic_neighbours(ix, nxy)) {
          const std::size_t cc = (static_cast<std::size_t>(jz) * nxy + jy) * nxy + jx;
          for (std::int32_t q = cell_start[cc]; q < cell_start[cc + 1]; ++q) {
            const std::int32_t b = cell_items[q];
            if (b == static_cast<std::int32_t>(a) || (!list_far && b < static_cast<std::int32_t>(a))) continue;
            // (b, a) gives exactly the negated r and shift (round is odd), so both directions
            // classify a pair alike.
            const Vec3 r = xa - p.position[b];
            const double kx = std::round(r.x() / L), ky = std::round(r.y() / L);  // −1, 0 or 1
            const double shx = -L * kx, shy = -L * ky;
            const double dx = r.x() + shx, dy = r.y() + shy, dz = r.z();
            const double d2 = dx * dx + dy * dy + dz * dz;
            if (!(d2 < reach2)) continue;
            const double rab = p.radius[a] + p.radius[b];
            if (!equal_radii) {
              const double own = rab + reach_margin;
              if (!(d2 < own * own)) continue;
            }
            const double touch = rab + skin;
            if (d2 < touch * touch) {
              if (b > static_cast<std::int32_t>(a)) near.push_back({b, shx, shy});
            } else if (list_far) {
              far.push_back({b, PairList::far_image_code(static_cast<int>(kx), static_cast<int>(ky))});
            }
          }
        }
    const auto by_index = [](const auto& u, const auto& v) { return u.j < v.j; };
    std::sort(near.begin(), near.end(), by_index);
    std::sort(far.begin(), far.end(), by_index);
    for (const NearCandidate& f : near) {
      ni.push_back(static_cast<std::int32_t>(a));
      nj.push_back(f.j);
      sx.push_back(f.sx);
      sy.push_back(f.sy);
    }
    for (const FarCandidate& f : far) {
      far_j.push_back(f.j);
      far_image.push_back(f.image);
    }
    far_start[a + 1] = static_cast<std::int32_t>(far_j.size());
  }
  list.far_start.swap(far_start);
  list.far_j.swap(far_j);
  list.far_image.swap(far_image);
  list.index_far_rows();
  list.box_m = L;

  std::vector<Vec3> history;
  carry_history(list.i, list.j, list.history, ni, nj, history);
  list.i.swap(ni);
  list.j.swap(nj);
  list.shift_x.swap(sx);
  list.shift_y.swap(sy);
  list.history.swap(history);
  list.dashpot_coefficient.assign(list.size(), 0.0);
  list.contact_normal.assign(list.size(), Vec3::UnitZ());

  // CSR index, entries in increasing pair order for every particle.
  list.start.assign(n + 1, 0);
  for (std::size_t k = 0; k < list.size(); ++k) {
    ++list.start[list.i[k] + 1];
    ++list.start[list.j[k] + 1];
  }
  for (std::size_t q = 0; q < n; ++q) list.start[q + 1] += list.start[q];
  list.entry.resize(2 * list.size());
  std::vector<std::int32_t> fill(list.start.begin(), list.start.end() - 1);
  // Increasing k: each particle's entries come in pair order; those with p == j precede
  // those with p == i because the list is sorted by i.
  for (std::size_t k = 0; k < list.size(); ++k) {
    list.entry[fill[list.i[k]]++] = static_cast<std::int32_t>(k);
    list.entry[fill[list.j[k]]++] = static_cast<std::int32_t>(k);
  }
  list.middle.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    std::int32_t m = list.start[q];
    while (m < list.start[q + 1] && list.j[list.entry[m]] == static_cast<std::int32_t>(q)) ++m;
    list.middle[q] = m;
  }
  list.reference_position = p.position;
  list.reach_m = reach;
  ++list.builds;
  list.identity = next_list_identity();
}

std::uint64_t next_list_identity() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

}  // namespace packsim

// /pairs of a checkpoint (state_hdf5.hpp).
#include <string>

#include "io/state_hdf5.hpp"

namespace packsim {

using namespace state;

void save_pair_list(hid_t group, const PairList& l) {
  write_dataset(group, "i", l.i);
  write_dataset(group, "j", l.j);
  write_dataset(group, "shift_x", l.shift_x);
  write_dataset(group, "shift_y", l.shift_y);
  write_dataset(group, "history", l.history);
  write_dataset(group, "start", l.start);
  write_dataset(group, "middle", l.middle);
  write_dataset(group, "entry", l.entry);
  write_dataset(group, "reference_position", l.reference_position);
  write_dataset(group, "dashpot_coefficient", l.dashpot_coefficient);
  write_dataset(group, "contact_normal", l.contact_normal);
  write_dataset(group, "far_start", l.far_start);
  write_dataset(group, "far_j", l.far_j);
  // The far shifts as metres (the documented layout), decoded from their image codes.
  const auto shift = l.far_shift_table();
  std::vector<double> far_sx(l.far_j.size()), far_sy(l.far_j.size());
  for (std::size_t q = 0; q < l.far_j.size(); ++q) {
    far_sx[q] = shift[l.far_image[q]].x;
    far_sy[q] = shift[l.far_image[q]].y;
  }
  write_dataset(group, "far_shift_x", far_sx);
  write_dataset(group, "far_shift_y", far_sy);
  write_attr(group, "reach_m", l.reach_m);
  write_attr(group, "builds", l.builds);
}

PairList load_pair_list(hid_t group, hsize_t n, double box_m) {
  const Reader r(group, "/pairs");
  PairList l;
  const hsize_t m = r.rows("i");
  l.i = r.read<std::int32_t>("i", m);
  l.j = r.read<std::int32_t>("j", m);
  l.shift_x = r.read<double>("shift_x", m);
  l.shift_y = r.read<double>("shift_y", m);
  l.history = r.read<Vec3>("history", m);
  l.start = r.read<std::int32_t>("start", n + 1);
  l.middle = r.read<std::int32_t>("middle", n);
  l.entry = r.read<std::int32_t>("entry", 2 * m);
  l.reference_position = r.read<Vec3>("reference_position", n);
  l.dashpot_coefficient = r.read_empty_or<double>("dashpot_coefficient", m);
  l.contact_normal = r.read_empty_or<Vec3>("contact_normal", m);
  l.far_start = r.read<std::int32_t>("far_start", n + 1);
  const hsize_t mf = r.rows("far_j");
  l.far_j = r.read<std::int32_t>("far_j", mf);
  {
    const auto far_sx = r.read<double>("far_shift_x", mf);
    const auto far_sy = r.read<double>("far_shift_y", mf);
    l.box_m = box_m;
    const double L = l.box_m;
    const auto image_of = [L](double shift) { return shift == L ? -1 : shift == -L ? 1 : shift == 0.0 ? 0 : 2; };
    l.far_image.resize(mf);
    for (hsize_t q = 0; q < mf; ++q) {
      const int kx = image_of(far_sx[q]), ky = image_of(far_sy[q]);
      if (kx == 2 || ky == 2)
        fail("/pairs/far_shift_x or far_shift_y: entry " + std::to_string(q) + " is not -L, 0 or L");
      l.far_image[q] = PairList::far_image_code(kx, ky);
    }
  }
  l.reach_m = r.attr_double("reach_m");
  l.builds = r.attr_int("builds");
  l.identity = next_list_identity();
  const auto in = [](std::int64_t v, std::int64_t lo, std::int64_t hi) { return v >= lo && v < hi; };
  const std::int64_t N = static_cast<std::int64_t>(n), M = static_cast<std::int64_t>(m);
  for (std::int64_t k = 0; k < M; ++k)
    if (!in(l.i[k], 0, N) || !in(l.j[k], l.i[k] + 1, N) ||
        (k > 0 && (l.i[k] < l.i[k - 1] || (l.i[k] == l.i[k - 1] && l.j[k] <= l.j[k - 1]))))
      fail("/pairs: pair " + std::to_string(k) + " is out of range or out of order");
  if (l.start[0] != 0 || l.start[N] != 2 * M) fail("/pairs/start is inconsistent with /pairs/entry");
  for (std::int64_t q = 0; q < N; ++q)
    if (l.start[q + 1] < l.start[q] || l.middle[q] < l.start[q] || l.middle[q] > l.start[q + 1])
      fail("/pairs/start or /pairs/middle is not monotonic at particle " + std::to_string(q));
  r.check_indices("entry", l.entry, 0, M, "a pair");
  const std::int64_t MF = static_cast<std::int64_t>(mf);
  if (l.far_start[0] != 0 || l.far_start[N] != MF) fail("/pairs/far_start is inconsistent with /pairs/far_j");
  for (std::int64_t q = 0; q < N; ++q)
    if (l.far_start[q + 1] < l.far_start[q]) fail("/pairs/far_start is not monotonic at particle " + std::to_string(q));
  r.check_indices("far_j", l.far_j, 0, N, "a particle");
  for (std::int64_t q = 0; q < N; ++q)
    for (std::int32_t e = l.far_start[q]; e < l.far_start[q + 1]; ++e)
      if (l.far_j[e] == q || (e > l.far_start[q] && l.far_j[e] <= l.far_j[e - 1]))
        fail("/pairs/far_j: the row of particle " + std::to_string(q) + " is not sorted or lists itself");
  l.index_far_rows();
  return l;
}

}  // namespace packsim

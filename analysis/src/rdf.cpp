#include "packstat/rdf.hpp"

#include <cmath>

#include "packstat/cell_list.hpp"
#include "packstat/geometry.hpp"

namespace packstat {

double ball_slab_volume(double z0, double s, double a, double b) {
  return sphere_slab_volume(z0, s, a, b);
}

Rdf radial_distribution(const Packing& p, const std::vector<int>& refs, double rho0,
                        const RdfOptions& opt) {
  // Counts are kept in half bins so that N(r) can be given at the bin centres exactly.
  const std::size_t nb = static_cast<std::size_t>(std::lround(opt.r_max / opt.dr));
  const std::size_t nf = 2 * nb;
  const double h = 0.5 * opt.dr;
  const double r_max = nb * opt.dr;
  std::vector<double> count(nf, 0.0), volume(nf, 0.0), full(nf);
  for (std::size_t m = 0; m < nf; ++m)
    full[m] = 4.0 / 3.0 * kPi * (std::pow((m + 1) * h, 3) - std::pow(m * h, 3));

  const CellList cells(p.position, p.lx, p.ly, 0.5 * r_max);
  std::vector<double> ball(nf + 1);
  for (int i : refs) {
    const Vec3& x = p.position[i];
    cells.for_each_within(x, r_max, [&](int j, const Vec3&, double r2) {
      if (j == i && r2 == 0.0) return;
      const std::size_t m = static_cast<std::size_t>(std::sqrt(r2) / h);
      if (m < nf) count[m] += 1.0;
    });
    if (opt.edge_correction) {
      // Shell volume inside the bed: difference of ball–slab volumes at the half-bin edges.
      for (std::size_t m = 0; m <= nf; ++m)
        ball[m] = ball_slab_volume(x.z(), m * h, opt.domain_lo, opt.domain_hi);
      for (std::size_t m = 0; m < nf; ++m) volume[m] += ball[m + 1] - ball[m];
    }
  }
  if (!opt.edge_correction)
    for (std::size_t m = 0; m < nf; ++m) volume[m] = full[m] * refs.size();

  Rdf out;
  out.n_ref = refs.size();
  out.rho0 = rho0;
  out.r.resize(nb);
  out.g.resize(nb);
  out.n_within.resize(nb);
  out.pair_count.resize(nb);
  double n_cum = 0.0;  // mean count within the current half-bin edge, edge-corrected
  auto local = [&](std::size_t m) { return volume[m] > 0.0 ? count[m] / volume[m] : 0.0; };
  for (std::size_t b = 0; b < nb; ++b) {
    out.r[b] = (b + 0.5) * opt.dr;
    const double c = count[2 * b] + count[2 * b + 1];
    const double v = volume[2 * b] + volume[2 * b + 1];
    out.pair_count[b] = c;
    out.g[b] = (v > 0.0 && rho0 > 0.0) ? c / (rho0 * v) : 0.0;
    n_cum += local(2 * b) * full[2 * b];
    out.n_within[b] = n_cum;  // N at r = (b + 1/2) dr
    n_cum += local(2 * b + 1) * full[2 * b + 1];
  }
  return out;
}

}  // namespace packstat

#include "packstat/packing.hpp"

#include <cmath>
#include <sstream>

#include "packstat/errors.hpp"

namespace packstat {

double mean_diameter(const Packing& p) {
  double s = 0.0;
  for (double r : p.radius) s += r;
  return p.radius.empty() ? 0.0 : 2.0 * s / static_cast<double>(p.radius.size());
}

Packing in_diameter_units(const Packing& p) {
  const double d = mean_diameter(p);
  Packing q = p;
  for (auto& x : q.position) x /= d;
  for (auto& r : q.radius) r /= d;
  q.lx = p.lx / d;
  q.ly = p.ly / d;
  q.length_unit_m = p.length_unit_m * d;
  return q;
}

namespace {
// x mod L in [0, L). fmod is exact, where x - floor(x / L) * L is not: for |x| >> L the product
// rounds by far more than L (fuzz/fuzz_packing_reader: x = 6.99e286 m in a 4e-5 m box gave
// -8.5e270 m). Adding L to a tiny negative remainder can round to L itself, hence the last test.
double wrap(double x, double length) {
  double r = std::fmod(x, length);
  if (r < 0.0) r += length;
  return r >= length ? 0.0 : r;
}
}  // namespace

void wrap_lateral(Packing& p) {
  for (auto& x : p.position) {
    x.x() = wrap(x.x(), p.lx);
    x.y() = wrap(x.y(), p.ly);
  }
}

namespace {
[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what);
}
void check_per_particle(const std::string& source, const std::string& name,
                        const std::vector<double>& v, std::size_t n, bool positive) {
  if (v.size() != n) {
    std::ostringstream m;
    m << name << " has " << v.size() << " values for " << n << " particles";
    fail(source, m.str());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0.0 || (positive && v[i] == 0.0)) {
      std::ostringstream m;
      m << name << " of particle " << i << " is " << v[i] << " (must be finite and "
        << (positive ? "> 0" : ">= 0") << ")";
      fail(source, m.str());
    }
  }
}
}  // namespace

void validate(const Packing& p, const std::string& source) {
  const std::size_t n = p.position.size();
  if (n == 0) fail(source, "no particles");
  if (!(std::isfinite(p.lx) && p.lx > 0.0 && std::isfinite(p.ly) && p.ly > 0.0)) {
    std::ostringstream m;
    m << "box lengths must be finite and > 0, got " << p.lx << " x " << p.ly;
    fail(source, m.str());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!p.position[i].allFinite()) {
      std::ostringstream m;
      m << "position of particle " << i << " is not finite (" << p.position[i].transpose() << ")";
      fail(source, m.str());
    }
  }
  check_per_particle(source, "radius (/particles/radius)", p.radius, n, true);
  for (std::size_t i = 0; i < n; ++i) {
    // Centres below the floor are impossible in a packing on it (a little overlap is not).
    if (p.position[i].z() < 0.0) {
      std::ostringstream m;
      m << "particle " << i << " has its centre below the floor (z = " << p.position[i].z() << ")";
      fail(source, m.str());
    }
  }
  if (p.forces) {
    check_per_particle(source, "/particles/weight", p.forces->weight, n, true);
    check_per_particle(source, "/particles/vdw_force_net", p.forces->vdw_net, n, false);
    check_per_particle(source, "/particles/vdw_force_sum", p.forces->vdw_sum, n, false);
    check_per_particle(source, "/particles/contact_force_net", p.forces->contact_net, n, false);
    check_per_particle(source, "/particles/contact_force_sum", p.forces->contact_sum, n, false);
  }
}

}  // namespace packstat

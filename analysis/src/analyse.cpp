#include "packstat/analyse.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "packstat/errors.hpp"
#include "packstat/geometry.hpp"
#include "packstat/porosity.hpp"

namespace packstat {

namespace {
// The bulk solid fraction that sets the free surface is measured between these margins,
// whatever the sample's: the surface is a property of the packing, not of the sample.
constexpr double kSurfaceBulkMargin = 2.0;  // d

void check_margin(const char* name, double v) {
  if (!(std::isfinite(v) && v >= 0.0)) {
    std::ostringstream m;
    m << "option " << name << ": must be a finite number >= 0, got " << v;
    throw InputError(m.str());
  }
}
void check_separation(const char* name, double c) {
  // Beyond 3 d a "neighbour" is no longer a contact; below 1 only overlapping pairs count.
  if (!(std::isfinite(c) && c >= 1.0 && c <= 3.0)) {
    std::ostringstream m;
    m << "option " << name << ": critical separation " << c << " is outside [1, 3]";
    throw InputError(m.str());
  }
}
}  // namespace

void check_options(const Options& o) {
  check_margin("--floor-margin-d", o.floor_margin_d);
  check_margin("--surface-margin-d", o.surface_margin_d);
  if (o.critical_separations.empty())
    throw InputError("option --critical-separations: the list is empty");
  for (double c : o.critical_separations) check_separation("--critical-separations", c);
  check_separation("--contact-separation", o.contact_separation);
}

Analysis analyse(const Packing& input, const Options& o) {
  check_options(o);
  Analysis a;
  a.options = o;
  const Packing p = in_diameter_units(input);
  a.n_particles = p.size();
  a.diameter_m = input.length_unit_m * mean_diameter(input);
  a.lx_d = p.lx;
  a.ly_d = p.ly;

  a.profile = solid_fraction_profile(p, o.profile_dz_d);
  a.surface = locate_free_surface(p, kSurfaceBulkMargin, kSurfaceBulkMargin, o.surface_window_d);
  a.region = sample_region(o.sample, p.lx, p.ly, a.surface.z, o.floor_margin_d, o.surface_margin_d);
  a.sample = particles_in(p, a.region);
  if (a.region.empty() || a.sample.empty()) {
    std::ostringstream m;
    m << "empty sample: the " << to_string(o.sample) << " between " << o.floor_margin_d
      << " d above the floor and " << o.surface_margin_d << " d below the free surface (z = "
      << a.surface.z << " d) holds no particle centres; the bed is too thin for these margins"
      << " (--floor-margin-d, --surface-margin-d)";
    throw InputError(m.str());
  }
  a.porosity = porosity(p, a.region);

  // Coordination for the sweep and the contact separation (one neighbour search).
  a.coordination_cs = o.critical_separations;
  a.coordination_cs.push_back(o.contact_separation);
  std::sort(a.coordination_cs.begin(), a.coordination_cs.end());
  a.coordination_cs.erase(std::unique(a.coordination_cs.begin(), a.coordination_cs.end()),
                          a.coordination_cs.end());
  const auto counts = coordination_numbers(p, a.coordination_cs);
  std::size_t contact_k = 0;
  for (std::size_t k = 0; k < a.coordination_cs.size(); ++k) {
    a.coordination.push_back(coordination_distribution(counts[k], a.sample, a.coordination_cs[k]));
    if (a.coordination_cs[k] == o.contact_separation) contact_k = k;
  }
  a.coordination_mean = a.coordination[contact_k].mean;

  RdfOptions ro;
  ro.dr = o.rdf_dr_d;
  ro.r_max = o.rdf_max_d;
  ro.edge_correction = o.rdf_edge_correction;
  // Equal spheres: the lowest centre height of a sphere on the floor is 1/2, the number
  // density 6 (1 − ε)/π d⁻³. Unequal: the smallest radius, and ⟨D³⟩ (in d³) for the mean
  // sphere volume (π/6) ⟨D³⟩.
  const bool equal = std::all_of(p.radius.begin(), p.radius.end(), [&](double r) { return r == p.radius[0]; });
  double mean_cube = 1.0, r_min = 0.5;
  if (!equal) {
    mean_cube = 0.0;
    for (double r : p.radius) mean_cube += 8.0 * r * r * r;
    mean_cube /= static_cast<double>(p.size());
    r_min = *std::min_element(p.radius.begin(), p.radius.end());
  }
  a.rdf_mean_cube = mean_cube;
  ro.domain_lo = r_min;
  ro.domain_hi = a.surface.z;
  a.rdf = radial_distribution(p, a.sample, equal ? 6.0 * (1.0 - a.porosity) / kPi
                                                 : 6.0 * (1.0 - a.porosity) / (kPi * mean_cube), ro);

  a.angles = contact_angles(p, a.sample, o.contact_separation);

  a.has_forces = o.forces && p.forces.has_value();
  if (a.has_forces) {
    a.force_ratios = force_ratios(p, a.sample);
    a.force_pdfs.push_back(log10_pdf("chi_v", a.force_ratios.chi_v));
    a.force_pdfs.push_back(log10_pdf("chi_v_prime", a.force_ratios.chi_v_prime));
    a.force_pdfs.push_back(log10_pdf("chi_c", a.force_ratios.chi_c));
    a.force_pdfs.push_back(log10_pdf("chi_c_prime", a.force_ratios.chi_c_prime));
  }

  a.network_region = central_sphere(p.lx, p.ly, o.floor_margin_d, a.surface.z - o.surface_margin_d);
  a.network = contact_network(p, a.network_region, o.contact_separation);

  for (SampleShape shape : {SampleShape::Slab, SampleShape::Sphere}) {
    for (double m : kSensitivityMargins) {
      const SampleRegion r = sample_region(shape, p.lx, p.ly, a.surface.z, m, m);
      const auto s = particles_in(p, r);
      SensitivityRow row{shape, m, m, s.size(), std::nan(""), std::nan("")};
      if (!s.empty()) {
        row.porosity = porosity(p, r);
        row.coordination_mean = coordination_distribution(counts[contact_k], s, o.contact_separation).mean;
      }
      a.sensitivity.push_back(row);
    }
  }

  a.size_classes = size_classes(p, a.sample, counts[contact_k]);
  std::vector<double> all(p.size()), in_sample;
  for (std::size_t i = 0; i < p.size(); ++i) all[i] = 2.0 * p.radius[i];
  for (int i : a.sample) in_sample.push_back(2.0 * p.radius[i]);
  if (const auto scene = requested_size_stats(p.size_distribution_yaml, p.length_unit_m)) a.sizes.push_back(*scene);
  a.sizes.push_back(size_stats("packing", all));
  a.sizes.push_back(size_stats("sample", in_sample));
  return a;
}

std::optional<SizeStats> requested_size_stats(const std::string& yaml, double unit_m) {
  // The block packsim writes: "  requested:" then "    key: value" lines (size_distribution.cpp).
  std::istringstream in(yaml);
  std::string line;
  bool inside = false, found = false;
  SizeStats s;
  s.population = "scene";
  s.d10 = s.d90 = std::nan("");
  while (std::getline(in, line)) {
    if (line == "  requested:") {
      inside = found = true;
      continue;
    }
    if (!inside) continue;
    if (line.rfind("    ", 0) != 0) break;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(4, colon - 4);
    char* end = nullptr;
    const double v = std::strtod(line.c_str() + colon + 1, &end);
    if (end == line.c_str() + colon + 1 || !std::isfinite(v)) continue;
    const double in_d = std::isfinite(unit_m) && unit_m > 0.0 ? v / unit_m : std::nan("");
    if (key == "min_m") s.d_min = in_d;
    else if (key == "max_m") s.d_max = in_d;
    else if (key == "median_m") s.d50 = in_d;
    else if (key == "number_mean_m") s.number_mean = in_d;
    else if (key == "sauter_mean_m") s.sauter_mean = in_d;
    else if (key == "geometric_std") s.geometric_std = v;
  }
  if (!found) return std::nullopt;
  return s;
}

}  // namespace packstat

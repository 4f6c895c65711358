#include "packstat/output.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <algorithm>
#include <stdexcept>

#include "packstat/errors.hpp"

namespace packstat {

namespace fs = std::filesystem;

std::string csv_number(double x) {
  if (std::isnan(x)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

namespace {

std::string c_label(double c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", c);
  return buf;
}

void write_file(const fs::path& path, const std::function<void(std::ostream&)>& body) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot create");
  body(out);
  out.flush();
  if (!out) throw std::runtime_error(path.string() + ": write failed (disk full?)");
}

const LogPdf* pdf_of(const Analysis& a, const std::string& q) {
  for (const auto& p : a.force_pdfs)
    if (p.quantity == q) return &p;
  return nullptr;
}

void write_all(const Analysis& a, const fs::path& dir) {
  const double nan = std::nan("");
  write_file(dir / "summary.csv", [&](std::ostream& o) {
    o << "n_particles,n_sample,sample,porosity,surface_z_d,diameter_m,coordination_mean";
    for (double c : a.options.critical_separations) o << ",coordination_mean_c" << c_label(c);
    o << ",chi_v_mean,chi_v_prime_mean,chi_c_mean,chi_c_prime_mean,log10_chi_v_mean,"
         "log10_chi_c_mean,log10_chi_v_prime_mean,log10_chi_c_prime_mean,n_zero_chi_v,"
         "n_zero_chi_v_prime,n_zero_chi_c,n_zero_chi_c_prime,floor_margin_d,surface_margin_d,"
         "contact_separation,bulk_solid_fraction_surface\n";
    o << a.n_particles << "," << a.sample.size() << "," << to_string(a.options.sample) << ","
      << csv_number(a.porosity) << "," << csv_number(a.surface.z) << ","
      << csv_number(a.diameter_m) << "," << csv_number(a.coordination_mean);
    for (double c : a.options.critical_separations)
      for (const auto& d : a.coordination)
        if (d.c == c) o << "," << csv_number(d.mean);
    const char* qs[] = {"chi_v", "chi_v_prime", "chi_c", "chi_c_prime"};
    for (const char* q : qs) o << "," << csv_number(a.has_forces ? pdf_of(a, q)->mean : nan);
    for (const char* q : {"chi_v", "chi_c", "chi_v_prime", "chi_c_prime"})
      o << "," << csv_number(a.has_forces ? pdf_of(a, q)->mean_log10 : nan);
    for (const char* q : qs) {
      o << ",";
      if (a.has_forces) o << pdf_of(a, q)->n_zero;
    }
    o << "," << csv_number(a.options.floor_margin_d) << "," << csv_number(a.options.surface_margin_d)
      << "," << csv_number(a.options.contact_separation) << ","
      << csv_number(a.surface.bulk_solid_fraction) << "\n";
  });
  write_file(dir / "porosity_profile.csv", [&](std::ostream& o) {
    o << "z_d,solid_fraction\n";
    for (std::size_t k = 0; k < a.profile.solid_fraction.size(); ++k)
      o << csv_number(a.profile.z(k)) << "," << csv_number(a.profile.solid_fraction[k]) << "\n";
  });
  write_file(dir / "rdf.csv", [&](std::ostream& o) {
    o << "r_d,g,n_within\n";
    for (std::size_t b = 0; b < a.rdf.r.size(); ++b)
      o << csv_number(a.rdf.r[b]) << "," << csv_number(a.rdf.g[b]) << ","
        << csv_number(a.rdf.n_within[b]) << "\n";
  });
  write_file(dir / "angles.csv", [&](std::ostream& o) {
    o << "theta_deg,pdf\n";
    for (std::size_t b = 0; b < a.angles.theta_deg.size(); ++b)
      o << csv_number(a.angles.theta_deg[b]) << "," << csv_number(a.angles.pdf[b]) << "\n";
  });
  write_file(dir / "coordination.csv", [&](std::ostream& o) {
    o << "c,coordination,count,fraction\n";
    std::size_t n_max = 0;
    for (const auto& d : a.coordination) n_max = std::max(n_max, d.count.size());
    for (const auto& d : a.coordination)
      for (std::size_t n = 0; n < n_max; ++n) {
        const double cnt = n < d.count.size() ? d.count[n] : 0.0;
        o << c_label(d.c) << "," << n << "," << csv_number(cnt) << ","
          << csv_number(d.n_ref ? cnt / d.n_ref : nan) << "\n";
      }
  });
  if (a.has_forces) {
    write_file(dir / "force_ratios.csv", [&](std::ostream& o) {
      const auto& f = a.force_ratios;
      o << "id,chi_v,chi_v_prime,chi_c,chi_c_prime\n";
      for (std::size_t k = 0; k < f.id.size(); ++k)
        o << f.id[k] << "," << csv_number(f.chi_v[k]) << "," << csv_number(f.chi_v_prime[k]) << ","
          << csv_number(f.chi_c[k]) << "," << csv_number(f.chi_c_prime[k]) << "\n";
    });
    write_file(dir / "force_ratio_pdf.csv", [&](std::ostream& o) {
      o << "quantity,log10_chi,pdf\n";
      for (const auto& p : a.force_pdfs)
        for (std::size_t b = 0; b < p.pdf.size(); ++b)
          o << p.quantity << "," << csv_number(p.log10_chi[b]) << "," << csv_number(p.pdf[b]) << "\n";
    });
  }
  write_file(dir / "contact_network.csv", [&](std::ostream& o) {
    o << "i,j,xi_d,yi_d,zi_d,xj_d,yj_d,zj_d\n";
    for (const auto& e : a.network)
      o << e.i << "," << e.j << "," << csv_number(e.xi.x()) << "," << csv_number(e.xi.y()) << ","
        << csv_number(e.xi.z()) << "," << csv_number(e.xj.x()) << "," << csv_number(e.xj.y())
        << "," << csv_number(e.xj.z()) << "\n";
  });
  write_file(dir / "size_classes.csv", [&](std::ostream& o) {
    o << "class,diameter_lo_d,diameter_hi_d,diameter_mean_d,n_packing,n_sample,coordination_mean\n";
    for (std::size_t k = 0; k < a.size_classes.size(); ++k) {
      const SizeClass& c = a.size_classes[k];
      o << k << "," << csv_number(c.diameter_lo) << "," << csv_number(c.diameter_hi) << ","
        << csv_number(c.diameter_mean) << "," << c.n_packing << "," << c.n_sample << ","
        << csv_number(c.coordination_mean) << "\n";
    }
  });
  write_file(dir / "size_distribution.csv", [&](std::ostream& o) {
    o << "population,n,d_min_d,d10_d,d50_d,d90_d,d_max_d,number_mean_d,sauter_mean_d,geometric_std\n";
    for (const SizeStats& z : a.sizes) {
      o << z.population << ",";
      if (z.population != "scene") o << z.n;
      o << "," << csv_number(z.d_min) << "," << csv_number(z.d10) << "," << csv_number(z.d50) << ","
        << csv_number(z.d90) << "," << csv_number(z.d_max) << "," << csv_number(z.number_mean) << ","
        << csv_number(z.sauter_mean) << "," << csv_number(z.geometric_std) << "\n";
    }
  });
  write_file(dir / "sample_sensitivity.csv", [&](std::ostream& o) {
    o << "sample,floor_margin_d,surface_margin_d,n_sample,porosity,coordination_mean\n";
    for (const auto& r : a.sensitivity)
      o << to_string(r.shape) << "," << csv_number(r.floor_margin_d) << ","
        << csv_number(r.surface_margin_d) << "," << r.n_sample << "," << csv_number(r.porosity)
        << "," << csv_number(r.coordination_mean) << "\n";
  });
}

}  // namespace

namespace {

const char* const kTables[] = {"summary.csv", "porosity_profile.csv", "rdf.csv", "angles.csv",
                               "coordination.csv", "force_ratios.csv", "force_ratio_pdf.csv",
                               "contact_network.csv", "sample_sensitivity.csv", "size_classes.csv",
                               "size_distribution.csv"};

fs::path without_trailing_slash(const std::string& s) {
  fs::path p(s);
  while (!p.empty() && !p.has_filename()) p = p.parent_path();  // "dir/"
  return p;
}

// An existing OUTDIR is replaced whole: only if it holds nothing but packstat's tables.
void check_replaceable(const fs::path& outdir) {
  std::error_code ec;
  if (!fs::exists(outdir, ec)) return;
  if (!fs::is_directory(outdir, ec))
    throw InputError("-o " + outdir.string() + ": is an existing file, not a folder; packstat replaces only "
                     "a folder of its own tables");
  for (const auto& e : fs::directory_iterator(outdir, ec)) {
    const std::string name = e.path().filename().string();
    if (std::find(std::begin(kTables), std::end(kTables), name) == std::end(kTables) || !e.is_regular_file(ec))
      throw InputError("-o " + outdir.string() + ": the folder holds " + name +
                       ", which packstat did not write; it replaces only a folder of its own tables "
                       "(choose another -o, or empty it)");
  }
}

}  // namespace

void check_output_folder(const std::string& outdir_in, const std::string& input) {
  const fs::path outdir = without_trailing_slash(outdir_in);
  if (outdir.empty()) throw InputError("-o: empty folder name");
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(fs::absolute(outdir), ec);
  const fs::path in = fs::weakly_canonical(fs::absolute(input), ec);
  // The input itself, or inside the folder that would be replaced.
  const auto [o_end, i_at] = std::mismatch(out.begin(), out.end(), in.begin(), in.end());
  if (o_end == out.end())
    throw InputError("-o " + outdir_in + ": " + (in == out ? "is" : "contains") + " the input " + input +
                     "; the tables must go to another folder");
  (void)i_at;
  check_replaceable(outdir);
}

void write_outputs(const Analysis& a, const std::string& outdir_in) {
  const fs::path outdir = without_trailing_slash(outdir_in);
  check_replaceable(outdir);
  const std::string pid = std::to_string(::getpid());
  const fs::path tmp = outdir.string() + ".tmp-" + pid;
  const fs::path old = outdir.string() + ".old-" + pid;
  std::error_code ec;
  if (outdir.has_parent_path()) fs::create_directories(outdir.parent_path());
  fs::remove_all(tmp, ec);
  try {
    fs::create_directory(tmp);
    write_all(a, tmp);
    const bool replacing = fs::exists(outdir);
    if (replacing) fs::rename(outdir, old);
    try {
      fs::rename(tmp, outdir);
    } catch (...) {
      if (replacing) fs::rename(old, outdir, ec);  // put the old one back
      throw;
    }
    if (replacing) fs::remove_all(old, ec);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    throw std::runtime_error(std::string("cannot write ") + outdir.string() + ": " + e.what());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace packstat

#include "packstat/cli.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "build_info.hpp"
#include "packstat/analyse.hpp"
#include "packstat/errors.hpp"
#include "packstat/generate.hpp"
#include "packstat/io.hpp"
#include "packstat/output.hpp"
#include "packstat/plausibility.hpp"

namespace packstat {

namespace {

const char* kUsage = R"(packstat: structure and force measures of a packing (Yang, Zou & Yu, PRE 62, 3900).

usage:
  packstat PACKING(.h5|.txt) -o OUTDIR [options]
  packstat bench [--sizes 1000,10000,100000] [--kind lattice|ballistic|both] [--seed S]
  packstat generate fcc|sc|lattice|ballistic OUT.txt [generate options]
  packstat --help | --version

analysis options (lengths in mean diameters d):
  -o, --output OUTDIR          folder for the tables (written whole or not at all; not the
                               input nor a folder holding it; an existing one is replaced
                               only if it holds nothing but packstat's tables)
  --sample slab|sphere         central sample (default slab)
  --floor-margin-d X           sample starts X d above the floor (default 2)
  --surface-margin-d X         sample ends X d below the free surface (default 2)
  --critical-separations LIST  c sweep for coordination, comma-separated
                               (default 1.001,1.002,1.005,1.01,1.02,1.05)
  --contact-separation C       contacts: centre distance < C (r_i + r_j) (default 1.005)
  --no-forces                  do not read the force datasets (structure only)
  --accept-modified            analyse a packing changed through HDF5 after packsim wrote it
                               (e.g. an attribute added with h5py), its datasets' data as
                               written; without it such a file is refused
  --no-rdf-edge-correction     normalise g(r) by full shells even where they leave the bed
  --quiet                      no summary on stdout

generate options:
  --cells NX,NY,NZ             fcc, sc: lattice cells (default 4,4,6)
  --shift-d X,Y                fcc, sc: lateral shift of the lattice (default 0,0)
  --n N                        lattice, ballistic: number of spheres (default 1024)
  --porosity E                 lattice: porosity (default 0.45)
  --box-d L                    ballistic: box side (default 10)
  --seed S                     lattice, ballistic (default 1)

Outputs and every definition: analysis/README.md; file layout: docs/interfaces.md.
Exit status: 0 done, 2 bad input (the message names it: also a damaged file, a box narrower
than a sphere, overlapping spheres, a packing too sparse for its size), 1 other failure.
)";

double parse_number(const std::string& opt, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw InputError("option " + opt + ": '" + s + "' is not a finite number");
  return v;
}

std::vector<double> parse_list(const std::string& opt, const std::string& s) {
  std::vector<double> out;
  std::size_t pos = 0;
  while (true) {
    const auto comma = s.find(',', pos);
    out.push_back(parse_number(opt, s.substr(pos, comma - pos)));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

std::uint64_t parse_count(const std::string& opt, const std::string& s) {
  const double v = parse_number(opt, s);
  if (v < 0 || v != std::floor(v) || v > 1e12)
    throw InputError("option " + opt + ": '" + s + "' is not a non-negative integer");
  return static_cast<std::uint64_t>(v);
}

// Walks the arguments: a flag's value is the next argument.
struct Args {
  const std::vector<std::string>& v;
  std::size_t k = 0;
  bool done() const { return k >= v.size(); }
  const std::string& next() { return v[k++]; }
  std::string value(const std::string& opt) {
    if (done()) throw InputError("option " + opt + " needs a value");
    return next();
  }
};

void print_summary(const Analysis& a, std::ostream& out) {
  out << std::setprecision(5);
  out << "particles " << a.n_particles << ", sample " << to_string(a.options.sample) << " ("
      << a.region.describe() << " d) with " << a.sample.size() << " reference particles\n";
  out << "free surface z = " << a.surface.z << " d (bulk solid fraction " << a.surface.bulk_solid_fraction
      << ", top of bed " << a.surface.top_z << " d)\n";
  out << "porosity " << a.porosity << ", mean coordination " << a.coordination_mean << " (c = "
      << a.options.contact_separation << ")\n";
  if (a.has_forces) {
    for (const auto& p : a.force_pdfs) {
      out << "mean " << p.quantity << " " << p.mean << ", mean log10 " << p.mean_log10;
      if (p.n_zero) out << " (" << p.n_zero << " particles with " << p.quantity << " = 0 left out of the log)";
      out << "\n";
    }
  }
}

int run_analysis(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
  Args args{argv};
  Options o;
  std::string input, outdir;
  bool quiet = false, accept_modified = false;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "-o" || a == "--output") {
      outdir = args.value(a);
    } else if (a == "--sample") {
      const std::string s = args.value(a);
      if (s == "slab") o.sample = SampleShape::Slab;
      else if (s == "sphere") o.sample = SampleShape::Sphere;
      else throw InputError("option --sample: '" + s + "' is neither slab nor sphere");
    } else if (a == "--floor-margin-d") {
      o.floor_margin_d = parse_number(a, args.value(a));
    } else if (a == "--surface-margin-d") {
      o.surface_margin_d = parse_number(a, args.value(a));
    } else if (a == "--critical-separations") {
      o.critical_separations = parse_list(a, args.value(a));
    } else if (a == "--contact-separation") {
      o.contact_separation = parse_number(a, args.value(a));
    } else if (a == "--no-forces") {
      o.forces = false;
    } else if (a == "--no-rdf-edge-correction") {
      o.rdf_edge_correction = false;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--accept-modified") {
      accept_modified = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option " + a + " (see packstat --help)");
    } else if (input.empty()) {
      input = a;
    } else {
      throw InputError("unexpected argument '" + a + "': one packing file at a time");
    }
  }
  if (input.empty()) throw InputError("no packing file given (see packstat --help)");
  if (outdir.empty()) throw InputError("no output folder given: -o OUTDIR");
  check_options(o);  // before reading a possibly large file
  check_output_folder(outdir, input);
  const Packing p = read_packing(input, o.forces, accept_modified);
  const auto dot = input.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : input.substr(dot);
  check_plausible(p, input, ext == ".h5" || ext == ".hdf5"
                                ? BoxNames{"attribute /box@length_x", "attribute /box@length_y"}
                                : BoxNames{"the box line's LX", "the box line's LY"});
  const Analysis a = analyse(p, o);
  check_porosity(a.porosity, input);
  write_outputs(a, outdir);
  if (!p.forces && o.forces)
    err << "packstat: note: " << input
        << " carries no forces (text packing): force_ratios.csv and force_ratio_pdf.csv are"
           " omitted and the chi columns of summary.csv are empty\n";
  if (!quiet) print_summary(a, out);
  return 0;
}

int run_bench(const std::vector<std::string>& argv, std::ostream& out) {
  Args args{argv};
  args.k = 1;
  std::vector<double> sizes{1e3, 1e4, 1e5};
  std::string kind = "both";
  std::uint64_t seed = 1;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "--sizes") sizes = parse_list(a, args.value(a));
    else if (a == "--kind") kind = args.value(a);
    else if (a == "--seed") seed = parse_count(a, args.value(a));
    else throw InputError("bench: unknown argument " + a);
  }
  if (kind != "lattice" && kind != "ballistic" && kind != "both")
    throw InputError("option --kind: '" + kind + "' is not lattice, ballistic or both");
  using clock = std::chrono::steady_clock;
  auto secs = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  const auto tmp = std::filesystem::temp_directory_path() / ("packstat-bench-" + std::to_string(::getpid()));
  out << "# packstat bench, one thread, " << build_info::compiler << ", " << build_info::build_type
      << "; default options; times in s\n";
  out << std::left << std::setw(10) << "kind" << std::setw(9) << "n" << std::setw(9) << "n_sample"
      << std::setw(10) << "porosity" << std::setw(8) << "N_mean" << std::setw(11) << "analyse_s"
      << std::setw(9) << "write_s" << "generate_s\n";
  for (const std::string k : {"lattice", "ballistic"}) {
    if (kind != "both" && kind != k) continue;
    for (double nd : sizes) {
      const auto n = static_cast<std::size_t>(nd);
      const auto t0 = clock::now();
      // Near-cubic beds: lattice at porosity 0.45; ballistic (porosity ≈ 0.85) in a box whose
      // height is about its width.
      Packing p = k == "lattice" ? jittered_lattice(n, 0.45, seed)
                                 : ballistic_deposition(n, std::cbrt(n * 0.5236 / 0.15), std::cbrt(n * 0.5236 / 0.15), seed);
      const auto t1 = clock::now();
      const Analysis a = analyse(p, Options{});
      const auto t2 = clock::now();
      write_outputs(a, tmp.string());
      const auto t3 = clock::now();
      std::filesystem::remove_all(tmp);
      out << std::left << std::setw(10) << k << std::setw(9) << p.size() << std::setw(9) << a.sample.size()
          << std::setw(10) << std::setprecision(4) << a.porosity << std::setw(8) << a.coordination_mean
          << std::setw(11) << std::setprecision(3) << secs(t1, t2) << std::setw(9) << secs(t2, t3)
          << secs(t0, t1) << "\n";
    }
  }
  return 0;
}

int run_generate(const std::vector<std::string>& argv, std::ostream& out) {
  Args args{argv};
  args.k = 1;
  if (args.done()) throw InputError("generate: give a kind: fcc, sc, lattice or ballistic");
  const std::string kind = args.next();
  if (args.done()) throw InputError("generate: give the output file");
  const std::string file = args.next();
  std::vector<double> cells{4, 4, 6}, shift{0, 0};
  std::uint64_t n = 1024, seed = 1;
  double porosity = 0.45, box = 10.0;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "--cells") cells = parse_list(a, args.value(a));
    else if (a == "--shift-d") shift = parse_list(a, args.value(a));
    else if (a == "--n") n = parse_count(a, args.value(a));
    else if (a == "--porosity") porosity = parse_number(a, args.value(a));
    else if (a == "--box-d") box = parse_number(a, args.value(a));
    else if (a == "--seed") seed = parse_count(a, args.value(a));
    else throw InputError("generate: unknown argument " + a);
  }
  if (cells.size() != 3 || cells[0] < 1 || cells[1] < 1 || cells[2] < 1)
    throw InputError("option --cells: give three positive integers NX,NY,NZ");
  if (shift.size() != 2) throw InputError("option --shift-d: give X,Y");
  std::ostringstream c;
  Packing p;
  if (kind == "fcc" || kind == "sc") {
    const int nx = static_cast<int>(cells[0]), ny = static_cast<int>(cells[1]), nz = static_cast<int>(cells[2]);
    p = kind == "fcc" ? fcc_lattice(nx, ny, nz, shift[0], shift[1]) : simple_cubic_lattice(nx, ny, nz, shift[0], shift[1]);
    c << (kind == "fcc" ? "FCC, cubic cell sqrt(2) d" : "simple cubic, spacing d") << ", " << nx << " x "
      << ny << " x " << nz << " cells, touching spheres of diameter 1, (001) layers from z = 0.5";
  } else if (kind == "lattice") {
    if (!(porosity > 0.26 && porosity < 1)) throw InputError("option --porosity: must lie in (0.26, 1)");
    p = jittered_lattice(n, porosity, seed);
    c << "jittered FCC lattice at porosity " << porosity << ", seed " << seed;
  } else if (kind == "ballistic") {
    if (!(box >= 1)) throw InputError("option --box-d: must be >= 1");
    p = ballistic_deposition(n, box, box, seed);
    c << "ballistic deposition with sticking, " << n << " spheres of diameter 1, box " << box << ", seed " << seed;
  } else {
    throw InputError("generate: unknown kind '" + kind + "' (fcc, sc, lattice, ballistic)");
  }
  c << "\nwritten by packstat generate " << build_info::version << " (" << build_info::git_revision << ")";
  write_text_packing(p, file, c.str());
  out << "wrote " << p.size() << " spheres to " << file << "\n";
  return 0;
}

}  // namespace

int cli_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.empty()) {
      err << kUsage;
      return 2;
    }
    if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      out << kUsage;
      return 0;
    }
    if (args[0] == "--version") {
      out << "packstat " << build_info::version << " (" << build_info::git_revision << ")\n";
      return 0;
    }
    if (args[0] == "bench") return run_bench(args, out);
    if (args[0] == "generate") return run_generate(args, out);
    return run_analysis(args, out, err);
  } catch (const InputError& e) {
    err << "packstat: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "packstat: failure: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace packstat

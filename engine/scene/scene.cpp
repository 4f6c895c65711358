// Scene parsing and validation: the key table, YAML reading, --set overrides, YAML emission.
#include "scene/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

namespace packsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Shortest %g text that reads back as the same double (for messages).
std::string short_text(double v) {
  char buf[64];
  if (v == std::floor(v) && std::fabs(v) < 1e4) {  // 10, not 1e+01
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  // 1e+05 -> 1e5, 1e-06 -> 1e-6
  std::string t = buf;
  const std::size_t e = t.find('e');
  if (e != std::string::npos) {
    std::string exponent = t.substr(e + 1);
    const bool negative = exponent[0] == '-';
    if (exponent[0] == '+' || negative) exponent.erase(0, 1);
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    t = t.substr(0, e + 1) + (negative ? "-" : "") + exponent;
  }
  return t;
}

// A closed or open interval; messages read "must be in [0, 0.5)" or "must be > 0".
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_closed = true, hi_closed = true;
  bool contains(double v) const {
    return (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
  }
  std::string text() const {
    if (hi == kInf) return std::string(lo_closed ? ">= " : "> ") + short_text(lo);
    if (lo == -kInf) return std::string(hi_closed ? "<= " : "< ") + short_text(hi);
    return std::string("in ") + (lo_closed ? "[" : "(") + short_text(lo) + ", " +
           short_text(hi) + (hi_closed ? "]" : ")");
  }
};
Range positive(double hi = kInf) { return {0.0, hi, false, true}; }
Range at_least(double lo, double hi = kInf) { return {lo, hi, true, true}; }

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw SceneError("scene: " + path + ": " + what);
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsNull()) return "null";
  std::ostringstream out;
  out << YAML::Dump(node);
  return out.str();
}

double read_real(const YAML::Node& node, const std::string& path, const Range& range) {
  if (!node.IsScalar()) fail(path, "expected a number, got " + scalar_text(node));
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v))
    fail(path, "expected a number, got '" + node.Scalar() + "'");
  if (!std::isfinite(v)) fail(path, "must be a finite number, got " + node.Scalar());
  if (!range.contains(v)) fail(path, "must be " + range.text() + ", got " + node.Scalar());
  return v;
}

std::int64_t read_integer(const YAML::Node& node, const std::string& path, double lo, double hi) {
  if (!node.IsScalar()) fail(path, "expected an integer, got " + scalar_text(node));
  long long v = 0;
  if (!YAML::convert<long long>::decode(node, v))
    fail(path, "expected an integer, got '" + node.Scalar() + "'");
  if (v < lo || v > hi)
    fail(path, "must be in [" + std::to_string(static_cast<long long>(lo)) + ", " +
                   std::to_string(static_cast<long long>(hi)) + "], got " + node.Scalar());
  return v;
}

bool read_bool(const YAML::Node& node, const std::string& path) {
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v))
    fail(path, "expected true or false, got '" + scalar_text(node) + "'");
  return v;
}

// Control bytes as '?', so a message about a binary file stays one readable line.
std::string printable(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return s;
}

bool is_auto(const YAML::Node& node) { return node.IsScalar() && node.Scalar() == "auto"; }

// One leaf key: how to read it into a Scene and how to write it back as a YAML node, and
// what it is (the values it takes, its unit, one line of meaning: `packsim keys` prints them,
// and engine/README.md's key table is that output).
struct Field {
  std::string path;
  std::function<void(Scene&, const YAML::Node&, const std::string&)> read;
  std::function<YAML::Node(const Scene&)> write;
  std::string values{}, unit{}, doc{};
};

// A field with its unit ("" for none) and meaning; `values` for the fields written out by
// hand (the helpers below fill it from their range or choices).
Field doc(Field f, const char* unit, const char* meaning, const char* values = nullptr) {
  f.unit = unit;
  f.doc = meaning;
  if (values) f.values = values;
  return f;
}

// "[0, 0.5)", "> 0": a Range as the key table writes it.
std::string values_text(const std::string& range_text) {
  return range_text.rfind("in ", 0) == 0 ? range_text.substr(3) : range_text;
}

YAML::Node real_node(double v) { return YAML::Node(format_double(v)); }

template <class Get>
Field real(const char* path, Get get, Range range) {
  return {path,
          [get, range](Scene& s, const YAML::Node& n, const std::string& p) {
            get(s) = read_real(n, p, range);
          },
          [get](const Scene& s) { return real_node(get(const_cast<Scene&>(s))); },
          values_text(range.text())};
}

template <class Get>
Field real_or_auto(const char* path, Get get, Range range) {
  return {path,
          [get, range](Scene& s, const YAML::Node& n, const std::string& p) {
            if (is_auto(n)) {
              get(s).reset();
            } else {
              if (n.IsScalar()) {
                double v = 0.0;
                if (!YAML::convert<double>::decode(n, v))
                  fail(p, "expected a number or auto, got '" + n.Scalar() + "'");
              }
              get(s) = read_real(n, p, range);
            }
          },
          [get](const Scene& s) {
            const auto& v = get(const_cast<Scene&>(s));
            return v ? real_node(*v) : YAML::Node("auto");
          },
          "auto or " + values_text(range.text())};
}

template <class Get>
Field integer(const char* path, Get get, double lo, double hi) {
  return {path,
          [get, lo, hi](Scene& s, const YAML::Node& n, const std::string& p) {
            using T = std::remove_reference_t<decltype(get(s))>;
            get(s) = static_cast<T>(read_integer(n, p, lo, hi));
          },
          [get](const Scene& s) { return YAML::Node(std::to_string(get(const_cast<Scene&>(s)))); },
          "[" + short_text(lo) + ", " + short_text(hi) + "], integer"};
}

template <class Get>
Field boolean(const char* path, Get get) {
  return {path,
          [get](Scene& s, const YAML::Node& n, const std::string& p) { get(s) = read_bool(n, p); },
          [get](const Scene& s) { return YAML::Node(get(const_cast<Scene&>(s)) ? "true" : "false"); },
          "true | false"};
}

std::string join_options(const std::vector<std::string>& options) {
  std::string all;
  for (const auto& o : options) all += (all.empty() ? "" : " | ") + o;
  return all;
}

template <class Get>
Field choice(const char* path, Get get, std::vector<std::string> options) {
  return {path,
          [get, options](Scene& s, const YAML::Node& n, const std::string& p) {
            const std::string all = join_options(options);
            if (!n.IsScalar()) fail(p, "expected one of " + all + ", got " + scalar_text(n));
            for (const auto& o : options)
              if (n.Scalar() == o) {
                get(s) = o;
                return;
              }
            fail(p, "expected one of " + all + ", got '" + n.Scalar() + "'");
          },
          [get](const Scene& s) { return YAML::Node(get(const_cast<Scene&>(s))); },
          join_options(options)};
}

// A key whose value names one of an enum's values: one table of names for reading, the
// message and writing.
template <class E, class Get>
Field enum_choice(const char* path, Get get, std::vector<std::pair<std::string, E>> names) {
  std::vector<std::string> options;
  for (const auto& entry : names) options.push_back(entry.first);
  return {path,
          [get, names, options](Scene& s, const YAML::Node& n, const std::string& p) {
            std::string v;
            choice("", [&v](Scene&) -> std::string& { return v; }, options).read(s, n, p);
            for (const auto& [name, value] : names)
              if (name == v) get(s) = value;
          },
          [get, names](const Scene& s) {
            for (const auto& [name, value] : names)
              if (value == get(const_cast<Scene&>(s))) return YAML::Node(name);
            return YAML::Node("?");
          },
          join_options(options)};
}

// A list of reals, each in `range`, at least one.
template <class Get>
Field real_list(const char* path, Get get, Range range) {
  return {path,
          [get, range](Scene& s, const YAML::Node& n, const std::string& p) {
            if (!n.IsSequence()) fail(p, "expected a list of numbers, got " + scalar_text(n));
            if (n.size() == 0) fail(p, "the list is empty");
            auto& list = get(s);
            list.clear();
            for (std::size_t k = 0; k < n.size(); ++k)
              list.push_back(read_real(n[k], p + "[" + std::to_string(k) + "]", range));
          },
          [get](const Scene& s) {
            YAML::Node list(YAML::NodeType::Sequence);
            for (double v : get(const_cast<Scene&>(s))) list.push_back(real_node(v));
            list.SetStyle(YAML::EmitterStyle::Flow);
            return list;
          },
          "list, each " + range.text()};
}

#define PACKSIM_REF(expr) [](Scene& s) -> decltype(auto) { return (s.expr); }

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> f;
    f.push_back(doc(real("material.density_kg_m3", PACKSIM_REF(material.density_kg_m3), positive(1e5)),
                    "kg m⁻³", "ρ"));
    f.push_back(doc(real("material.youngs_modulus_pa", PACKSIM_REF(material.youngs_modulus_pa), positive(1e13)),
                    "Pa", "Y; E = Y/(1 − σ²) in Eq. 5"));
    f.push_back(doc(real("material.poisson_ratio", PACKSIM_REF(material.poisson_ratio), {0.0, 0.5, true, false}),
                    "", "σ"));
    f.push_back(doc(real("material.sliding_friction", PACKSIM_REF(material.sliding_friction), at_least(0.0, 10.0)),
                    "", "μ (Eq. 6)"));
    f.push_back(doc(real("material.rolling_friction", PACKSIM_REF(material.rolling_friction), at_least(0.0, 1.0)),
                    "", "μ_r; torque arm μ_r R_i (Eq. 7)"));
    f.push_back(doc(real("material.normal_damping_s", PACKSIM_REF(material.normal_damping_s), at_least(0.0, 1.0)),
                    "s", "γ_n (Eq. 5)"));
    f.push_back(doc(real("material.hamaker_j", PACKSIM_REF(material.hamaker_j), at_least(0.0, 1e-15)),
                    "J", "H_a (Eq. 8)"));
    f.push_back(doc(real("material.min_separation_m", PACKSIM_REF(material.min_separation_m), positive(1e-6)),
                    "m", "h_min: F_v is held at its h_min value below it"));
    f.push_back(doc(real("particles.diameter_m", PACKSIM_REF(diameter_m), {1e-9, 1.0, true, true}),
                    "m", "d"));
    f.push_back(doc(integer("particles.count", PACKSIM_REF(count), 1, 1e7),
                    "", "N"));
    f.push_back(doc(enum_choice<SizeDistribution>("particles.size_distribution", PACKSIM_REF(size_distribution),
                                              {{"monosized", SizeDistribution::monosized},
                                               {"lognormal", SizeDistribution::lognormal},
                                               {"discrete", SizeDistribution::discrete}}),
                    "", "*added*: every diameter d; a lognormal of median d; or the list "
                    "`particles.discrete.*` (\"Size distributions\")"));
    f.push_back(doc(real("particles.lognormal.geometric_std", PACKSIM_REF(lognormal_geometric_std), at_least(1.0, 10.0)),
                    "", "*added*, lognormal only: σ_g = exp(standard deviation of ln D); 1 = monosized"));
    f.push_back(doc({"particles.lognormal.truncation_std",
                     [](Scene& s, const YAML::Node& n, const std::string& p) {
                       const double t = read_real(n, p, {-kInf, 10.0, false, true});
                       if (!(t > 0.0))
                         fail(p, "a truncation at " + n.Scalar() + " standard deviations leaves no sizes "
                                 "but the median; must be in (0, 10] (or particles.size_distribution: monosized)");
                       s.lognormal_truncation_std = t;
                     },
                     [](const Scene& s) { return real_node(s.lognormal_truncation_std); }},
                    "", "*added*, lognormal only: sizes are drawn within d σ_g^(±t)", "(0, 10]"));
    f.push_back(doc(real_list("particles.discrete.diameter_ratios", PACKSIM_REF(discrete_diameter_ratios),
                              positive(1e3)),
                    "d", "*added*, discrete only: the diameters D_k / d, all different"));
    f.push_back(doc(real_list("particles.discrete.number_fractions", PACKSIM_REF(discrete_number_fractions),
                              at_least(0.0, 1.0)),
                    "", "*added*, discrete only: the number fraction of each diameter, summing to 1; "
                    "each class gets round(f_k N) particles (largest remainders)"));
    f.push_back(doc(real("box.width_diameters", PACKSIM_REF(width_diameters), {0.0, 1e4, false, true}),
                    "d", "L = width × d, periodic in x and y; must exceed twice the neighbour reach"));
    f.push_back(doc(boolean("box.floor", PACKSIM_REF(floor)),
                    "", "flat floor at z = 0 with the particles' material"));
    f.push_back(doc(real("initial.porosity", PACKSIM_REF(initial_porosity), {0.5, 1.0, true, false}),
                    "", "random loose column, height N(π/6)d³/((1 − ε)L²)"));
    f.push_back(doc(real("initial.random_speed_m_s", PACKSIM_REF(initial_random_speed_m_s), at_least(0.0, 100.0)),
                    "m/s", "*added*: each particle starts at this speed in a random direction (its own random "
                    "stream: the positions of a seed do not change); the paper starts at rest"));
    f.push_back(doc(boolean("forces.gravity", PACKSIM_REF(gravity)),
                    "", "m g along −z"));
    f.push_back(doc(real("forces.gravity_m_s2", PACKSIM_REF(gravity_m_s2), positive(1e4)),
                    "m s⁻²", "g; also the scale of the end criterion and of the weight when gravity is off"));
    f.push_back(doc(boolean("forces.particle.normal", PACKSIM_REF(particle.normal)),
                    "", "Eq. 5 between particles"));
    f.push_back(doc(boolean("forces.particle.tangential", PACKSIM_REF(particle.tangential)),
                    "", "Eq. 6 between particles (needs normal)"));
    f.push_back(doc(boolean("forces.particle.rolling", PACKSIM_REF(particle.rolling)),
                    "", "Eq. 7 between particles (needs normal)"));
    f.push_back(doc(boolean("forces.particle.van_der_waals", PACKSIM_REF(particle.van_der_waals)),
                    "", "Eq. 8 between particles"));
    f.push_back(doc(boolean("forces.floor.normal", PACKSIM_REF(floor_forces.normal)),
                    "", "Eq. 5 between a particle and the floor"));
    f.push_back(doc(boolean("forces.floor.tangential", PACKSIM_REF(floor_forces.tangential)),
                    "", "Eq. 6 between a particle and the floor (needs normal)"));
    f.push_back(doc(boolean("forces.floor.rolling", PACKSIM_REF(floor_forces.rolling)),
                    "", "Eq. 7 between a particle and the floor (needs normal)"));
    f.push_back(doc(boolean("forces.floor.van_der_waals", PACKSIM_REF(floor_forces.van_der_waals)),
                    "", "Eq. 8 between a particle and the floor"));
    f.push_back(doc(enum_choice<bool>("forces.dashpot_tension", PACKSIM_REF(dashpot_clip), {{"allow", false}, {"clip", true}}),
                    "", "allow: Eq. 5 as printed (the dashpot may pull); clip: F_n ≥ 0"));
    f.push_back(doc(enum_choice<TangentialLaw>("forces.tangential_law", PACKSIM_REF(tangential_law),
                                           {{"partial_slip", TangentialLaw::partial_slip},
                                            {"linear_spring", TangentialLaw::linear_spring}}),
                    "", "*added*: Eq. 6, or a linear spring of Eq. 6's initial stiffness 2(1−σ)/(2−σ) "
                    "E√(R̄ξ_n) capped at μ|F_n| (the common DEM history spring)"));
    f.push_back(doc(enum_choice<NormalLaw>("forces.normal_law", PACKSIM_REF(normal_law),
                                       {{"hertz", NormalLaw::hertz}, {"linear", NormalLaw::linear},
                                        {"dmt", NormalLaw::dmt}}),
                    "", "*added*: Eq. 5, or the linear spring–dashpot F_n = k_n ξ_n − c_n (v·n̂) of DEM "
                    "codes (`forces/linear_normal.hpp`; explicit scheme only), or `dmt`: Eq. 5 plus a "
                    "constant pull-off H_a R̄/(6 h_min²) in contact, no force apart (`forces/dmt_normal.hpp`; "
                    "explicit scheme only, van der Waals off)"));
    f.push_back(doc(real("forces.linear_normal.stiffness_n_m", PACKSIM_REF(linear_normal_stiffness_n_m), positive(1e15)),
                    "N/m", "*added*: k_n of `normal_law: linear` (the time step follows it: √(m*/k_n))"));
    f.push_back(doc(real("forces.linear_normal.damping_n_s_m", PACKSIM_REF(linear_normal_damping_n_s_m), at_least(0.0, 1e6)),
                    "N s/m", "*added*: c_n of `normal_law: linear`; restitution exp(−πζ/√(1−ζ²)), ζ = c_n/(2√(m* "
                    "k_n))"));
    f.push_back(doc(enum_choice<FrictionLoad>("forces.friction_load", PACKSIM_REF(friction_load),
                                          {{"eq5", FrictionLoad::eq5},
                                           {"elastic", FrictionLoad::elastic},
                                           {"elastic_plus_vdw", FrictionLoad::elastic_plus_vdw},
                                           {"net", FrictionLoad::net}}),
                    "", "*added*: the |F_n| of Eqs. 6–7: the Eq. 5 total as printed, its elastic part, "
                    "elastic + |F_v| (adhesive contact models), or the net normal force with van der "
                    "Waals (`forces/friction_load.hpp`)"));
    f.push_back(doc(real_or_auto("van_der_waals.cutoff_gap_m", PACKSIM_REF(vdw_cutoff_gap_m), at_least(0.0, 1.0)),
                    "m", "gap beyond which F_v = 0 (pairs and floor)"));
    f.push_back(doc(real("van_der_waals.cutoff_force_tolerance", PACKSIM_REF(vdw_cutoff_force_tolerance), positive(1.0)),
                    "", "auto cut-off: the gap where the equal-sphere Eq. 8 falls to tol × m g"));
    f.push_back(doc(integer("van_der_waals.far_update_interval_steps", PACKSIM_REF(vdw_far_interval_steps), 1, 1e6),
                    "steps", "*added*: far pairs' Eq. 8 re-evaluated every this many steps and held between; 1 = "
                    "every step (exact). Changes the physics (\"Far pairs held for K steps\")"));
    f.push_back(doc(real_or_auto("time_step.value_s", PACKSIM_REF(time_step_s), positive(1.0)),
                    "s", "auto: see \"Time step\""));
    f.push_back(doc(real("time_step.safety_factor", PACKSIM_REF(safety_factor), positive(1.0)),
                    "", "multiplies the elastic limits"));
    f.push_back(doc(real("time_step.max_overlap_fraction", PACKSIM_REF(max_overlap_fraction), positive(1.0)),
                    "R", "*added*: instability guard (\"Guards\")"));
    f.push_back(doc(enum_choice<IntegratorScheme>("integrator.scheme", PACKSIM_REF(scheme),
                                              {{"explicit", IntegratorScheme::explicit_dashpot},
                                               {"implicit_dashpot", IntegratorScheme::implicit_dashpot}}),
                    "", "explicit: the paper's velocity Verlet; implicit_dashpot: the normal dashpot as "
                    "backward-Euler impulses, stable at any step"));
    f.push_back(doc(enum_choice<ContactVelocity>("integrator.contact_velocity", PACKSIM_REF(contact_velocity),
                                             {{"predicted", ContactVelocity::predicted},
                                              {"half_step", ContactVelocity::half_step},
                                              {"predicted_with_dashpot", ContactVelocity::predicted_with_dashpot}}),
                    "", "*added*: the velocity the contacts see (\"Integrator\"); predicted_with_dashpot: "
                    "the prediction includes the first half step's dashpot impulses (implicit_dashpot; "
                    "the same as predicted in the explicit scheme)"));
    f.push_back(doc(real("integrator.dashpot_tolerance", PACKSIM_REF(dashpot_tolerance), positive(1.0)),
                    "", "*added*, implicit_dashpot only: the solve stops when a pass's largest velocity "
                    "correction is below this times the first pass's (at most 50 passes)"));
    f.push_back(doc(enum_choice<DashpotSolver>("integrator.dashpot_solver", PACKSIM_REF(dashpot_solver),
                                           {{"gauss_seidel", DashpotSolver::gauss_seidel},
                                            {"conjugate_gradient", DashpotSolver::conjugate_gradient}}),
                    "", "*added*, implicit_dashpot only; conjugate_gradient is refused with "
                    "`forces.dashpot_tension: clip`"));
    f.push_back(doc(boolean("integrator.dashpot_warm_start", PACKSIM_REF(dashpot_warm_start)),
                    "", "*added*, conjugate_gradient only: each solve starts from the previous impulses "
                    "(false: from zero)"));
    f.push_back(doc(real("neighbour.skin_diameters", PACKSIM_REF(skin_diameters), {0.0, 2.0, false, true}),
                    "d", "Verlet skin"));
    f.push_back(doc(real_or_auto("end.window_s", PACKSIM_REF(window_s), positive(1e6)),
                    "s", "auto = `end.window_sqrt_d_over_g` × √(d/g)"));
    f.push_back(doc(real("end.window_sqrt_d_over_g", PACKSIM_REF(window_sqrt_d_over_g), positive(1e6)),
                    "√(d/g)", "*added*: the auto window's length; a shorter window ends a settled run "
                    "sooner (keep displacement tolerance / window, the creep speed it allows)"));
    f.push_back(doc(real("end.displacement_tolerance_diameters", PACKSIM_REF(displacement_tolerance_diameters), positive(1e3)),
                    "d", "max displacement of any particle over a window"));
    f.push_back(doc(real("end.speed_tolerance", PACKSIM_REF(speed_tolerance), positive(1e3)),
                    "√(g d)", "max speed at the window's end"));
    f.push_back(doc(real("end.max_time_s", PACKSIM_REF(max_time_s), positive(1e6)),
                    "s", "cap on simulated time"));
    f.push_back(doc({"output.snapshot_times_s",
                 [](Scene& s, const YAML::Node& n, const std::string& p) {
                   if (!n.IsSequence()) fail(p, "expected a list of times, got " + scalar_text(n));
                   s.snapshot_times_s.clear();
                   for (std::size_t k = 0; k < n.size(); ++k)
                     s.snapshot_times_s.push_back(
                         read_real(n[k], p + "[" + std::to_string(k) + "]", at_least(0.0)));
                   for (std::size_t k = 1; k < s.snapshot_times_s.size(); ++k)
                     if (s.snapshot_times_s[k] < s.snapshot_times_s[k - 1])
                       fail(p, "times must be in increasing order");
                 },
                 [](const Scene& s) {
                   YAML::Node list(YAML::NodeType::Sequence);
                   for (double t : s.snapshot_times_s) list.push_back(real_node(t));
                   list.SetStyle(YAML::EmitterStyle::Flow);
                   return list;
                 }},
                    "s", "positions and radii stored at these times",
                    "each ≥ 0, increasing"));
    f.push_back(doc(real_or_auto("output.timeseries_interval_s", PACKSIM_REF(timeseries_interval_s), positive(1e6)),
                    "s", "auto = window/20"));
    f.push_back(doc(integer("run.seed", PACKSIM_REF(seed), 0, 9.0e18),
                    "", "std::mt19937_64 seed of the initial column"));
    f.push_back(doc(integer("run.threads", PACKSIM_REF(threads), 1, 1024),
                    "", "OpenMP threads (`--threads` overrides)"));
    f.push_back(doc(real("run.progress_interval_wall_s", PACKSIM_REF(progress_interval_wall_s), positive(1e6)),
                    "s", "progress line interval"));
    f.push_back(doc(real("run.checkpoint_interval_wall_s", PACKSIM_REF(checkpoint_interval_wall_s), at_least(0.0, 1e6)),
                    "s", "wall time between checkpoints (`OUT.h5.ckpt`); 0 = none periodic (a signal still "
                    "writes one)"));
    f.push_back(doc(boolean("run.allow_huge", PACKSIM_REF(allow_huge)),
                    "", "skip the resource guard"));
    return f;
  }();
  return table;
}
#undef PACKSIM_REF

const Field* find_field(const std::string& path) {
  for (const auto& f : fields())
    if (f.path == path) return &f;
  return nullptr;
}

bool is_section(const std::string& path) {
  const std::string prefix = path + ".";
  for (const auto& f : fields())
    if (f.path.compare(0, prefix.size(), prefix) == 0) return true;
  return false;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

// Walks a mapping: every key must be a known section or leaf.
void read_map(Scene& scene, const YAML::Node& map, const std::string& prefix) {
  std::vector<std::string> seen;  // YAML forbids duplicate keys; yaml-cpp keeps them all
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(prefix.empty() ? "(top level)" : prefix, "keys must be plain names");
    const std::string key = kv.first.Scalar();
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) fail(path, "key given twice");
    seen.push_back(key);
    if (const Field* f = find_field(path)) {
      if (kv.second.IsMap()) fail(path, "expected a value, got a mapping");
      f->read(scene, kv.second, path);
    } else if (is_section(path)) {
      // `section: ~` (or nothing) is refused like `section: 5`: an empty section is more
      // likely a deleted block than a request for defaults, which `section: {}` states.
      if (!kv.second.IsMap())
        fail(path, "expected a mapping of keys, got '" + scalar_text(kv.second) + "'" +
                       (kv.second.IsNull() ? " (write " + path + ": {} for its defaults)" : ""));
      read_map(scene, kv.second, path);
    } else {
      fail(path, "unknown key");
    }
  }
}

// Sets root[a][b]... = value, creating mappings on the way (yaml-cpp nodes are handles).
void set_path(YAML::Node node, const std::vector<std::string>& parts, std::size_t k, const YAML::Node& value) {
  if (k + 1 == parts.size()) {
    node[parts[k]] = value;
    return;
  }
  if (!node[parts[k]].IsMap()) node[parts[k]] = YAML::Node(YAML::NodeType::Map);
  set_path(node[parts[k]], parts, k + 1, value);
}

}  // namespace

std::string format_double(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buf[64];
  const double a = std::fabs(value);
  if (a == 0.0 || (a >= 1e-4 && a < 1e7)) {  // plain decimals where they stay short
    for (int digits = 0; digits <= 17; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*f", digits, value);
      if (std::strtod(buf, nullptr) == value) break;
    }
  }
  if (!(a == 0.0 || (a >= 1e-4 && a < 1e7)) || std::strtod(buf, nullptr) != value) {
    for (int precision = 1; precision <= 17; ++precision) {
      std::snprintf(buf, sizeof buf, "%.*g", precision, value);
      if (std::strtod(buf, nullptr) == value) break;
    }
  }
  std::string s = buf;
  // Keep it a YAML float (and visibly a real): 1024 -> 1024.0, 1e-05 stays.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::vector<SceneKey> scene_keys() {
  const Scene defaults;
  std::vector<SceneKey> keys;
  for (const Field& f : fields()) {
    YAML::Emitter out;
    out << YAML::Flow << f.write(defaults);
    std::string shown = out.c_str();  // YAML's 1e+07 as 1e7, as the values column writes it
    char* end = nullptr;
    const double x = std::strtod(shown.c_str(), &end);
    if (shown.find('e') != std::string::npos && end != shown.c_str() && *end == '\0') shown = short_text(x);
    keys.push_back({f.path, f.unit, shown, f.values, f.doc});
  }
  return keys;
}

Override parse_override(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set " + argument + ": expected key.path=value");
  return {argument.substr(0, eq), argument.substr(eq + 1)};
}

namespace {
// Documents in a YAML text that hold content, found from their markers: a line "---" or
// "..." ends the content before it (comments, blank lines and directives are no content).
int count_documents(const std::string& text) {
  int documents = 0;
  bool in_content = false;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const bool marker = (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (marker) {
      in_content = false;
    } else if (first != std::string::npos && line[first] != '#' && line[0] != '%' && !in_content) {
      in_content = true;
      ++documents;
    }
  }
  return documents;
}
}  // namespace

Scene parse_scene(const std::string& yaml_text, const std::vector<Override>& overrides,
                  const std::string& source) {
  YAML::Node root;
  try {
    // YAML::Load would silently take the first of several documents; YAML::LoadAll loops
    // for ever on some malformed input (yaml-cpp 0.7, found by fuzz_scene_parser), so a
    // second document is found from its marker: "---" or "..." at the start of a line after
    // the first document's content.
    if (const int documents = count_documents(yaml_text); documents > 1)
      throw SceneError(source + ": holds " + std::to_string(documents) +
                       " YAML documents (separated by ---); a scene is one document");
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw SceneError(source + ": not valid YAML: " + printable(e.what()));
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw SceneError(source + ": expected a mapping of sections at the top level");

  Scene scene;
  scene.given_yaml = yaml_text;
  for (const auto& [path, text] : overrides) {
    if (!find_field(path)) {
      throw SceneError("--set " + path + ": " +
                       (is_section(path) ? "is a section, not a key" : "unknown key"));
    }
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw SceneError("--set " + path + ": value '" + text + "' is not valid YAML");
    }
    set_path(root, split_path(path), 0, value);
    scene.given_yaml += "\n# --set " + path + "=" + text;
  }
  try {
    read_map(scene, root, "");
  } catch (const YAML::Exception& e) {
    throw SceneError(source + ": " + e.what());
  }
  return scene;
}

Scene load_scene(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SceneError(path + ": is a directory, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot read the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path + ": cannot read the scene file");
  // A file with no keys at all is more likely truncated or the wrong file than a request for
  // every default; `{}` asks for the defaults explicitly.
  bool blank = true;
  try {
    blank = YAML::Load(text.str()).IsNull();
  } catch (const YAML::Exception&) {
    blank = false;  // parse_scene reports it
  }
  if (blank) throw SceneError(path + ": the scene file is empty (write {} for the paper scene's defaults)");
  return parse_scene(text.str(), overrides, path);
}

std::string scene_to_yaml(const Scene& scene) {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& f : fields()) set_path(root, split_path(f.path), 0, f.write(scene));
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace packsim

// Scene parsing and validation: the key table, YAML reading, --set overrides, YAML emission.
#include "scene.hpp"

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
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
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

// One leaf key: how to read it into a Scene and how to write it back as a YAML node.
struct Field {
  std::string path;
  std::function<void(Scene&, const YAML::Node&, const std::string&)> read;
  std::function<YAML::Node(const Scene&)> write;
};

YAML::Node real_node(double v) { return YAML::Node(format_double(v)); }

template <class Get>
Field real(const char* path, Get get, Range range) {
  return {path,
          [get, range](Scene& s, const YAML::Node& n, const std::string& p) {
            get(s) = read_real(n, p, range);
          },
          [get](const Scene& s) { return real_node(get(const_cast<Scene&>(s))); }};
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
          }};
}

template <class Get>
Field boolean(const char* path, Get get) {
  return {path,
          [get](Scene& s, const YAML::Node& n, const std::string& p) { get(s) = read_bool(n, p); },
          [get](const Scene& s) { return YAML::Node(get(const_cast<Scene&>(s)) ? "true" : "false"); }};
}

template <class Get>
Field choice(const char* path, Get get, std::vector<std::string> options) {
  return {path,
          [get, options](Scene& s, const YAML::Node& n, const std::string& p) {
            std::string all;
            for (const auto& o : options) all += (all.empty() ? "" : " | ") + o;
            if (!n.IsScalar()) fail(p, "expected one of " + all + ", got " + scalar_text(n));
            for (const auto& o : options)
              if (n.Scalar() == o) {
                get(s) = o;
                return;
              }
            fail(p, "expected one of " + all + ", got '" + n.Scalar() + "'");
          },
          [get](const Scene& s) { return YAML::Node(get(const_cast<Scene&>(s))); }};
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
          }};
}

#define PACKSIM_REF(expr) [](Scene& s) -> decltype(auto) { return (s.expr); }

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> f;
    f.push_back(real("material.density_kg_m3", PACKSIM_REF(material.density_kg_m3), positive(1e5)));
    f.push_back(real("material.youngs_modulus_pa", PACKSIM_REF(material.youngs_modulus_pa), positive(1e13)));
    f.push_back(real("material.poisson_ratio", PACKSIM_REF(material.poisson_ratio), {0.0, 0.5, true, false}));
    f.push_back(real("material.sliding_friction", PACKSIM_REF(material.sliding_friction), at_least(0.0, 10.0)));
    f.push_back(real("material.rolling_friction", PACKSIM_REF(material.rolling_friction), at_least(0.0, 1.0)));
    f.push_back(real("material.normal_damping_s", PACKSIM_REF(material.normal_damping_s), at_least(0.0, 1.0)));
    f.push_back(real("material.hamaker_j", PACKSIM_REF(material.hamaker_j), at_least(0.0, 1e-15)));
    f.push_back(real("material.min_separation_m", PACKSIM_REF(material.min_separation_m), positive(1e-6)));
    f.push_back(real("particles.diameter_m", PACKSIM_REF(diameter_m), {1e-9, 1.0, true, true}));
    f.push_back({"particles.count",
                 [](Scene& s, const YAML::Node& n, const std::string& p) {
                   s.count = read_integer(n, p, 1, 1e7);
                 },
                 [](const Scene& s) { return YAML::Node(std::to_string(s.count)); }});
    f.push_back(real("box.width_diameters", PACKSIM_REF(width_diameters), {0.0, 1e4, false, true}));
    f.push_back(boolean("box.floor", PACKSIM_REF(floor)));
    f.push_back(real("initial.porosity", PACKSIM_REF(initial_porosity), {0.5, 1.0, true, false}));
    f.push_back(real("initial.random_speed_m_s", PACKSIM_REF(initial_random_speed_m_s), at_least(0.0, 100.0)));
    f.push_back(boolean("forces.gravity", PACKSIM_REF(gravity)));
    f.push_back(real("forces.gravity_m_s2", PACKSIM_REF(gravity_m_s2), positive(1e4)));
    f.push_back(boolean("forces.particle.normal", PACKSIM_REF(particle.normal)));
    f.push_back(boolean("forces.particle.tangential", PACKSIM_REF(particle.tangential)));
    f.push_back(boolean("forces.particle.rolling", PACKSIM_REF(particle.rolling)));
    f.push_back(boolean("forces.particle.van_der_waals", PACKSIM_REF(particle.van_der_waals)));
    f.push_back(boolean("forces.floor.normal", PACKSIM_REF(floor_forces.normal)));
    f.push_back(boolean("forces.floor.tangential", PACKSIM_REF(floor_forces.tangential)));
    f.push_back(boolean("forces.floor.rolling", PACKSIM_REF(floor_forces.rolling)));
    f.push_back(boolean("forces.floor.van_der_waals", PACKSIM_REF(floor_forces.van_der_waals)));
    f.push_back({"forces.dashpot_tension",
                 [](Scene& s, const YAML::Node& n, const std::string& p) {
                   std::string v;
                   choice("", [&v](Scene&) -> std::string& { return v; }, {"allow", "clip"})
                       .read(s, n, p);
                   s.dashpot_clip = (v == "clip");
                 },
                 [](const Scene& s) { return YAML::Node(s.dashpot_clip ? "clip" : "allow"); }});
    f.push_back(enum_choice<TangentialLaw>("forces.tangential_law", PACKSIM_REF(tangential_law),
                                           {{"partial_slip", TangentialLaw::partial_slip},
                                            {"linear_spring", TangentialLaw::linear_spring}}));
    f.push_back(enum_choice<NormalLaw>("forces.normal_law", PACKSIM_REF(normal_law),
                                       {{"hertz", NormalLaw::hertz}, {"linear", NormalLaw::linear}}));
    f.push_back(real("forces.linear_normal.stiffness_n_m", PACKSIM_REF(linear_normal_stiffness_n_m), positive(1e15)));
    f.push_back(real("forces.linear_normal.damping_n_s_m", PACKSIM_REF(linear_normal_damping_n_s_m), at_least(0.0, 1e6)));
    f.push_back(enum_choice<FrictionLoad>("forces.friction_load", PACKSIM_REF(friction_load),
                                          {{"eq5", FrictionLoad::eq5},
                                           {"elastic", FrictionLoad::elastic},
                                           {"elastic_plus_vdw", FrictionLoad::elastic_plus_vdw},
                                           {"net", FrictionLoad::net}}));
    f.push_back(real_or_auto("van_der_waals.cutoff_gap_m", PACKSIM_REF(vdw_cutoff_gap_m), at_least(0.0, 1.0)));
    f.push_back(real("van_der_waals.cutoff_force_tolerance", PACKSIM_REF(vdw_cutoff_force_tolerance), positive(1.0)));
    f.push_back({"van_der_waals.far_update_interval_steps",
                 [](Scene& s, const YAML::Node& n, const std::string& p) {
                   s.vdw_far_interval_steps = read_integer(n, p, 1, 1e6);
                 },
                 [](const Scene& s) { return YAML::Node(std::to_string(s.vdw_far_interval_steps)); }});
    f.push_back(real_or_auto("time_step.value_s", PACKSIM_REF(time_step_s), positive(1.0)));
    f.push_back(real("time_step.safety_factor", PACKSIM_REF(safety_factor), positive(1.0)));
    f.push_back(real("time_step.max_overlap_fraction", PACKSIM_REF(max_overlap_fraction), positive(1.0)));
    f.push_back(enum_choice<IntegratorScheme>("integrator.scheme", PACKSIM_REF(scheme),
                                              {{"explicit", IntegratorScheme::explicit_dashpot},
                                               {"implicit_dashpot", IntegratorScheme::implicit_dashpot}}));
    f.push_back(enum_choice<ContactVelocity>("integrator.contact_velocity", PACKSIM_REF(contact_velocity),
                                             {{"predicted", ContactVelocity::predicted},
                                              {"half_step", ContactVelocity::half_step}}));
    f.push_back(real("integrator.dashpot_tolerance", PACKSIM_REF(dashpot_tolerance), positive(1.0)));
    f.push_back(enum_choice<DashpotSolver>("integrator.dashpot_solver", PACKSIM_REF(dashpot_solver),
                                           {{"gauss_seidel", DashpotSolver::gauss_seidel},
                                            {"conjugate_gradient", DashpotSolver::conjugate_gradient}}));
    f.push_back(boolean("integrator.dashpot_warm_start", PACKSIM_REF(dashpot_warm_start)));
    f.push_back(real("neighbour.skin_diameters", PACKSIM_REF(skin_diameters), {0.0, 2.0, false, true}));
    f.push_back(real_or_auto("end.window_s", PACKSIM_REF(window_s), positive(1e6)));
    f.push_back(real("end.displacement_tolerance_diameters", PACKSIM_REF(displacement_tolerance_diameters), positive(1e3)));
    f.push_back(real("end.speed_tolerance", PACKSIM_REF(speed_tolerance), positive(1e3)));
    f.push_back(real("end.max_time_s", PACKSIM_REF(max_time_s), positive(1e6)));
    f.push_back({"output.snapshot_times_s",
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
                 }});
    f.push_back(real_or_auto("output.timeseries_interval_s", PACKSIM_REF(timeseries_interval_s), positive(1e6)));
    f.push_back({"run.seed",
                 [](Scene& s, const YAML::Node& n, const std::string& p) {
                   s.seed = static_cast<std::uint64_t>(read_integer(n, p, 0, 9.0e18));
                 },
                 [](const Scene& s) { return YAML::Node(std::to_string(s.seed)); }});
    f.push_back({"run.threads",
                 [](Scene& s, const YAML::Node& n, const std::string& p) {
                   s.threads = static_cast<int>(read_integer(n, p, 1, 1024));
                 },
                 [](const Scene& s) { return YAML::Node(std::to_string(s.threads)); }});
    f.push_back(real("run.progress_interval_wall_s", PACKSIM_REF(progress_interval_wall_s), positive(1e6)));
    f.push_back(real("run.checkpoint_interval_wall_s", PACKSIM_REF(checkpoint_interval_wall_s), at_least(0.0, 1e6)));
    f.push_back(boolean("run.allow_huge", PACKSIM_REF(allow_huge)));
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

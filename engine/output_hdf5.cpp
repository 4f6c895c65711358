// HDF5 packing file (docs/interfaces.md §2) through the HDF5 C API.
#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "build_info.hpp"
#include "output.hpp"

namespace packsim {
namespace {

void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("HDF5: cannot write ") + what);
}
hid_t checked(hid_t id, const char* what) {
  if (id < 0) throw std::runtime_error(std::string("HDF5: cannot create ") + what);
  return id;
}

void dataset(hid_t parent, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols = 0) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = checked(H5Screate_simple(cols ? 2 : 1, dims, nullptr), name);
  const hid_t set = checked(H5Dcreate2(parent, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name);
  if (rows > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
  H5Dclose(set);
  H5Sclose(space);
}

void vec3_dataset(hid_t parent, const char* name, const std::vector<Vec3>& v) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
  dataset(parent, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 3);
}

void attr(hid_t obj, const char* name, hid_t type, const void* value) {
  const hid_t space = checked(H5Screate(H5S_SCALAR), name);
  const hid_t a = checked(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), name);
  check(H5Awrite(a, type, value), name);
  H5Aclose(a);
  H5Sclose(space);
}
void attr(hid_t obj, const char* name, double v) { attr(obj, name, H5T_NATIVE_DOUBLE, &v); }
void attr(hid_t obj, const char* name, std::int64_t v) { attr(obj, name, H5T_NATIVE_INT64, &v); }
void attr(hid_t obj, const char* name, const std::string& v) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const char* p = v.c_str();
  attr(obj, name, type, &p);
  H5Tclose(type);
}

hid_t group(hid_t parent, const char* name) {
  return checked(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name);
}

void write_all(hid_t file, const RunRecord& r) {
  const Scene& s = *r.scene;
  const Simulation& sim = *r.simulation;
  const Particles& p = sim.particles();
  const std::size_t n = p.size();
  attr(file, "format", std::string("finepack-packing"));
  attr(file, "format_version", std::int64_t{1});

  const Diagnostics dg = sim.diagnostics();
  const double g_weight = s.gravity ? s.gravity_m_s2 : 9.81;
  std::vector<double> weight(n);
  for (std::size_t i = 0; i < n; ++i) weight[i] = p.mass[i] * g_weight;
  hid_t gp = group(file, "particles");
  vec3_dataset(gp, "position", p.position);
  vec3_dataset(gp, "velocity", p.velocity);
  vec3_dataset(gp, "angular_velocity", p.angular_velocity);
  dataset(gp, "radius", H5T_NATIVE_DOUBLE, p.radius.data(), n);
  dataset(gp, "weight", H5T_NATIVE_DOUBLE, weight.data(), n);
  dataset(gp, "vdw_force_net", H5T_NATIVE_DOUBLE, dg.vdw_net.data(), n);
  dataset(gp, "vdw_force_sum", H5T_NATIVE_DOUBLE, dg.vdw_sum.data(), n);
  dataset(gp, "contact_force_net", H5T_NATIVE_DOUBLE, dg.contact_net.data(), n);
  dataset(gp, "contact_force_sum", H5T_NATIVE_DOUBLE, dg.contact_sum.data(), n);
  H5Gclose(gp);

  const std::size_t m = dg.contacts.size();
  std::vector<std::int64_t> ci(m), cj(m);
  std::vector<Vec3> fn(m), ft(m);
  for (std::size_t k = 0; k < m; ++k) {
    ci[k] = dg.contacts[k].i;
    cj[k] = dg.contacts[k].j;
    fn[k] = dg.contacts[k].normal_force;
    ft[k] = dg.contacts[k].tangential_force;
  }
  hid_t gc = group(file, "contacts");
  dataset(gc, "i", H5T_NATIVE_INT64, ci.data(), m);
  dataset(gc, "j", H5T_NATIVE_INT64, cj.data(), m);
  vec3_dataset(gc, "normal_force", fn);
  vec3_dataset(gc, "tangential_force", ft);
  H5Gclose(gc);

  const double L = s.width_diameters * s.diameter_m;
  hid_t gb = group(file, "box");
  attr(gb, "length_x", L);
  attr(gb, "length_y", L);
  attr(gb, "floor_z", 0.0);
  attr(gb, "periodic_x", std::int64_t{1});
  attr(gb, "periodic_y", std::int64_t{1});
  attr(gb, "floor", std::int64_t{s.floor ? 1 : 0});
  H5Gclose(gb);

  const auto& ts = sim.timeseries();
  std::vector<double> t(ts.size()), ke(ts.size()), vmax(ts.size());
  std::vector<std::int64_t> nc(ts.size());
  for (std::size_t k = 0; k < ts.size(); ++k) {
    t[k] = ts[k].time_s;
    ke[k] = ts[k].kinetic_energy_j;
    vmax[k] = ts[k].max_speed_m_s;
    nc[k] = ts[k].contacts;
  }
  hid_t gt = group(file, "timeseries");
  dataset(gt, "time", H5T_NATIVE_DOUBLE, t.data(), t.size());
  dataset(gt, "kinetic_energy", H5T_NATIVE_DOUBLE, ke.data(), ke.size());
  dataset(gt, "max_speed", H5T_NATIVE_DOUBLE, vmax.data(), vmax.size());
  dataset(gt, "contacts", H5T_NATIVE_INT64, nc.data(), nc.size());
  H5Gclose(gt);

  hid_t gs = group(file, "snapshots");
  for (std::size_t k = 0; k < sim.snapshots().size(); ++k) {
    const Snapshot& snap = sim.snapshots()[k];
    char name[32];
    std::snprintf(name, sizeof name, "%04zu", k);
    hid_t g = group(gs, name);
    vec3_dataset(g, "position", snap.position);
    dataset(g, "radius", H5T_NATIVE_DOUBLE, snap.radius.data(), snap.radius.size());
    attr(g, "time", snap.time_s);
    H5Gclose(g);
  }
  H5Gclose(gs);

  hid_t gsc = group(file, "scene");
  attr(gsc, "given", s.given_yaml);
  attr(gsc, "resolved", scene_to_yaml(s));
  H5Gclose(gsc);

  const RunSummary& sum = *r.summary;
  hid_t gv = group(file, "provenance");
  attr(gv, "version", std::string(build_info::version));
  attr(gv, "git_revision", std::string(build_info::git_revision));
  attr(gv, "compiler", std::string(build_info::compiler));
  attr(gv, "cxx_flags", std::string(build_info::cxx_flags));
  attr(gv, "build_type", std::string(build_info::build_type));
  attr(gv, "threads", std::int64_t{sim.threads()});
  attr(gv, "wall_time_s", sum.wall_time_s);
  attr(gv, "steps", sum.steps);
  attr(gv, "simulated_time_s", sum.simulated_time_s);
  attr(gv, "time_step_s", sim.time_step_s());
  attr(gv, "time_step_limits", limits_to_yaml(*r.limits));
  attr(gv, "integrator", std::string("velocity Verlet; contact velocity ") + s.contact_velocity +
                             (s.contact_velocity == "predicted" ? " (v* = v(t+dt/2) + dt/2 a(t))" : " (v(t+dt/2))") +
                             "; rolling friction as a non-reversing brake" +
                             (s.scheme == "implicit_dashpot"
                                  ? "; normal dashpot as implicit (backward-Euler) impulses after the kick"
                                  : "; normal dashpot explicit"));
  attr(gv, "stop_reason", sum.stop_reason);
  attr(gv, "particle_steps_per_s", sum.particle_steps_per_s);
  attr(gv, "command_line", r.command_line);
  attr(gv, "state_hash", hash_hex(sim.state_hash()));
  attr(gv, "final_kinetic_energy_per_particle_mgd", sum.final_kinetic_energy_per_particle_mgd);
  attr(gv, "last_window_displacement_d", sum.last_window_displacement_d);
  attr(gv, "final_speed_ratio", sum.final_speed_ratio);
  attr(gv, "list_builds", sum.list_builds);
  H5Gclose(gv);
}

}  // namespace

void write_packing_hdf5(const std::string& path, const RunRecord& record) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions with our message
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error(path + ": cannot create the output file");
  try {
    write_all(file, record);
  } catch (...) {
    H5Fclose(file);
    std::remove(tmp.c_str());
    throw;
  }
  if (H5Fclose(file) < 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot finish the output file");
  }
}

}  // namespace packsim

// HDF5 packing file (docs/interfaces.md §2) through the HDF5 C API.
#include <hdf5.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "build_info.hpp"
#include "io/file_integrity.hpp"
#include "io/hdf5_write.hpp"
#include "io/output.hpp"
#include "io/pending_file.hpp"
#include "scene/size_distribution.hpp"

namespace packsim {
namespace {

using h5::create_group;
using h5::write_attr;
using h5::write_dataset;

void write_all(hid_t file, const RunRecord& r) {
  const Scene& s = *r.scene;
  const Simulation& sim = *r.simulation;
  const Particles& p = sim.particles();
  const std::size_t n = p.size();
  write_attr(file, "format", std::string("finepack-packing"));
  write_attr(file, "format_version", std::int64_t{1}, "1");

  const Diagnostics dg = sim.diagnostics();
  const double g_weight = s.gravity ? s.gravity_m_s2 : 9.81;
  std::vector<double> weight(n);
  for (std::size_t i = 0; i < n; ++i) weight[i] = p.mass[i] * g_weight;
  hid_t gp = create_group(file, "particles");
  write_dataset(gp, "position", p.position, "m");
  write_dataset(gp, "velocity", p.velocity, "m/s");
  write_dataset(gp, "angular_velocity", p.angular_velocity, "rad/s");
  write_dataset(gp, "radius", H5T_NATIVE_DOUBLE, p.radius.data(), n, 0, "m");
  write_dataset(gp, "weight", H5T_NATIVE_DOUBLE, weight.data(), n, 0, "N");
  write_dataset(gp, "vdw_force_net", H5T_NATIVE_DOUBLE, dg.vdw_net.data(), n, 0, "N");
  write_dataset(gp, "vdw_force_sum", H5T_NATIVE_DOUBLE, dg.vdw_sum.data(), n, 0, "N");
  write_dataset(gp, "contact_force_net", H5T_NATIVE_DOUBLE, dg.contact_net.data(), n, 0, "N");
  write_dataset(gp, "contact_force_sum", H5T_NATIVE_DOUBLE, dg.contact_sum.data(), n, 0, "N");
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
  hid_t gc = create_group(file, "contacts");
  write_dataset(gc, "i", H5T_NATIVE_INT64, ci.data(), m, 0, "1");
  write_dataset(gc, "j", H5T_NATIVE_INT64, cj.data(), m, 0, "1");
  write_dataset(gc, "normal_force", fn, "N");
  write_dataset(gc, "tangential_force", ft, "N");
  H5Gclose(gc);

  const double L = s.width_diameters * s.diameter_m;
  hid_t gb = create_group(file, "box");
  write_attr(gb, "length_x", L, "m");
  write_attr(gb, "length_y", L, "m");
  write_attr(gb, "floor_z", 0.0, "m");
  write_attr(gb, "periodic_x", std::int64_t{1}, "1");
  write_attr(gb, "periodic_y", std::int64_t{1}, "1");
  write_attr(gb, "floor", std::int64_t{s.floor ? 1 : 0}, "1");
  H5Gclose(gb);

  h5::write_timeseries(file, sim.timeseries());

  hid_t gs = create_group(file, "snapshots");
  for (std::size_t k = 0; k < sim.snapshots().size(); ++k) {
    const Snapshot& snap = sim.snapshots()[k];
    char name[32];
    std::snprintf(name, sizeof name, "%04zu", k);
    hid_t g = create_group(gs, name);
    write_dataset(g, "position", snap.position, "m");
    write_dataset(g, "radius", H5T_NATIVE_DOUBLE, snap.radius.data(), snap.radius.size(), 0, "m");
    write_attr(g, "time", snap.time_s, "s");
    H5Gclose(g);
  }
  H5Gclose(gs);

  hid_t gsc = create_group(file, "scene");
  write_attr(gsc, "given", s.given_yaml);
  write_attr(gsc, "resolved", scene_to_yaml(s));
  write_attr(gsc, "size_distribution", size_distribution_yaml(s));
  H5Gclose(gsc);

  const RunSummary& sum = *r.summary;
  hid_t gv = create_group(file, "provenance");
  write_attr(gv, "version", std::string(build_info::version));
  write_attr(gv, "git_revision", std::string(build_info::git_revision));
  write_attr(gv, "compiler", std::string(build_info::compiler));
  write_attr(gv, "cxx_flags", std::string(build_info::cxx_flags));
  write_attr(gv, "build_type", std::string(build_info::build_type));
  write_attr(gv, "threads", std::int64_t{sim.threads()}, "1");
  write_attr(gv, "wall_time_s", sum.wall_time_s, "s");
  write_attr(gv, "steps", sum.steps, "1");
  write_attr(gv, "simulated_time_s", sum.simulated_time_s, "s");
  write_attr(gv, "time_step_s", sim.time_step_s(), "s");
  write_attr(gv, "time_step_limits", limits_to_yaml(*r.limits));
  write_attr(gv, "integrator", std::string("velocity Verlet; contact velocity ") +
                             (s.contact_velocity == ContactVelocity::predicted ? "predicted (v* = v(t+dt/2) + dt/2 a(t))"
                              : s.contact_velocity == ContactVelocity::half_step
                                  ? "half_step (v(t+dt/2))"
                                  : "predicted_with_dashpot (v* = 2 v(t+dt/2) - v(t), the dashpot impulses included)") +
                             "; rolling friction as a non-reversing brake" +
                             (s.scheme == IntegratorScheme::implicit_dashpot
                                  ? "; normal dashpot as implicit (backward-Euler) impulses after the kick"
                                  : "; normal dashpot explicit"));
  write_attr(gv, "stop_reason", sum.stop_reason);
  write_attr(gv, "particle_steps_per_s", sum.particle_steps_per_s, "1/s");
  write_attr(gv, "command_line", r.command_line);
  write_attr(gv, "state_hash", hash_hex(sim.state_hash()));
  write_attr(gv, "final_kinetic_energy_per_particle_mgd", sum.final_kinetic_energy_per_particle_mgd, "1");
  write_attr(gv, "last_window_displacement_d", sum.last_window_displacement_d, "1");
  write_attr(gv, "final_speed_ratio", sum.final_speed_ratio, "1");
  write_attr(gv, "list_builds", sum.list_builds, "1");
  write_attr(gv, "dashpot_max_sweeps", sum.dashpot_max_sweeps, "1");
  write_attr(gv, "dashpot_sweep_cap_hits", sum.dashpot_capped, "1");
  write_attr(gv, "dashpot_mean_sweeps", sum.dashpot_mean_sweeps, "1");
  H5Gclose(gv);
}

}  // namespace

std::vector<char> packing_hdf5_bytes(const RunRecord& record) {
  return finepack::sealed_hdf5([&record](hid_t file) { write_all(file, record); });
}

void write_packing_hdf5(const std::string& path, const RunRecord& record) {
  PendingFile file(path, packing_hdf5_bytes(record));
  file.commit();
}

}  // namespace packsim

// /particles of a checkpoint (state_hdf5.hpp).
#include <string>

#include "io/state_hdf5.hpp"

namespace packsim {

using namespace state;

void save_particles(hid_t group, const Particles& p) {
  write_dataset(group, "position", p.position);
  write_dataset(group, "velocity", p.velocity);
  write_dataset(group, "angular_velocity", p.angular_velocity);
  write_dataset(group, "force", p.force);
  write_dataset(group, "torque", p.torque);
  write_dataset(group, "rolling_torque", p.rolling_torque);
  write_dataset(group, "radius", p.radius);
  write_dataset(group, "mass", p.mass);
  write_dataset(group, "inv_mass", p.inv_mass);
  write_dataset(group, "inv_inertia", p.inv_inertia);
  write_dataset(group, "image_x", p.image_x);
  write_dataset(group, "image_y", p.image_y);
}

Particles load_particles(hid_t group, hsize_t n) {
  Particles p;
  p.position = get_vec3(group, "/particles", "position", n);
  p.velocity = get_vec3(group, "/particles", "velocity", n);
  p.angular_velocity = get_vec3(group, "/particles", "angular_velocity", n);
  p.force = get_vec3(group, "/particles", "force", n);
  p.torque = get_vec3(group, "/particles", "torque", n);
  p.rolling_torque = get_doubles(group, "/particles", "rolling_torque", n);
  p.radius = get_doubles(group, "/particles", "radius", n);
  p.mass = get_doubles(group, "/particles", "mass", n);
  p.inv_mass = get_doubles(group, "/particles", "inv_mass", n);
  p.inv_inertia = get_doubles(group, "/particles", "inv_inertia", n);
  p.image_x = get_ints(group, "/particles", "image_x", n);
  p.image_y = get_ints(group, "/particles", "image_y", n);
  for (hsize_t k = 0; k < n; ++k)
    if (!p.position[k].allFinite() || !(p.radius[k] > 0.0) || !(p.mass[k] > 0.0))
      fail("/particles: particle " + std::to_string(k) + " has a non-finite position or a bad radius or mass");
  return p;
}

}  // namespace packsim

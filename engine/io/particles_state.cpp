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
  const Reader r(group, "/particles");
  Particles p;
  p.position = r.read<Vec3>("position", n);
  p.velocity = r.read<Vec3>("velocity", n);
  p.angular_velocity = r.read<Vec3>("angular_velocity", n);
  p.force = r.read<Vec3>("force", n);
  p.torque = r.read<Vec3>("torque", n);
  p.rolling_torque = r.read<double>("rolling_torque", n);
  p.radius = r.read<double>("radius", n);
  p.mass = r.read<double>("mass", n);
  p.inv_mass = r.read<double>("inv_mass", n);
  p.inv_inertia = r.read<double>("inv_inertia", n);
  p.image_x = r.read<std::int32_t>("image_x", n);
  p.image_y = r.read<std::int32_t>("image_y", n);
  for (hsize_t k = 0; k < n; ++k)
    if (!p.position[k].allFinite() || !(p.radius[k] > 0.0) || !(p.mass[k] > 0.0))
      fail("/particles: particle " + std::to_string(k) + " has a non-finite position or a bad radius or mass");
  return p;
}

}  // namespace packsim

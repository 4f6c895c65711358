// Particle state as a structure of arrays: one contiguous array per quantity.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>  // cross products

#include "forces/contact_geometry.hpp"

namespace packsim {

struct Particles {
  std::vector<Vec3> position;          // m; x, y wrapped into [0, L) at neighbour rebuilds
  std::vector<Vec3> velocity;          // m/s (full step; v(t+dt/2) inside a step)
  std::vector<Vec3> angular_velocity;  // rad/s
  std::vector<Vec3> force;             // N, total of the last force evaluation
  std::vector<Vec3> torque;            // N m, total except rolling friction
  std::vector<double> rolling_torque;  // N m, Σ μ_r R_i |F_n| (applied as a brake)
  std::vector<double> radius;          // m
  std::vector<double> mass;            // kg, (4/3) π R³ ρ
  std::vector<double> inv_mass;        // 1/kg
  std::vector<double> inv_inertia;     // 1/(kg m²), I = (2/5) m R²
  std::vector<std::int32_t> image_x;   // periodic images crossed (unwrapped x = x + image_x L)
  std::vector<std::int32_t> image_y;

  std::size_t size() const { return position.size(); }

  // Adds a sphere at rest-free state (velocities as given, forces zero).
  void add(const Vec3& x, double radius_m, double density_kg_m3, const Vec3& v = Vec3::Zero(),
           const Vec3& w = Vec3::Zero()) {
    const double m = 4.0 / 3.0 * 3.14159265358979323846 * radius_m * radius_m * radius_m * density_kg_m3;
    position.push_back(x);
    velocity.push_back(v);
    angular_velocity.push_back(w);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    rolling_torque.push_back(0.0);
    radius.push_back(radius_m);
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    inv_inertia.push_back(1.0 / (0.4 * m * radius_m * radius_m));
    image_x.push_back(0);
    image_y.push_back(0);
  }
};

}  // namespace packsim

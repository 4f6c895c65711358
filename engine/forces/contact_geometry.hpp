// Contact geometry of one pair (or one particle and the floor), computed once per pair per
// step by the engine and handed to every force law; no force law recomputes it.
#pragma once
#include <Eigen/Core>
#include <limits>

namespace packsim {

using Vec3 = Eigen::Vector3d;

struct ContactGeometry {
  Vec3 normal;              // n̂_ij: unit vector from the centre of j to the centre of i
                            // (floor: +z)
  double overlap_m;         // ξ_n = R_i + R_j − |r_ij|, > 0 in contact. Formed as
                            // (R_i+R_j−|r|) from the difference vector, never as a
                            // difference of absolute positions (1000 µm: gap 1e-6 R).
  double gap_m;             // h = −ξ_n, surface separation
  double radius_i_m;        // R_i
  double radius_j_m;        // R_j; +infinity for the floor
  double effective_radius_m;  // R̄ = R_i R_j/(R_i+R_j); R_i for the floor
  double effective_mass_kg;   // m* = m_i m_j/(m_i+m_j); m_i for the floor
  Vec3 relative_velocity;   // v_ij = v_i − v_j (centres), m/s
  double normal_velocity;   // v_ij · n̂_ij, m/s (< 0 while approaching)
  Vec3 tangential_velocity; // relative surface velocity at the contact point, in the tangent
                            // plane, rotations included:
                            //   v_t = v_ij − (v_ij·n̂)n̂ − (R_i ω_i + R_j ω_j) × n̂   (m/s)
                            // (floor: R_j ω_j term absent)
};

// The velocity of a contact point, on components: the normal speed v_ij·n̂ and the tangential
// velocity v_t above, from v = v_i − v_j, s = R_i ω_i + R_j ω_j (floor: R_i ω_i) and n̂. The one
// body for the scalar path (fill_velocities) and the pair kernel's lanes.
template <class T>
struct ContactPointVelocity {
  T normal;      // v_ij·n̂, m/s
  T tx, ty, tz;  // v_t, m/s
};
template <class T>
[[gnu::always_inline]] inline ContactPointVelocity<T> contact_point_velocity(T vx, T vy, T vz, T sx, T sy, T sz, T nx, T ny,
                                                                  T nz) {
  const T vn = (vx * nx + vy * ny) + vz * nz;
  return {vn, (vx - vn * nx) - (sy * nz - sz * ny), (vy - vn * ny) - (sz * nx - sx * nz),
          (vz - vn * nz) - (sx * ny - sy * nx)};
}

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace packsim

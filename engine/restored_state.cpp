// Validation of a restored state (see restored_state.hpp).
#include "restored_state.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace packsim {
namespace {

[[noreturn]] void wrong(const std::string& dataset, std::size_t row, const std::string& what) {
  throw std::runtime_error("dataset " + dataset + ": row " + std::to_string(row) + " " + what);
}

void all_finite(const std::string& dataset, const std::vector<Vec3>& v) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!v[k].allFinite()) wrong(dataset, k, "is not finite");
}
void all_finite(const std::string& dataset, const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) wrong(dataset, k, "is not finite");
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

void check_restored_state(const Simulation& sim, const Scene& scene) {
  const Particles& p = sim.particles();
  const PairList& l = sim.pairs();
  const std::size_t n = p.size();
  all_finite("/particles/position", p.position);
  all_finite("/particles/velocity", p.velocity);
  all_finite("/particles/angular_velocity", p.angular_velocity);
  all_finite("/particles/force", p.force);
  all_finite("/particles/torque", p.torque);
  all_finite("/particles/rolling_torque", p.rolling_torque);
  all_finite("/pairs/history", l.history);
  all_finite("/pairs/reference_position", l.reference_position);
  all_finite("/pairs/dashpot_coefficient", l.dashpot_coefficient);
  all_finite("/pairs/contact_normal", l.contact_normal);
  const double L = scene.width_diameters * scene.diameter_m;
  const double skin = scene.skin_diameters * scene.diameter_m;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    if (!(r > 0.0 && r <= 0.5 * L)) wrong("/particles/radius", i, "is not in (0, L/2]");
    Particles one;  // the mass, 1/m and 1/I the engine gives this radius and density
    one.add(Vec3::Zero(), r, scene.material.density_kg_m3);
    if (!same_bits(p.mass[i], one.mass[0])) wrong("/particles/mass", i, "does not match the radius and density");
    if (!same_bits(p.inv_mass[i], one.inv_mass[0])) wrong("/particles/inv_mass", i, "is not 1/mass");
    if (!same_bits(p.inv_inertia[i], one.inv_inertia[0]))
      wrong("/particles/inv_inertia", i, "is not 1/(0.4 m R^2)");
    const Vec3& x = p.position[i];
    if (x.x() < -L || x.x() > 2.0 * L || x.y() < -L || x.y() > 2.0 * L)
      wrong("/particles/position", i, "lies more than a box length outside the box laterally");
    if (scene.floor && x.z() < -r) wrong("/particles/position", i, "lies below the floor by more than its radius");
    // The rebuild test of Simulation::step (4 |dx|^2 > skin^2) has let it stay on this list.
    if (4.0 * (x - l.reference_position[i]).squaredNorm() > skin * skin)
      wrong("/particles/position", i, "has moved more than skin/2 from /pairs/reference_position");
    if (std::abs(p.image_x[i]) > (1 << 30) || std::abs(p.image_y[i]) > (1 << 30))
      wrong("/particles/image_x", i, "is out of range");
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!sim.floor_history(static_cast<std::int32_t>(i)).allFinite()) wrong("/floor_history", i, "is not finite");
  const double t = sim.time_s();
  const auto& ts = sim.timeseries();
  for (std::size_t k = 0; k < ts.size(); ++k) {
    if (!(ts[k].time_s >= 0.0 && ts[k].time_s <= t)) wrong("/timeseries/time", k, "is not in [0, t]");
    if (k > 0 && ts[k].time_s < ts[k - 1].time_s) wrong("/timeseries/time", k, "goes back in time");
    if (!(ts[k].kinetic_energy_j >= 0.0 && std::isfinite(ts[k].kinetic_energy_j)))
      wrong("/timeseries/kinetic_energy", k, "is not finite and >= 0");
    if (!(ts[k].max_speed_m_s >= 0.0 && std::isfinite(ts[k].max_speed_m_s)))
      wrong("/timeseries/max_speed", k, "is not finite and >= 0");
    if (ts[k].contacts < 0) wrong("/timeseries/contacts", k, "is negative");
  }
  const auto& snaps = sim.snapshots();
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    const std::string name = "/snapshots/" + std::string(4 - std::min<std::size_t>(4, std::to_string(k).size()), '0') +
                             std::to_string(k);
    if (!(snaps[k].time_s >= 0.0 && snaps[k].time_s <= t)) wrong(name, 0, "has a time outside [0, t]");
    all_finite(name + "/position", snaps[k].position);
    all_finite(name + "/radius", snaps[k].radius);
  }
}

}  // namespace packsim

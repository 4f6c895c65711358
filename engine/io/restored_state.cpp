// Validation of a restored state (see restored_state.hpp).
#include "io/restored_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "scene/initial_state.hpp"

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

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}


// The guard's bound as Simulation's constructor computes it from the initial state (the
// same sums in the same order, so the same bits).
double initial_energy_bound_j(const Scene& s, const Particles& p) {
  double bound = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    bound += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() + 0.5 / p.inv_inertia[i] * p.angular_velocity[i].squaredNorm();
  double well = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (s.gravity) bound += p.mass[i] * s.gravity_m_s2 * std::max(0.0, p.position[i].z() - p.radius[i]);
    well = std::max(well, s.material.hamaker_j * p.radius[i] / (6.0 * s.material.min_separation_m));
  }
  if (s.particle.van_der_waals || s.floor_forces.van_der_waals) bound += 7.0 * static_cast<double>(p.size()) * well;
  return bound;
}

// Where energy lets the spheres be at time t. With gravity, the state's kinetic energy plus
// its potential energy above z = R (signed: below it, without a floor, is energy released)
// cannot exceed the energy the run had (the guard's bound, with its 1.5 slack); one sphere
// 1 m above a column of 300 holds more than the whole column's. Without a floor, no sphere
// is below a fall from the column's bottom at the speed that energy allows (g t², not
// g t²/2: slack for pushes). Without gravity: no higher than a flight at that speed.
void check_heights(const Simulation& sim, const Scene& s, const Particles& initial, double bound_j) {
  const Particles& p = sim.particles();
  const double t = sim.time_s(), g = s.gravity ? s.gravity_m_s2 : 0.0;
  double top0 = 0.0, bottom0 = 0.0;
  for (std::size_t i = 0; i < initial.size(); ++i) {
    top0 = std::max(top0, initial.position[i].z() + initial.radius[i]);
    bottom0 = i == 0 ? initial.position[i].z() : std::min(bottom0, initial.position[i].z());
  }
  const double energy = 1.5 * bound_j;
  double total = 0.0;
  std::size_t highest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    total += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() + 0.5 / p.inv_inertia[i] * p.angular_velocity[i].squaredNorm() +
             p.mass[i] * g * (p.position[i].z() - p.radius[i]);
    if (p.position[i].z() > p.position[highest].z()) highest = i;
  }
  if (g > 0.0 && !(total <= energy + std::numeric_limits<double>::min()))
    wrong("/particles/position", highest,
          "lies at z = " + fmt(p.position[highest].z()) + " m (the column's top was at " +
              fmt(top0) + " m): the state's kinetic and potential energy, " + fmt(total) +
              " J, exceeds the " + fmt(energy) + " J the run can have");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.position[i].z();
    const double speed = std::sqrt(2.0 * energy / p.mass[i]);
    if (g == 0.0 && !(z <= top0 + speed * t))
      wrong("/particles/position", i, "lies at z = " + fmt(z) + " m, above a flight from the column at the "
                                          "speed the run's energy allows");
    if (!s.floor && !(z >= bottom0 - speed * t - g * t * t))
      wrong("/particles/position", i, "lies at z = " + fmt(z) + " m, below what a fall from the column "
                                          "reaches by t = " + fmt(t) + " s");
  }
}

// The near list's shifts are minimum-image shifts, −L, 0 or L per axis; its CSR index lists
// each pair once in the row of i (from middle on) and once in the row of j (before middle),
// in increasing pair order.
void check_pair_index(const PairList& l, std::size_t n, double L) {
  const std::size_t m = l.i.size();
  for (std::size_t k = 0; k < m; ++k)
    for (const auto* shift : {&l.shift_x, &l.shift_y})
      if (!((*shift)[k] == 0.0 || (*shift)[k] == L || (*shift)[k] == -L))
        wrong(shift == &l.shift_x ? "/pairs/shift_x" : "/pairs/shift_y", k, "is not -L, 0 or L (L = " + fmt(L) + " m)");
  for (std::size_t q = 0; q < n; ++q)
    for (std::int32_t e = l.start[q]; e < l.start[q + 1]; ++e) {
      const std::int32_t k = l.entry[static_cast<std::size_t>(e)];
      const bool as_j = e < l.middle[q];
      const std::int32_t own = as_j ? l.j[static_cast<std::size_t>(k)] : l.i[static_cast<std::size_t>(k)];
      if (own != static_cast<std::int32_t>(q))
        wrong("/pairs/entry", static_cast<std::size_t>(e), "names pair " + std::to_string(k) + ", which is not particle " +
                                                                std::to_string(q) + "'s");
      if (e > l.start[q] && e != l.middle[q] && l.entry[static_cast<std::size_t>(e) - 1] >= k)
        wrong("/pairs/entry", static_cast<std::size_t>(e), "is out of order in particle " + std::to_string(q) + "'s row");
    }
}

}  // namespace

void check_restored_state(const Simulation& sim, const Scene& scene) {
  const Particles& p = sim.particles();
  const PairList& l = sim.pairs();
  const std::size_t n = p.size();
  // The run's initial state, regenerated from the scene (its seed): the radii every state of
  // the run has, and the energy it started with.
  const Particles initial = initial_column(scene);
  if (initial.size() != n)
    throw std::runtime_error("/particles has " + std::to_string(n) + " particles, the scene's initial state " +
                             std::to_string(initial.size()));
  for (std::size_t i = 0; i < n; ++i)
    if (!same_bits(p.radius[i], initial.radius[i]))
      wrong("/particles/radius", i, "is " + fmt(p.radius[i]) + " m, not the scene's " +
                                        fmt(initial.radius[i]) + " m");
  // The bound holds the initial kinetic energy too, which a caller of Simulation may have
  // given (tests start from the column with random velocities): at least the column's.
  const double bound = sim.energy_bound_j(), at_rest = initial_energy_bound_j(scene, initial);
  if (!(std::isfinite(bound) && bound >= at_rest))
    throw std::runtime_error("attribute /run@energy_bound_j is " + fmt(bound) +
                             " J, not finite or below the " + fmt(at_rest) +
                             " J of the scene's initial column");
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
  check_heights(sim, scene, initial, bound);
  check_pair_index(l, n, L);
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
    for (std::size_t i = 0; i < snaps[k].radius.size(); ++i)
      if (!same_bits(snaps[k].radius[i], initial.radius[i])) wrong(name + "/radius", i, "is not the scene's radius");
  }
}

}  // namespace packsim

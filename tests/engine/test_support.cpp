// Helpers shared by the engine tests (see test_support.hpp).
#include "test_support.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace packsim::testing {

Scene resolved_scene(const std::string& yaml, const std::vector<Override>& sets) {
  Scene s = parse_scene(yaml, sets, "test scene");
  resolve_scene(s);
  return s;
}

std::string isolated_yaml(double d, const std::string& extra) {
  return "particles: {diameter_m: " + format_double(d) + ", count: 2}\n"
         "box: {floor: false}\n"
         "forces:\n"
         "  gravity: false\n"
         "  particle: {normal: false, tangential: false, rolling: false, van_der_waals: false}\n"
         "  floor: {normal: false, tangential: false, rolling: false, van_der_waals: false}\n"
         "run: {progress_interval_wall_s: 1000.0}\n" + extra;
}

double sphere_mass(const Scene& s) {
  const double r = 0.5 * s.diameter_m;
  return 4.0 / 3.0 * M_PI * r * r * r * s.material.density_kg_m3;
}

double slab_solid_fraction(const Particles& p, double L, double z0, double z1) {
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double R = p.radius[i], zc = p.position[i].z();
    // ∫ π (R² − (z − zc)²) dz over [max(z0, zc−R), min(z1, zc+R)]
    const double a = std::max(z0, zc - R) - zc, b = std::min(z1, zc + R) - zc;
    if (b <= a) continue;
    solid += M_PI * (R * R * (b - a) - (b * b * b - a * a * a) / 3.0);
  }
  return solid / (L * L * (z1 - z0));
}

int run_command(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

double restitution_rk4(double E, double Rbar, double mstar, double gamma, double v) {
  auto acc = [&](double x, double u) {
    const double xp = std::max(x, 0.0);
    return (-(2.0 / 3.0) * E * std::sqrt(Rbar) * xp * std::sqrt(xp) - gamma * E * std::sqrt(Rbar * xp) * u) / mstar;
  };
  const double xi_max = std::pow(15.0 * mstar * v * v / (8.0 * E * std::sqrt(Rbar)), 0.4);
  const double h = 1e-6 * xi_max / v;
  double x = 0.0, u = v;
  for (long k = 0; k < 100000000; ++k) {
    const double k1x = u, k1u = acc(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = acc(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = acc(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = acc(x + h * k3x, u + h * k3u);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double un = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (k > 10 && xn <= 0.0) return -un / v;
    x = xn;
    u = un;
  }
  return NAN;
}

}  // namespace packsim::testing

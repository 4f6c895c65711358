// Helpers shared by the engine tests: small scenes from YAML text, hand-placed particles.
#pragma once
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "scene/resolve.hpp"
#include "scene/scene.hpp"
#include "run/simulation.hpp"

namespace packsim::testing {

// A scene from YAML text plus overrides, resolved. Throws SceneError like the engine.
Scene resolved_scene(const std::string& yaml, const std::vector<Override>& sets = {});

// Scene with every force off except those the test switches on; no gravity, no floor.
// `extra` is appended YAML (may override the blocks).
std::string isolated_yaml(double diameter_m, const std::string& extra = "");

// Mass of a sphere of diameter d at the scene's density.
double sphere_mass(const Scene& s);

// Solid fraction of the slab [z0, z1] of a periodic L×L box: exact sphere–slab volumes.
double slab_solid_fraction(const Particles& p, double box_length_m, double z0, double z1);

// Restitution of the damped Eq. 5 contact by RK4 at 1e-6 of the contact time (dashpot may pull):
//   m* ξ'' = −(2/3) E √R̄ ξ^{3/2} − γ_n E √R̄ √ξ ξ',  ξ(0) = 0, ξ'(0) = v, until ξ returns to 0.
double restitution_rk4(double E, double Rbar, double mstar, double gamma, double v);

// Runs `command` through the shell; returns its exit status (or -1).
int run_command(const std::string& command);

}  // namespace packsim::testing

// Helpers shared by the engine tests: small scenes from YAML text, hand-placed particles.
#pragma once
#include <string>
#include <vector>

#include "particles.hpp"
#include "resolve.hpp"
#include "scene.hpp"
#include "simulation.hpp"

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

// Runs `command` through the shell; returns its exit status (or -1).
int run_command(const std::string& command);

}  // namespace packsim::testing

// Writers of a finished run: the HDF5 packing file and the ParaView .vtp beside it.
#pragma once
#include <string>
#include <vector>

#include "scene.hpp"
#include "simulation.hpp"
#include "time_step.hpp"

namespace packsim {

struct RunRecord {
  const Scene* scene;              // resolved
  const TimeStepLimits* limits;
  const Simulation* simulation;    // final state, time series, snapshots
  const RunSummary* summary;
  std::string command_line;
};

// docs/interfaces.md §2, sealed (file_integrity.hpp): the bytes of the file.
std::vector<char> packing_hdf5_bytes(const RunRecord& record);
// The same written to PATH.tmp-<pid> and renamed (pending_file.hpp). Throws std::runtime_error.
void write_packing_hdf5(const std::string& path, const RunRecord& record);

// VTK XML PolyData: particles as points with `radius`, `velocity`, `angular_velocity`.
std::string particles_vtp_text(const Particles& particles);
// The same written to PATH.tmp-<pid> and renamed. Throws std::runtime_error.
void write_particles_vtp(const std::string& path, const Particles& particles);

// The particles of a packing file (positions, velocities, angular velocities, radii; masses
// from the density). Contact history is not stored: contacts restart with ξ_s = 0.
// Throws SceneError naming the file or dataset.
Particles read_particles_hdf5(const std::string& path, double density_kg_m3);

// "OUT.h5" → "OUT.vtp" (any other name: name + ".vtp").
std::string vtp_path_for(const std::string& h5_path);

}  // namespace packsim

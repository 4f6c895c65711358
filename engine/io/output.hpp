// Writers of a finished run: the HDF5 packing file and the ParaView files beside it.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "run/simulation.hpp"
#include "scene/time_step.hpp"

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

// ParaView files (VTK XML, raw appended binary). The particles: points with `id` (the index
// in the packing file), `radius`, and in the final state `velocity`, `angular_velocity`.
std::string particles_vtp_text(const Particles& particles);
// A snapshot: `id`, `radius`, positions.
std::string snapshot_vtp_text(const Snapshot& snapshot);
// The periodic cell's outline, floor at z = 0: 8 points, 12 line cells.
std::string box_vtp_text(double length_m, double height_m);

struct ParaViewFile {
  std::string path;
  std::string bytes;
};
// Every ParaView file of a finished run written to OUT.h5: OUT_NNNN.vtp per snapshot taken
// before the end, OUT.vtp (the final state), OUT.pvd (the time series of these, at their
// simulated times in s) and OUT_box.vtp (the periodic cell, as tall as the column at its top).
std::vector<ParaViewFile> paraview_files(const std::string& h5_path, const Simulation& simulation,
                                         double box_length_m);

// The particles of a packing file (positions, velocities, angular velocities, radii; masses
// from the density). Contact history is not stored: contacts restart with ξ_s = 0.
// Throws SceneError naming the file or dataset.
Particles read_particles_hdf5(const std::string& path, double density_kg_m3);

// "OUT.h5" → "OUT" (the output stem; any other name: itself).
std::string output_stem(const std::string& h5_path);
// "OUT.h5" → "OUT.vtp" (any other name: name + ".vtp"); likewise OUT.pvd, OUT_box.vtp and
// OUT_NNNN.vtp (snapshot k).
std::string vtp_path_for(const std::string& h5_path);
std::string pvd_path_for(const std::string& h5_path);
std::string box_vtp_path_for(const std::string& h5_path);
std::string snapshot_vtp_path_for(const std::string& h5_path, std::size_t k);
// Whether a file name (no folder) is one of the ParaView files of OUT.h5.
bool is_paraview_file_of(const std::string& h5_path, const std::string& file_name);

}  // namespace packsim

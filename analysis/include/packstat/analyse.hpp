// The full analysis of one packing: every measure of docs/model.md, "Measures" with the options of the CLI.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "packstat/angles.hpp"
#include "packstat/contact_network.hpp"
#include "packstat/coordination.hpp"
#include "packstat/force_ratios.hpp"
#include "packstat/packing.hpp"
#include "packstat/profile.hpp"
#include "packstat/rdf.hpp"
#include "packstat/sample.hpp"
#include "packstat/size_classes.hpp"

namespace packstat {

struct Options {
  SampleShape sample = SampleShape::Slab;  // --sample
  double floor_margin_d = 2.0;             // --floor-margin-d
  double surface_margin_d = 2.0;           // --surface-margin-d
  // --critical-separations: the sweep of c for Fig. 9 / coordination.csv
  std::vector<double> critical_separations{1.001, 1.002, 1.005, 1.01, 1.02, 1.05};
  double contact_separation = 1.005;  // --contact-separation: contacts for N̄, P(θ), network
  bool forces = true;                 // --no-forces: skip the force datasets
  bool rdf_edge_correction = true;    // --no-rdf-edge-correction
  double profile_dz_d = 0.1;          // bins of porosity_profile.csv
  double surface_window_d = 1.0;      // smoothing window of the free-surface criterion
  double rdf_dr_d = 0.02;
  double rdf_max_d = 5.0;
};

// The margins of the sample-sensitivity table (sample_sensitivity.csv).
inline const std::vector<double> kSensitivityMargins{1.0, 2.0, 3.0, 4.0};

struct SensitivityRow {
  SampleShape shape;
  double floor_margin_d, surface_margin_d;
  std::size_t n_sample;
  double porosity;          // NaN if the sample is empty
  double coordination_mean;  // at the contact separation; NaN if empty
};

struct Analysis {
  Options options;
  std::size_t n_particles = 0;
  double diameter_m = 0.0;  // NaN when the unit is unknown (text packing)
  double lx_d = 0.0, ly_d = 0.0;
  Profile profile;  // bins of options.profile_dz_d
  Surface surface;
  SampleRegion region;
  std::vector<int> sample;  // reference particles
  double porosity = 0.0;
  Rdf rdf;
  AngleHistogram angles;
  std::vector<double> coordination_cs;  // sorted sweep ∪ {contact_separation}
  std::vector<CoordinationDistribution> coordination;
  double coordination_mean = 0.0;  // at contact_separation
  bool has_forces = false;
  ForceRatios force_ratios;
  std::vector<LogPdf> force_pdfs;  // chi_v, chi_v_prime, chi_c, chi_c_prime
  SampleRegion network_region;     // the central sphere
  std::vector<ContactEdge> network;
  std::vector<SensitivityRow> sensitivity;
  std::vector<SizeClass> size_classes;  // N̄ per size class (at the contact separation)
  std::vector<SizeStats> sizes;         // packing, sample, and the scene's where the file has it
  double rdf_mean_cube = 1.0;           // ⟨D³⟩ in d³: ρ₀ = 6 (1 − ε)/(π ⟨D³⟩)
};

// Checks the options (InputError naming the option), scales the packing to d units and runs
// every measure. InputError if the sample is empty.
// The scene's requested size distribution from packsim's YAML (/scene@size_distribution), in
// units of unit_m; nothing if the text holds no "requested:" block.
std::optional<SizeStats> requested_size_stats(const std::string& yaml, double unit_m);
Analysis analyse(const Packing& packing, const Options& options);
void check_options(const Options& o);

}  // namespace packstat

// Particle sizes: the distribution a scene asks for (particles.size_distribution), its support
// and moments, its cross-key checks, and the diameters drawn from it for a seed.
//
// - monosized: every diameter is d = particles.diameter_m (no random draw at all).
// - lognormal: ln(D/d) = z ln σ_g, z a standard normal truncated to |z| ≤ t
//   (particles.lognormal.*): median d, sizes within d σ_g^(±t). One uniform draw a particle,
//   by the inverse normal CDF, from a stream of its own (seed ^ kSizeStreamKey), so that the
//   positions drawn for a seed do not depend on the sizes' keys.
// - discrete: diameters D_k = r_k d with number fractions f_k (particles.discrete.*); class k
//   gets round(f_k N) particles (largest remainders, ties to the lower k): the sample holds the
//   requested fractions as closely as N allows, and no draw is needed.
// The diameters are returned largest first: random sequential insertion (initial_column)
// places the large spheres while the column is still empty.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace packsim {

// Largest d_max/d_min of a distribution's support the neighbour search serves: its cells are
// sized from the largest sphere (plus the van der Waals cut-off and the skin), so a cell holds
// up to ≈ (d_max/d_min)³ small spheres; at 20 a list build scans ~10⁴ candidates a particle.
inline constexpr double kMaxSizeRatio = 20.0;

// The key of the sizes' random stream (XORed with run.seed).
inline constexpr std::uint64_t kSizeStreamKey = 0xd1b54a32d192ed03ull;

// Summary of a size distribution (as requested) or of a set of diameters, m.
struct SizeSummary {
  double min_m = 0.0, max_m = 0.0;  // support (a set: its extremes)
  double number_mean_m = 0.0;       // ⟨D⟩
  double median_m = 0.0;            // by number
  double sauter_mean_m = 0.0;       // ⟨D³⟩/⟨D²⟩
  double mean_cube_m3 = 0.0;        // ⟨D³⟩ (the mean sphere volume is π/6 of it)
  double geometric_std = 1.0;       // exp(standard deviation of ln D)
};

// The requested distribution's summary (closed forms; a list: its normalised fractions).
SizeSummary distribution_summary(const Scene& scene);
// The summary of a set of diameters (m).
SizeSummary diameters_summary(const std::vector<double>& diameters_m);

// The smallest and largest diameter the distribution can give, m (d for monosized).
double smallest_diameter_m(const Scene& scene);
double largest_diameter_m(const Scene& scene);

// The cross-key checks of particles.*: list lengths, fractions summing to one, distinct
// diameters, a size ratio within kMaxSizeRatio, and keys of another distribution left at
// their defaults. Throws SceneError naming the key.
void check_size_distribution(const Scene& scene);

// The N = particles.count diameters of the initial column, m, largest first; reproducible from
// run.seed. Checks the scene first (check_size_distribution).
std::vector<double> particle_diameters(const Scene& scene);

// The distribution requested and the diameters drawn for this seed, as YAML (packsim check).
std::string size_distribution_yaml(const Scene& scene);

// The standard normal CDF and its inverse (p in (0, 1)), as the lognormal sampler uses them.
double normal_cdf(double x);
double inverse_normal_cdf(double p);

}  // namespace packsim

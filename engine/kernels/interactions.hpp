// Force composition: the force laws of a run, chosen once, and the per-pair / per-floor kernels.
//
// Which laws act is a set of compile-time flags. Every combination is instantiated once
// (interactions.cpp) and the run picks its kernels through function pointers at start, so
// the hot loops carry no branch on scene switches: a law that is off is not in the code.
//
// Forces on particle i from j (or from the floor, j = floor: R_j = ∞, R̄ = R_i, m* = m_i):
//   F_c = F_n n̂ + F_s        (F_n of Eq. 5, signed; F_s of Eq. 6)
//   F_v = −|F_v| n̂           (Eq. 8 at max(h, h_min), zero beyond the cut-off gap)
//   T_i = (−R_i n̂) × F_s,  T_j = (R_j n̂) × (−F_s) = −R_j n̂ × F_s
//   rolling (Eq. 7): each contact adds μ_r R_i |F_n| to the particle's brake magnitude.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>  // cross products

#include "forces/contact_geometry.hpp"
#include "forces/contact_laws.hpp"  // LawFlag, Laws, contact_forces
#include "forces/rolling_friction.hpp"
#include "neighbour/neighbour_list.hpp"
#include "core/particles.hpp"
#include "scene/law_constants.hpp"  // normal_constants
#include "scene/scene.hpp"

namespace packsim {

unsigned law_flags(const ForceSwitches& on, bool clip_tension, bool present = true,
                   bool implicit_dashpot = false);

// The scene's laws (forces/contact_laws.hpp); the normal laws' constants alone are
// scene/law_constants.hpp's normal_constants (the time-step limits' design contact too).
Laws make_laws(const Scene& scene);

// What one pair (or a particle and the floor) exerts on i.
struct PairForces {
  Vec3 normal = Vec3::Zero();      // F_n n̂ (Hertz + dashpot), N
  Vec3 tangential = Vec3::Zero();  // F_s, N
  Vec3 vdw = Vec3::Zero();         // the attraction, −|F_v| n̂ (or in contact the DMT pull-off), N
  double normal_abs = 0.0;         // |F_n| (for rolling friction), N
  double overlap_m = 0.0;          // ξ_n (negative: gap)
  double dashpot_coefficient = 0.0;  // c = γ_n E √R̄ √ξ (implicit dashpot only), N s/m
  bool contact = false;            // ξ_n > 0
};

// Per-pair result of the hot loop, summed by each particle in a fixed order.
struct PairOut {
  Vec3 force;       // total force on i (contact + vdW); on j it is −force
  Vec3 n_cross_fs;  // n̂ × F_s: torque on i is −R_i of it, on j −R_j of it
  double rolling;   // |F_n| if rolling friction acts, else 0
};

// What the pair kernel reads of each particle, packed: one or two cache lines per partner
// instead of one per array (the partners j of a particle are scattered in memory).
// The range test reads position and radius only: they come first, so that they lie in one
// cache line for every record (96-byte records aligned to 32 bytes start at 0 or 32 bytes
// into a line).
// Three 4-double quarters, each one AVX load (the AVX2 range test and gather read them so).
struct alignas(32) PairState {
  double x, y, z;     // position, m
  double r;           // radius, m
  double vx, vy, vz;  // contact velocity (ForceInputs::velocity), m/s
  double m;           // mass, kg
  double rwx, rwy, rwz;  // radius × contact angular velocity, m/s (the pair's R_a ω_a + R_b ω_b)
  double unused;      // pads the record to 96 bytes
};

// One particle's sums over its pairs, in one cache line: one thread's pair kernel adds to a
// partner's three sums with one line fetched instead of three.
// (The AVX2 pair kernel adds to a record as two 4-double halves: (force, n_cross_fs.x) and
// (n_cross_fs.y, .z, rolling, unused); `unused` is a zero it adds zeros to.)
struct alignas(64) PairSums {
  Vec3 force;       // Σ ±force (on i +force, on j −force), N
  Vec3 n_cross_fs;  // Σ n̂ × F_s, N
  double rolling;   // Σ |F_n| of the contacts with rolling friction, N
  double unused = 0.0;
};
static_assert(sizeof(PairSums) == 64, "PairSums is read as two 32-byte halves");

// The near pairs that can be in force range while no particle has moved more than margin/4
// since the check (range_test_first only): those within R_i + R_j + cut-off + margin then.
// Two particles approach by less than margin/2 meanwhile, so every other pair stays out of
// range, with zero force and an erased history, and the kernel skips it. A cache: it changes
// no result (the pairs skipped are those the range test would drop), only which pairs are
// looked at.
struct ClosePairs {
  const PairList* list = nullptr;   // the list it indexes, and its PairList::identity
  std::uint64_t identity = 0;
  bool per_pair_zeroed = false;     // the others' PairResults::per_pair entries are zero
  std::vector<std::int32_t> pairs;  // in pair order
  std::vector<double> reference;    // positions at the check, m (3 per particle)
  double margin_m = 0.0;
};

// Where the pair kernel leaves its results for the sum kernel (both size what they use).
// Several threads: per pair, summed by each particle in CSR order (its pairs as j, then as i,
// each in pair order). One thread: summed straight into per-particle totals as the pairs go
// by in pair order. The list is sorted by (i, j), so a particle meets its pairs as j before
// its pairs as i, each in pair order: the CSR order, hence the same bits for any thread count,
// without the per-pair store and the second pass over it.
struct PairResults {
  std::vector<PairOut> per_pair;        // threads > 1
  std::vector<PairSums> sums;           // one thread's pair kernel, or the sum kernel's from per_pair
  std::vector<std::int32_t> near_floor; // the sum kernel's: particles within the floor's range
  std::vector<PairState> partner_state; // the pair kernel's packed copy of its inputs
  ClosePairs close;                     // the pair kernel's (range_test_first)
  // The step wave's: reach[i] = the largest particle a pair with a first particle ≤ i reads,
  // for the list of identity wave_list (0: none).
  std::vector<std::int32_t> wave_reach;
  std::uint64_t wave_list = 0;
};

// Read-only inputs of a force evaluation at x(t+dt), with the contact velocities.
struct ForceInputs {
  const Particles* particles;
  const Vec3* velocity;          // v* (predicted) or v(t+dt/2), per scene
  const Vec3* angular_velocity;  // ω* likewise
  Vec3 gravity;                  // g vector (zero when gravity is off)
  double dt_history;             // dt for the ξ_s increment (0: evaluate without advancing)
  // Cost hint, no effect on the results: the pair kernel evaluates only the close pairs
  // (ClosePairs), leaving out the listed pairs beyond the force range (worth it when many are:
  // the cut-off gap smaller than the list's skin).
  bool range_test_first = false;
  // For the tests: the pair kernel's scalar forms even where the processor has AVX2 (the
  // packing, the close pairs' range test, the gather, one thread's sums; both give the same
  // bits).
  bool portable_forms = false;
};

// Reductions of one evaluation (order-independent: maxima and integer counts).
struct ForceStats {
  double max_overlap_fraction = 0.0;  // max ξ_n / min(R_i, R_j)
  std::int64_t contacts = 0;          // pairs and floor contacts with ξ_n > 0
};

// Pair kernel: the laws of every near pair into `results` (PairResults), advancing
// list.history.
using PairKernel = void (*)(const Laws&, const ForceInputs&, PairList&, PairResults& results,
                            ForceStats& stats, int threads);
// Particle kernel: the sum of the particle's pairs (PairResults), then the floor force
// (advancing floor_history) and gravity; stores particles.force/torque/rolling_torque (and
// leaves the pair and floor sums in results.sums). Does not kick.
// `threads` must be the pair kernel's.
using SumKernel = void (*)(const Laws&, const ForceInputs&, const PairList&, PairResults& results,
                           std::vector<Vec3>& floor_history, Particles& particles,
                           ForceStats& stats, int threads);

PairKernel pair_kernel(unsigned flags);
SumKernel sum_kernel(unsigned floor_flags);

// The step wave (Simulation::step): one thread's step as one pass over the particles in
// index order. The pair kernel walks its pairs; ahead of them `drift` moves the particles
// their partners reach (stage 1, integrator.hpp), which it then packs, and behind them, once
// no pair is left that adds to a particle, `finish` completes it (floor, gravity, stage 3).
// At a large N the stages' arrays then pass through the caches once a step instead of once a
// stage. Each particle's sums, and every other operation, are those of the separate stages:
// the same bits. Valid only for a step that builds no list and in which the close pairs still
// hold (close_pairs_will_hold): stage 3 of the step before predicts both (NextDrift).
class WaveStages {
 public:
  virtual void drift(std::int64_t lo, std::int64_t hi) = 0;   // stage 1 of [lo, hi), before the packing
  virtual void finish(std::int64_t lo, std::int64_t hi) = 0;  // the pair sums of [lo, hi) are complete
 protected:
  ~WaveStages() = default;
};
using PairWave = void (*)(const Laws&, const ForceInputs&, PairList&, PairResults& results, ForceStats& stats,
                          WaveStages& stages);
PairWave pair_wave(unsigned flags);

// The sum kernel's one-thread work for particles [lo, hi) (the step wave's finish): their
// floor force (advancing floor_history) and gravity, from the complete pair sums in
// results.sums, into particles.force/torque/rolling_torque.
using SumRangeKernel = void (*)(const Laws&, const ForceInputs&, PairResults& results, std::vector<Vec3>& floor_history,
                                Particles& particles, ForceStats& stats, std::int64_t lo, std::int64_t hi);
SumRangeKernel sum_range_kernel(unsigned floor_flags);

// Whether a pair kernel that ranges its close pairs (ForceInputs::range_test_first) would keep
// `close` for `list` at positions whose squared displacements from close.reference are at
// most `lanes` per component (NextDrift: a bound of both forms of pack_state's).
bool close_pairs_will_hold(const ClosePairs& close, const PairList& list, std::int64_t n, const double lanes[3]);

// Far-pair kernel: Eq. 8 of every far pair (PairList: listed beyond R_i + R_j + skin, so
// never touching), summed per particle into `far_force` (resized to N), N. The run adds it
// to particles.force after the sum kernel, and calls this only when the scene has particle
// van der Waals on (otherwise no far pair has a force). One thread: each pair is evaluated
// once, its two ends summed in the same order as the several-thread path's: the same bits.
// In far_kernel.cpp. `lanes`: the kernel's 4-wide AVX2 form where the processor has it, or
// always the portable 2-wide form; the two give the same bits (a test compares them).
enum class FarLanes { for_cpu, portable };
void far_van_der_waals(const VanDerWaals& vdw, const PairList& list, const Particles& particles,
                       int threads, std::vector<Vec3>& far_force, FarLanes lanes = FarLanes::for_cpu);

// Runtime-dispatched single evaluation for diagnostics (outside the hot loop): the same
// templates as the kernels. `history` is advanced by dt_history (pass a copy to leave it).
// `floor` selects the floor form of Eq. 8.
PairForces pair_forces(unsigned flags, bool floor, const Laws& laws, const ContactGeometry& geometry,
                       Vec3& history, double dt_history);

// Geometry of pair (a, b) with the list's shift, from positions and contact velocities.
ContactGeometry pair_geometry(const Particles& p, const Vec3* v, const Vec3* w, std::int32_t a,
                              std::int32_t b, double shift_x, double shift_y);
ContactGeometry floor_geometry(const Particles& p, const Vec3* v, const Vec3* w, std::int32_t a);

}  // namespace packsim

// Tests of the friction load (engine/forces/friction_load.hpp): the |F_n| that Eqs. 6–7 scale
// with, in each reading of forces.friction_load, against a contact whose forces are known in
// closed form.
//
// The reference contact: two equal 10 µm spheres at rest at the overlap where Hertz balances
// the van der Waals pull at h_min, (2/3) E √R̄ ξ^{3/2} = H_a R̄ / (6 h_min²) (Eq. 8's small-gap
// limit; the test uses Eq. 8 itself, evaluated here from its formula). At rest the dashpot is
// zero, so eq5 and elastic give the elastic force, net gives ~0 (the contact carries no load
// beyond the adhesion it balances) and elastic_plus_vdw twice it.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/interactions.hpp"
#include "test_support.hpp"

namespace packsim {
namespace {

// Eq. 8 between equal spheres of radius R at gap h, written out (docs/model.md, "Van der Waals force, Eq. 8").
double vdw_equal(double hamaker, double R, double h) {
  const double a = h * h + 4.0 * R * h;
  return hamaker / 6.0 * 64.0 * std::pow(R, 6) * (h + 2.0 * R) / (a * a * (a + 4.0 * R * R) * (a + 4.0 * R * R));
}

struct Contact {
  Laws laws;
  ContactGeometry g;
  double elastic_n, vdw_n;
};

// Two equal spheres touching along z with overlap `overlap_m`, approaching at `vn` (m/s;
// negative: separating).
Contact contact(const char* mode, double overlap_m, double vn) {
  const Scene s = testing::resolved_scene(testing::isolated_yaml(1e-5), {{"forces.friction_load", mode}});
  Contact c{make_laws(s), {}, 0.0, 0.0};
  const double R = 0.5 * s.diameter_m, E = s.material.contact_modulus_pa();
  ContactGeometry& g = c.g;
  g.normal = Vec3::UnitZ();
  g.overlap_m = overlap_m;
  g.gap_m = -overlap_m;
  g.radius_i_m = g.radius_j_m = R;
  g.effective_radius_m = 0.5 * R;
  g.effective_mass_kg = 0.5 * (4.0 / 3.0) * M_PI * R * R * R * s.material.density_kg_m3;
  g.relative_velocity = Vec3(0.0, 0.0, -vn);
  g.normal_velocity = -vn;
  g.tangential_velocity = Vec3::Zero();
  c.elastic_n = (2.0 / 3.0) * E * std::sqrt(g.effective_radius_m) * std::pow(overlap_m, 1.5);
  c.vdw_n = vdw_equal(s.material.hamaker_j, R, s.material.min_separation_m);
  return c;
}

double load(const Contact& c) {
  Vec3 xi = Vec3::Zero();
  const unsigned flags = kNormal | kTangential | kRolling | kVanDerWaals;
  return pair_forces(flags, false, c.laws, c.g, xi, 0.0).normal_abs;
}

// The overlap at which Hertz balances Eq. 8 at h_min, for the scene's equal spheres.
double equilibrium_overlap() {
  const Contact c = contact("eq5", 1e-9, 0.0);
  const double E = c.laws.normal.contact_modulus_pa;
  return std::pow(c.vdw_n / ((2.0 / 3.0) * E * std::sqrt(c.g.effective_radius_m)), 2.0 / 3.0);
}

TEST(FrictionLoad, AtRestUnderAdhesionEachReadingGivesItsClosedForm) {
  const double xi = equilibrium_overlap();
  const Contact eq5 = contact("eq5", xi, 0.0);
  ASSERT_NEAR(eq5.elastic_n / eq5.vdw_n, 1.0, 1e-12);  // the balance this test is built on
  EXPECT_NEAR(load(eq5), eq5.vdw_n, 1e-9 * eq5.vdw_n);
  EXPECT_NEAR(load(contact("elastic", xi, 0.0)), eq5.vdw_n, 1e-9 * eq5.vdw_n);
  EXPECT_NEAR(load(contact("elastic_plus_vdw", xi, 0.0)), 2.0 * eq5.vdw_n, 1e-9 * eq5.vdw_n);
  EXPECT_LT(load(contact("net", xi, 0.0)), 1e-9 * eq5.vdw_n);  // nothing carried but the adhesion
}

TEST(FrictionLoad, OnlyEq5AndNetCarryTheDashpot) {
  // Separating at 1 cm/s the dashpot pulls: −γ_n E √R̄ √ξ (v_ij · n̂) (explicit scheme, Eq. 5).
  const double xi = equilibrium_overlap(), vn = -0.01;
  const Contact c = contact("eq5", xi, vn);
  const double damping = -c.laws.normal.damping_s * c.laws.normal.contact_modulus_pa *
                         std::sqrt(c.g.effective_radius_m * xi) * c.g.normal_velocity;
  ASSERT_LT(damping, 0.0);  // a pull: the readings differ in sign and size
  const double total = c.elastic_n + damping;
  EXPECT_NEAR(load(c), std::abs(total), 1e-9 * std::abs(total));
  EXPECT_NEAR(load(contact("elastic", xi, vn)), c.elastic_n, 1e-9 * c.elastic_n);
  EXPECT_NEAR(load(contact("elastic_plus_vdw", xi, vn)), c.elastic_n + c.vdw_n, 1e-9 * c.vdw_n);
  EXPECT_NEAR(load(contact("net", xi, vn)), std::abs(total - c.vdw_n), 1e-9 * std::abs(total));
}

TEST(FrictionLoad, SceneKeyRefusesAnUnknownReading) {
  EXPECT_THROW(testing::resolved_scene(testing::isolated_yaml(1e-5), {{"forces.friction_load", "total"}}),
               SceneError);
}

}  // namespace
}  // namespace packsim

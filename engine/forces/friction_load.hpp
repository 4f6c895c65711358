// Friction load: which normal force |F_n| the Coulomb limit of Eq. 6 and the rolling torque of
// Eq. 7 scale with. One function for the scalar path and the pair kernel's lanes.
//
// The paper writes |F_n| and defines F_n as Eq. 5 (Hertz + dashpot). With adhesion that reading
// is not the only defensible one (docs/model.md, "Lessons from other DEM codes"): adhesive contact models load the contact with the
// elastic force plus the pull (μ (F_n + 2 F_c) in JKR-type friction), others use the net normal
// force including cohesion. The choice is the scene key forces.friction_load:
//   eq5               |Eq. 5 total| (elastic + dashpot; the default, as printed)
//   elastic           the elastic (Hertz) part only, ≥ 0 in contact
//   elastic_plus_vdw  elastic + |F_v|: the load the adhesion adds to the contact
//   net               |Eq. 5 total − |F_v||: the total normal force on the contact, cohesion
//                     included (≈ the weight carried, at rest)
// Validity: the same |F_n| feeds both laws; tangential and rolling friction stay switched off
// with the normal law. The default's bits do not depend on the other modes' terms.
#pragma once
#include <cmath>

namespace packsim {

enum class FrictionLoad { eq5, elastic, elastic_plus_vdw, net };

// A mode as the weights of |w_total F_eq5 + w_elastic F_elastic + w_pull |F_v||: arithmetic
// instead of a choice, so that the pair kernel's lanes carry no branch on the scene's mode (a
// runtime choice there made GCC split the loop into paths and give up vectorising it). The
// weights are 1, 0 or −1, so each mode's load has the bits of the direct expression: x·1 = x,
// x·0 = ±0 and y ± 0 = y (up to the sign of a zero, which |·| drops) for the finite terms of a
// contact.
struct FrictionLoadWeights {
  double eq5_total;
  double elastic;
  double vdw_pull;
};
constexpr FrictionLoadWeights friction_load_weights_of(FrictionLoad mode) {
  switch (mode) {
    case FrictionLoad::elastic: return {0.0, 1.0, 0.0};
    case FrictionLoad::elastic_plus_vdw: return {0.0, 1.0, 1.0};
    case FrictionLoad::net: return {1.0, 0.0, -1.0};
    case FrictionLoad::eq5: break;
  }
  return {1.0, 0.0, 0.0};
}

// |F_n| for Eqs. 6–7, N. eq5_total: the Eq. 5 force (its dashpot as the scheme applies it,
// clipped if the scene clips); elastic: its Hertz part; vdw_pull: |F_v| of the contact (0
// without van der Waals).
template <class T>
[[gnu::always_inline]] inline T friction_load(const FrictionLoadWeights& w, T eq5_total, T elastic, T vdw_pull) {
  return std::abs((w.eq5_total * eq5_total + w.elastic * elastic) + w.vdw_pull * vdw_pull);
}

}  // namespace packsim

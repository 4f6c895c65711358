// What a normal contact law gives for one contact: its elastic and damping terms, and the
// stiffness and dashpot coefficient the other laws and the implicit dashpot use.
#pragma once

namespace packsim {

template <class T>
struct NormalTerms {
  T stiffness;  // dF_elastic/dξ_n, N/m (the linear tangential spring's scale, the time step's)
  T elastic;    // ≥ 0, N
  T damping;    // −c (v_ij·n̂), N (> 0 while approaching)
  T dashpot;    // c, N s/m (the implicit dashpot's coefficient)
};

}  // namespace packsim

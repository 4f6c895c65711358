// /dashpot_warm of a checkpoint (state_hdf5.hpp): the warm start's impulses. Without them
// the next solve would start from zero and a resumed run would leave its own bits.
#include <cmath>
#include <string>

#include "io/state_hdf5.hpp"

namespace packsim {

using namespace state;

void save_dashpot_warm(hid_t group, const ImplicitDashpot& d) {
  write_dataset(group, "pair", d.warm_pair_);
  write_dataset(group, "floor", d.warm_floor_);
  write_attr(group, "builds", d.warm_builds_);
}

void load_dashpot_warm(hid_t group, ImplicitDashpot& d, std::size_t pairs, std::size_t n) {
  const Reader r(group, "/dashpot_warm");
  d.warm_pair_ = r.read_empty_or<double>("pair", pairs);
  d.warm_floor_ = r.read_empty_or<double>("floor", n);
  d.warm_builds_ = r.attr_int("builds");
  for (const auto* warm : {&d.warm_pair_, &d.warm_floor_})
    for (double x : *warm)
      if (!std::isfinite(x)) fail("dataset /dashpot_warm holds a non-finite value");
}

}  // namespace packsim

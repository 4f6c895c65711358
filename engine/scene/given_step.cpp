// Warnings for a given time step above the stability limits (see resolve.hpp).
#include <cmath>

#include "scene/resolve.hpp"

namespace packsim {

std::vector<std::string> given_step_warnings(const Scene& s, const TimeStepLimits& l) {
  std::vector<std::string> out;
  if (!s.time_step_s || *s.time_step_s == l.automatic_s) return out;
  const double dt = *s.time_step_s;
  const auto over = [&](const char* name, double limit, const char* what) {
    if (std::isfinite(limit) && dt > limit)
      out.push_back("time_step.value_s = " + format_double(dt) + " s is " + format_double(dt / limit) + " x the " +
                    what + " stability limit " + name + " = " + format_double(limit) +
                    " s (packsim check prints the limits): expect exit 3 or unphysical motion");
  };
  if (l.dashpot_binds) over("dashpot_s", l.dashpot_s, "explicit dashpot's");
  over("normal_elastic_s", l.normal_elastic_s, "normal contact's");
  over("tangential_elastic_s", l.tangential_elastic_s, "tangential spring's");
  over("vdw_well_s", l.vdw_well_s, "van der Waals well's");
  return out;
}

}  // namespace packsim

// Numerical-instability error: packsim exits with status 3 and the message names the remedy.
#pragma once
#include <stdexcept>

namespace packsim {

class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace packsim

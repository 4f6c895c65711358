// Error types of packstat. An InputError is the user's to fix (a file, a dataset, an option,
// an empty sample); the CLI prints its message and exits with status 2, writing nothing.
#pragma once
#include <stdexcept>
#include <string>

namespace packstat {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace packstat

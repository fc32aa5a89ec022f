#pragma once
// Errors that gnc-analyze reports as one line on stderr with exit code 2 (bad input: a file, a value).
#include <stdexcept>
#include <string>

namespace gnc::analyze {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace gnc::analyze

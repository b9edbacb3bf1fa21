#pragma once
// Errors that reach the user. InputError: the user's input is wrong (case file, voxel file,
// command-line value); its message already names file:line:column, key and expectation, and
// `proppant` exits with code 2. ExitRequest: a command finished with a non-zero status on
// purpose (a failed verification, a refused setup).
#include <stdexcept>
#include <string>

namespace proppant::app {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ExitRequest {
  int code;
};

}  // namespace proppant::app

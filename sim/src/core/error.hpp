// The two failures the command line maps to exit statuses: bad input (2) and a broken invariant
// of the simulation (3).
#pragma once
#include <stdexcept>

namespace chute {

// Bad input: carries "file:line: key 'a.b': message" and maps to exit status 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A broken invariant (overlap beyond tolerance, time not advancing): exit status 3.
struct InvariantError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace chute

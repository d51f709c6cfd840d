#pragma once
// Errors of the so3 library: a user's bad input is an exception carrying context; a programmer's
// mistake (a broken precondition) is an assert with a message.
#include <stdexcept>
#include <string>

namespace rotviz::so3 {

/// A value supplied by a user (a file, the command line) that is not a valid rotation or
/// coordinate: a zero quaternion, a non-finite number, an unknown Euler sequence, a matrix that is
/// not a rotation. The message says what was wrong and with which value.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rotviz::so3

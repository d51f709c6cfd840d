#pragma once
// A request that cannot be carried out (the command line's, or a Python call's): an option's value
// out of range, options that do not go together, an output path of the wrong kind.
#include "so3/error.hpp"

#include <string>

namespace rotviz {

class UsageError : public Error {
 public:
  explicit UsageError(const std::string& what) : Error(ErrorKind::usage, what) {}
};

}  // namespace rotviz

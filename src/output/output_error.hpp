#pragma once
#include "so3/error.hpp"

#include <string>

namespace rotviz {

// A failure to read or write an image or video: missing file, not a PNG, unwritable directory,
// full disk. One line for the CLI.
class OutputError : public Error {
 public:
  explicit OutputError(const std::string& what) : Error(ErrorKind::output, what) {}
};

}  // namespace rotviz

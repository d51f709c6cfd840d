#pragma once
#include <stdexcept>
#include <string>

namespace rotviz {

// A failure to read or write an image or video: missing file, not a PNG, unwritable directory,
// full disk. One line for the CLI.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace rotviz

#pragma once
#include <stdexcept>
#include <string>

namespace rotviz::scene {

// A problem with a scene file, a preset or a parameter value given by the user: the message
// says what was wrong, where, and what is allowed, in one line.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace rotviz::scene

#pragma once
#include "scene/user_text.hpp"

#include <stdexcept>
#include <string>

namespace rotviz::scene {

// A problem with a scene file, a preset or a parameter value given by the user: the message
// says what was wrong, where, and what is allowed, in one line. The message is kept printable
// (printable_text: valid UTF-8, no control characters) whatever user bytes it quotes.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(const std::string& what) : std::runtime_error(printable_text(what)) {}
};

}  // namespace rotviz::scene

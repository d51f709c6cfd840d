#pragma once
#include "scene/user_text.hpp"
#include "so3/error.hpp"

#include <string>

namespace rotviz::scene {

// A problem with a scene file, a preset or a parameter value given by the user: the message
// says what was wrong, where, and what is allowed, in one line. The message is kept printable
// (printable_text: valid UTF-8, no control characters) whatever user bytes it quotes.
class SceneError : public Error {
 public:
  explicit SceneError(const std::string& what) : Error(ErrorKind::scene, printable_text(what)) {}
};

/// `e` placed at `where`: "WHERE: MESSAGE", unless the message already begins with `where` (an
/// error found further in, which names its own, longer path).
inline SceneError placed(const std::string& where, const std::exception& e) {
  const std::string what = e.what();
  if (what.compare(0, where.size(), where) == 0) return SceneError(what);
  return SceneError(where + ": " + what);
}

/// The message of `e` without its leading "WHERE: " (for a caller that names the place itself).
inline std::string message_after(const std::string& where, const std::exception& e) {
  const std::string what = e.what();
  const std::string prefix = where + ": ";
  return what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what;
}

}  // namespace rotviz::scene

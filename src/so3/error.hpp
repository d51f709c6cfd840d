#pragma once
// The one root of rotviz's errors, and the errors of the so3 library.
//
// A user's or the environment's failure is an exception derived from rotviz::Error, whose kind
// says what failed; the CLI's one reporter (app/error_report.hpp) turns any of them into one
// line and an exit status. It lives here, in the lowest layer, so that every layer's error
// (scene::SceneError, RenderError, OutputError, so3::InputError, the app's UsageError) can
// derive from it. A programmer's mistake (a broken precondition) is an assert with a message.
#include <stdexcept>
#include <string>

namespace rotviz {

/// What failed.
enum class ErrorKind {
  usage,   ///< the command line: an option's value, options that do not go together
  input,   ///< a value that is not a valid rotation or coordinate (so3::InputError)
  scene,   ///< a scene file, preset, manifest or parameter value (scene::SceneError)
  render,  ///< the renderer: no context, a shader that does not compile (RenderError)
  output,  ///< reading or writing an image, video or file; a window (OutputError)
};

/// The root: a one-line message saying what was wrong, where, and what is allowed.
class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  ErrorKind kind() const noexcept { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace rotviz

namespace rotviz::so3 {

/// A value supplied by a user (a file, the command line) that is not a valid rotation or
/// coordinate: a zero quaternion, a non-finite number, an unknown Euler sequence, a matrix that is
/// not a rotation. The message says what was wrong and with which value.
class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(ErrorKind::input, what) {}
};

}  // namespace rotviz::so3

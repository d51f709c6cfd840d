#pragma once
// rotviz.SceneError with its place: `file`, `line`, `column` (from 1) and `path` (the JSON path,
// ".elements[2].color") as attributes, None where the error has none; the message placed as the
// command line places it ("scene.json.elements[2].color (line 14, column 16): unknown colour").
#include "scene/scene_error.hpp"

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

namespace rotviz::python {

/// A scene error and where it is.
struct PlacedSceneError : scene::SceneError {
  using scene::SceneError::SceneError;
  std::optional<std::string> file, path;
  std::optional<int> line, column;
};

/// `e` placed in the scene `origin` (a file's path, "<dict>", "preset NAME") whose JSON is `text`
/// (empty for a preset): the path always when the message names one; the file, line and column
/// for a scene file.
PlacedSceneError placed(const scene::SceneError& e, const std::string& origin,
                        const std::string& text, bool is_file);

/// Registers rotviz.SceneError (a subclass of `base`), raised with its place attributes.
void register_scene_error(pybind11::module_& m, pybind11::handle base);

}  // namespace rotviz::python

#include "python/scene_error_place.hpp"

#include "scene/json_location.hpp"

namespace py = pybind11;

namespace rotviz::python {

PlacedSceneError placed(const scene::SceneError& e, const std::string& origin,
                        const std::string& text, bool is_file) {
  const std::optional<scene::JsonPlace> place = scene::place_of(e.what(), origin, text);
  PlacedSceneError out(is_file ? scene::with_location(e.what(), origin, text) : e.what());
  if (is_file) out.file = origin;
  if (!place) return out;
  out.path = place->path;
  if (is_file) out.line = place->line, out.column = place->column;
  return out;
}

void register_scene_error(py::module_& m, py::handle base) {
  static py::exception<scene::SceneError> type(m, "SceneError", base.ptr());
  type.doc() =
      "A scene, preset or parameter that cannot be read or evaluated. Attributes: file "
      "(the scene file), line and column (from 1) and path (the JSON path of the value "
      "at fault), each None where the error has none.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scene::SceneError& e) {
      const auto* at = dynamic_cast<const PlacedSceneError*>(&e);
      py::object error = py::reinterpret_borrow<py::object>(type.ptr())(e.what());
      error.attr("file") = at && at->file ? py::cast(*at->file) : py::none();
      error.attr("path") = at && at->path ? py::cast(*at->path) : py::none();
      error.attr("line") = at && at->line ? py::cast(*at->line) : py::none();
      error.attr("column") = at && at->column ? py::cast(*at->column) : py::none();
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });
}

}  // namespace rotviz::python

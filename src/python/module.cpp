// The compiled part of the Python package `rotviz` (pybind11): the rotation math and the
// conversions on NumPy arrays, the presets, the image comparison. A thin binding: every function
// here calls the C++ layers (so3, scene, output) that the command line calls; the package's
// Python files (rotviz/__init__.py) only adapt arguments (shapes, scipy Rotation objects).
#include "figure/usage_error.hpp"
#include "image/image.hpp"
#include "output/image_diff.hpp"
#include "output/output_error.hpp"
#include "output/png.hpp"
#include "python/convert_arrays.hpp"
#include "python/diff_statistics.hpp"
#include "python/figure_object.hpp"
#include "python/golden_check.hpp"
#include "python/parameter_table.hpp"
#include "python/scene_error_place.hpp"
#include "python/track_object.hpp"
#include "render/render_error.hpp"
#include "scene/parameter.hpp"
#include "scene/preset.hpp"
#include "scene/scene_error.hpp"
#include "so3/error.hpp"
#include "so3/exp_log.hpp"
#include "so3/so3.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <string>
#include <vector>

namespace py = pybind11;

namespace rotviz::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using ByteArray = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

// values: a C-contiguous float64 array whose last axis (or last two, for matrices) hold one
// rotation; the leading axes are flattened. Returns one array per kind of `to`, shaped
// (rows, row_width(to[k])).
std::vector<py::array> convert(const DoubleArray& values, const std::string& from,
                               const std::vector<std::string>& to, bool read_scalar_first,
                               bool write_scalar_first, bool project) {
  const ArrayKind in = parse_array_kind(from);
  std::vector<ArrayKind> out_kinds;
  for (const std::string& k : to) out_kinds.push_back(parse_array_kind(k));
  const std::size_t width = row_width(in);
  if (values.size() % width != 0)
    throw so3::InputError("from_=\"" + from + "\" needs " + std::to_string(width) +
                          " values a rotation, got an array of " + std::to_string(values.size()));
  const std::size_t rows = static_cast<std::size_t>(values.size()) / width;
  std::vector<py::array> arrays;
  std::vector<double*> buffers;
  for (const ArrayKind& k : out_kinds) {
    DoubleArray a({rows, row_width(k)});
    buffers.push_back(a.mutable_data());
    arrays.push_back(a);
  }
  const double* data = values.data();
  {
    py::gil_scoped_release unlocked;
    convert_rows(data, rows, in, out_kinds, buffers,
                 {read_scalar_first, write_scalar_first, project});
  }
  return arrays;
}

// An H×W×4 uint8 array (straight alpha, row 0 at the top) as an Image.
Image image_of(const ByteArray& a, const char* name) {
  if (a.ndim() != 3 || a.shape(2) != 4)
    throw py::value_error(std::string(name) + " must be an H×W×4 uint8 array (RGBA)");
  Image image(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  std::memcpy(image.rgba.data(), a.data(), image.rgba.size());
  return image;
}

py::dict diff(const ByteArray& actual, const ByteArray& expected, int max_channel,
              double max_fraction) {
  return diff_statistics(compare(image_of(actual, "actual"), image_of(expected, "expected"),
                                 {max_channel, max_fraction}));
}

py::array load(const std::string& path) {
  const PngFile png = load_png(path);
  py::array_t<std::uint8_t> a({png.image.height, png.image.width, 4});
  std::memcpy(a.mutable_data(), png.image.rgba.data(), png.image.rgba.size());
  return a;
}

py::dict describe(const std::string& name) {
  const scene::SceneDescription s = scene::load_scene(name);
  py::dict d;
  d["name"] = s.name;
  d["title"] = s.title;
  d["description"] = s.description;
  d["parameters"] = parameter_table(s.parameters);
  return d;
}

}  // namespace
}  // namespace rotviz::python

PYBIND11_MODULE(_rotviz, m) {
  using namespace rotviz;
  m.doc() = "The compiled part of rotviz (see the package rotviz).";

  // One hierarchy: rotviz.Error, and under it one class per layer's error. Translators run
  // newest first, so the base (any other C++ runtime_error) is registered first.
  static py::exception<std::runtime_error> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "Every error rotviz raises (a RuntimeError); its kinds are its subclasses.";
  py::register_exception<so3::InputError>(m, "InputError", error.ptr()).doc() =
      "A value that is no rotation, or an unknown kind or shape of rotations.";
  python::register_scene_error(m, error);
  py::register_exception<RenderError>(m, "RenderError", error.ptr()).doc() =
      "The GL side: no context could be made, or this process was forked after it rendered.";
  py::register_exception<OutputError>(m, "OutputError", error.ptr()).doc() =
      "A file that cannot be read or written (nothing already there is damaged).";
  // A request that cannot be carried out (a frame out of range, options that do not go
  // together) is also a ValueError, as Python's own bad arguments are.
  {
    py::tuple bases = py::make_tuple(error, py::handle(PyExc_ValueError));
    static py::object usage = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc("rotviz._rotviz.UsageError",
                                  "A request that cannot be carried out (a frame out of range, "
                                  "options that do not go together); also a ValueError.",
                                  bases.ptr(), nullptr));
    m.attr("UsageError") = usage;
    py::register_exception_translator([](std::exception_ptr p) {
      try {
        if (p) std::rethrow_exception(p);
      } catch (const UsageError& e) {
        PyErr_SetString(usage.ptr(), e.what());
      }
    });
  }

  m.def("_convert", &python::convert, py::arg("values"), py::arg("from_"), py::arg("to"),
        py::arg("read_scalar_first"), py::arg("write_scalar_first"), py::arg("project"));
  m.def("_row_width",
        [](const std::string& kind) { return python::row_width(python::parse_array_kind(kind)); });
  m.def(
      "exp",
      [](const so3::Vector3& w) {
        if (!w.allFinite()) throw so3::InputError("exp: w must be finite");
        return so3::exp(w);
      },
      py::arg("w"),
      "exp(w) = I + sin|w| / |w| [w]x + (1 - cos|w|) / |w|^2 [w]x^2: the rotation matrix of the "
      "rotation vector w (a (3,) array).");
  m.def(
      "log",
      [](const so3::Matrix3& R) {
        if (!R.allFinite() || !so3::check(R).is_rotation)
          throw so3::InputError(
              "log: R must be a rotation matrix (||R^T R - I||_F <= 1e-06, det > 0)");
        return so3::log(so3::orthonormalize(R));
      },
      py::arg("R"),
      "The rotation vector w = u phi of a rotation matrix R, phi in [0, pi] (the inverse of "
      "exp).");
  m.def("hat", &so3::hat, py::arg("w"), "[w]x, the skew-symmetric matrix with [w]x p = w × p.");
  m.def("vee", &so3::vee, py::arg("W"), "The vector w of a skew-symmetric matrix W = [w]x.");
  m.def("presets", &scene::preset_names, "The names of the built-in scenes, sorted.");
  m.def("describe", &python::describe, py::arg("scene"),
        "A scene's name, title, description and parameters (name, type, default in radians for "
        "angles, min, max, choices), for a preset name or a scene file's path.");
  m.def("diff", &python::diff, py::arg("actual"), py::arg("expected"), py::arg("max_channel") = 3,
        py::arg("max_fraction") = 1e-4,
        "Compares two H×W×4 uint8 images by the rule of `rotviz diff` and `rotviz test`: equal "
        "pixels pass; else, both composited over grey, at most max_fraction of the pixels may "
        "differ by more than max_channel levels. Returns the numbers `rotviz diff` prints.");
  python::bind_track(m);
  python::bind_figure(m);
  python::bind_golden_check(m);
  m.def("load_png", &python::load, py::arg("path"),
        "A PNG file's pixels as an H×W×4 uint8 array (straight alpha, row 0 at the top).");
}

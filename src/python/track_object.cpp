#include "python/track_object.hpp"

#include "scene/user_text.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <string>

namespace py = pybind11;

namespace rotviz::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

scene::ArrayRows rows_kind(const std::string& kind) {
  if (kind == "quat") return scene::ArrayRows::quat;
  if (kind == "matrix") return scene::ArrayRows::matrix;
  if (kind == "rotvec") return scene::ArrayRows::rotvec;
  throw py::value_error("_track: kind '" + kind + "' is none of quat, matrix, rotvec");
}

// times (N,) and rows (N, width) as the package's rotviz.track shaped them.
Track make_track(const std::string& name, const DoubleArray& times, const DoubleArray& rows,
                 const std::string& kind, bool strict) {
  const scene::ArrayRows k = rows_kind(kind);
  const auto count = static_cast<std::size_t>(times.size());
  const std::size_t width = k == scene::ArrayRows::quat ? 4 : k == scene::ArrayRows::matrix ? 9 : 3;
  if (static_cast<std::size_t>(rows.size()) != count * width)
    throw py::value_error("_track: " + std::to_string(rows.size()) + " values for " +
                          std::to_string(count) + " times of " + kind);
  scene::OrientationLog log;
  {
    py::gil_scoped_release unlocked;
    log = scene::array_log(name, times.data(), rows.data(), count, k, strict);
  }
  return Track{std::make_shared<const scene::OrientationLog>(std::move(log))};
}

std::string seconds(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

}  // namespace

void bind_track(py::module_& m) {
  py::class_<Track>(m, "Track", R"(Timed rotations held in memory, made by ``rotviz.track``.

A scene's data track reads it as it reads a recorded log (docs/recorded-orientations.md): between
two samples the rotation is their slerp (the shorter arc), before the first sample the first,
after the last the last.)")
      .def("__len__", [](const Track& t) { return t.log->times.size(); })
      .def_property_readonly(
          "name", [](const Track& t) { return t.log->file; }, "The name its messages give it.")
      .def_property_readonly(
          "t0", [](const Track& t) { return t.log->t0; }, "The first sample's time, in seconds.")
      .def_property_readonly(
          "times",
          [](const Track& t) {
            return py::array_t<double>(static_cast<py::ssize_t>(t.log->times.size()),
                                       t.log->times.data());
          },
          "The samples' times in seconds from the first sample (a copy): repeated times dropped.")
      .def_property_readonly(
          "quats",
          [](const Track& t) {
            const auto n = static_cast<py::ssize_t>(t.log->rotations.size());
            py::array_t<double> q({n, py::ssize_t{4}});
            auto out = q.mutable_unchecked<2>();
            for (py::ssize_t i = 0; i < n; ++i) {
              const so3::Quaternion& r = t.log->rotations[static_cast<std::size_t>(i)];
              out(i, 0) = r.w, out(i, 1) = r.x, out(i, 2) = r.y, out(i, 3) = r.z;
            }
            return q;
          },
          "The samples' unit quaternions [w, x, y, z] (a copy), signs made continuous (the dot "
          "of neighbours >= 0), as a data track interpolates them.")
      .def_property_readonly(
          "warnings", [](const Track& t) { return t.log->warnings; },
          "One line for each problem that was not an error (a repeated time, dropped).")
      .def("__repr__", [](const Track& t) {
        return "<rotviz.Track '" + scene::printable_text(t.log->file) +
               "': " + std::to_string(t.log->times.size()) + " samples over " +
               seconds(t.log->times.back()) + " s>";
      });
  m.def("_track", &make_track, py::arg("name"), py::arg("times"), py::arg("rows"), py::arg("kind"),
        py::arg("strict"));
}

}  // namespace rotviz::python

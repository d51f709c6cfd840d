#include "python/parameter_table.hpp"

#include <pybind11/stl.h>

namespace py = pybind11;

namespace rotviz::python {

py::object value_of(const scene::ParameterValue& v) {
  if (const double* d = std::get_if<double>(&v)) return py::float_(*d);
  if (const bool* b = std::get_if<bool>(&v)) return py::bool_(*b);
  if (const auto* x = std::get_if<Eigen::Vector3d>(&v))
    return py::make_tuple((*x)[0], (*x)[1], (*x)[2]);
  return py::str(std::get<std::string>(v));
}

py::list parameter_table(const std::vector<scene::ParameterSpec>& specs,
                         const scene::ParameterSet* values) {
  py::list parameters;
  for (const scene::ParameterSpec& p : specs) {
    py::dict d;
    d["name"] = p.name;
    d["type"] = scene::to_string(p.type);
    d["default"] = value_of(p.default_value);
    d["description"] = p.description;
    d["min"] = p.min ? py::object(py::float_(*p.min)) : py::none();
    d["max"] = p.max ? py::object(py::float_(*p.max)) : py::none();
    d["choices"] = p.choices;
    if (values) d["value"] = value_of(values->get(p.name));
    parameters.append(d);
  }
  return parameters;
}

}  // namespace rotviz::python

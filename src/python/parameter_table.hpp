#pragma once
// A scene's parameters as Python sees them (rotviz.describe, Figure.describe): one dict a
// parameter with its name, type, default, description, range and choices, and the value a figure
// gives it. Angles in radians, vectors as 3-tuples, integers as floats (as the scene holds them).
#include "scene/parameter.hpp"

#include <pybind11/pybind11.h>

#include <vector>

namespace rotviz::python {

/// A parameter value as a Python object: float, bool, (x, y, z) or str.
pybind11::object value_of(const scene::ParameterValue& v);

/// One dict a parameter of `specs`, in their order; with `values`, each also has "value".
pybind11::list parameter_table(const std::vector<scene::ParameterSpec>& specs,
                               const scene::ParameterSet* values = nullptr);

}  // namespace rotviz::python

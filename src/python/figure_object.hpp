#pragma once
// rotviz.Figure: a figure::Figure made from Python arguments, and what it becomes (an array, a
// PNG, SVG, PDF, a sequence or a video), drawn with the process's one GL context.
#include <pybind11/pybind11.h>

namespace rotviz::python {

/// Adds the class Figure to the module.
void bind_figure(pybind11::module_& m);

}  // namespace rotviz::python

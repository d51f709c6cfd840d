#pragma once
// The numbers of an image comparison as the Python dict rotviz.diff returns (and a golden check's
// `statistics`): same_size, identical, largest, beyond, fraction, rms, passed.
#include "output/image_diff.hpp"

#include <pybind11/pybind11.h>

namespace rotviz::python {

pybind11::dict diff_statistics(const DiffResult& d);

}  // namespace rotviz::python

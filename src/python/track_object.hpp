#pragma once
// rotviz.Track: a log of timed rotations held in memory (made from NumPy arrays by rotviz.track),
// read by a scene's data track as a recorded log is (scene/data_track.hpp): the same checks, the
// same slerp between samples.
#include "scene/orientation_log.hpp"

#include <pybind11/pybind11.h>

#include <memory>

namespace rotviz::python {

/// What a Python Track holds: the log, shared with every figure that reads it.
struct Track {
  std::shared_ptr<const scene::OrientationLog> log;
};

/// Adds the class Track and the function _track to the module.
void bind_track(pybind11::module_& m);

}  // namespace rotviz::python

#pragma once
// A scene file written back with the values a user chose (the viewer's "Save scene"): the same
// JSON with each parameter's default, the camera block, "labels", "show_title" and the
// readout's "show" set from the parameter values, so `rotviz render SAVED.json` with no --set
// draws what was on screen.
#include "scene/parameter.hpp"

#include <string>

namespace rotviz::scene {

/// `source` (a scene's JSON, as parsed) with the defaults replaced by `params`' values.
/// Precondition: `params` was made from the scene parsed from `source`.
std::string with_values(const std::string& source, const ParameterSet& params);

}  // namespace rotviz::scene

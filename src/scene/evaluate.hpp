#pragma once
// From description and parameter values to the Scene at one frame.
#include "scene/parameter.hpp"
#include "scene/scene.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_limits.hpp"

namespace rotviz::scene {

/// The timeline's frame count for these parameters; throws SceneError outside [1, kMaxFrames].
int frame_count(const SceneDescription& d, const ParameterSet& params);
/// The frame of the still figure: round(still · (frames − 1)), or · frames for a loop.
int still_frame(const SceneDescription& d, const ParameterSet& params);
/// Normalized time t of `frame` (see Timeline::loop).
double time_of(const SceneDescription& d, int frame, int frames);

/// The scene at `frame`. Expressions see the parameters and t, frame, frames, time (seconds).
/// Throws SceneError naming the element for any evaluation failure.
Scene evaluate(const SceneDescription& d, const ParameterSet& params, int frame);

}  // namespace rotviz::scene

#pragma once
// From description and parameter values to the Scene at one frame.
#include "scene/parameter.hpp"
#include "scene/scene.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_limits.hpp"
#include "scene/work_budget.hpp"

namespace rotviz::scene {

/// The timeline's frame count for these parameters; throws SceneError outside [1, kMaxFrames].
int frame_count(const SceneDescription& d, const ParameterSet& params);
/// The frame of the still figure: round(still · (frames − 1)), or · frames for a loop.
int still_frame(const SceneDescription& d, const ParameterSet& params);
/// Normalized time t of `frame` (see Timeline::loop).
double time_of(const SceneDescription& d, int frame, int frames);

/// The scene at `frame`. Expressions see the parameters and t, frame, frames, time (seconds).
/// Throws SceneError naming the element for any evaluation failure, the work budget
/// (kMaxFrameWork) included; EvaluationStopped when `stop` reports a signal (it is asked
/// between elements and every kStopCheckUnits units of work).
Scene evaluate(const SceneDescription& d, const ParameterSet& params, int frame,
               const StopCheck& stop = {});
/// The same within `budget` (a frame's is WorkBudget(stop)); budget.used() is then the work the
/// frame took.
Scene evaluate(const SceneDescription& d, const ParameterSet& params, int frame,
               WorkBudget& budget);

}  // namespace rotviz::scene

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
/// The frame nearest to normalized time `t` in [0, 1], by still_frame's rule; the frame nearest to
/// `seconds` (the variable `time`, frame / fps), round(seconds · fps). Throw SceneError ("t = 1.5
/// is outside 0..1", "time = 9 s is outside 0..6 s, frames 0..180") for a time outside the
/// timeline, NaN included.
int frame_at_t(const SceneDescription& d, const ParameterSet& params, double t);
int frame_at_time(const SceneDescription& d, const ParameterSet& params, double seconds);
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

#pragma once
// One figure of a manifest made into pixels by the figure layer, as `rotviz render` makes it: one
// frame (`--frame N`, or the scene's still), or a strip of frames (`--strip LIST`), at `size`,
// with `--supersample K` and `--transparent`.
#include "app/commands/scene_arguments.hpp"
#include "app/test/manifest.hpp"
#include "figure/figure.hpp"
#include "scene/work_budget.hpp"

#include <optional>

namespace rotviz {

/// The manifest's figure as the figure layer's Figure, and the strip it shows, if any.
struct FigureScene {
  Figure figure;
  std::optional<Tiles> strip;  // a strip of frames (the manifest's "frames")
  SceneArguments source;       // the scene as read: its errors at render time are located in it
};

/// Loads the scene and applies the values; throws ManifestError naming the manifest and the
/// figure for a scene that does not exist or cannot be read, a bad value, a frame out of range
/// or a strip beyond the size limits.
FigureScene load_figure(const Manifest& manifest, const FigureSpec& spec);

/// Renders the figure through the figure layer (render_image, render_tiles), so it is what
/// `rotviz render` makes by construction. Precondition: `renderer`'s context is current. Throws
/// RenderError or SceneError (a frame that cannot be evaluated, with the line and column of its
/// place in the scene file, as `rotviz render` says it), scene::EvaluationStopped when `stop`
/// asks.
Image render_figure(const FigureScene& scene, Renderer& renderer,
                    const scene::StopCheck& stop = {});

}  // namespace rotviz

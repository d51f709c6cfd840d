#pragma once
// One figure of a manifest made into pixels, exactly as `rotviz render` makes it: one frame
// (`--frame N`, or the scene's still), or a strip of frames (`--strip LIST`), at `size`, with
// `--supersample K` and `--transparent`.
#include "app/commands/scene_arguments.hpp"
#include "app/test/manifest.hpp"
#include "render/renderer.hpp"
#include "scene/work_budget.hpp"

#include <vector>

namespace rotviz {

/// The figure's scene with its parameter values, and the frames it shows.
struct FigureScene {
  LoadedScene scene;
  std::vector<int> frames;  // one, or a strip's
  bool strip = false;
};

/// Loads the scene and applies the values; throws ManifestError naming the manifest and the
/// figure for a scene that does not exist or cannot be read, a bad value, a frame out of range
/// or a strip beyond the size limits.
FigureScene load_figure(const Manifest& manifest, const FigureSpec& figure);

/// Renders the figure. Precondition: `renderer`'s context is current. Throws RenderError or
/// SceneError (a frame that cannot be evaluated), scene::EvaluationStopped when `stop` asks.
Image render_figure(const FigureSpec& figure, const FigureScene& scene, Renderer& renderer,
                    const scene::StopCheck& stop = {});

}  // namespace rotviz

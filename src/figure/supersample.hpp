#pragma once
// --supersample K: render K× wider and taller with MSAA, then filter down (output/downsample).
#include "figure/frame_range.hpp"
#include "render/renderer.hpp"

namespace rotviz {

/// Throws UsageError when K is outside 1..kMaxSupersample or K × size exceeds the
/// renderer's limits (each side ≤ kMaxRenderSide, area ≤ kMaxRenderPixels).
void check_supersample(const Size& size, int k);

/// A renderer at K× the output size whose frames are filtered down to `options`' size.
class SupersampledRenderer {
 public:
  /// Precondition: check_supersample(size of options, k) passed; `renderer` outlives this.
  SupersampledRenderer(Renderer& renderer, const RenderOptions& options, int k);
  /// `out` is resized to the output size.
  void render(const scene::Scene& scene, Image& out);

 private:
  Renderer& renderer_;
  RenderOptions options_;  // at K× the output size
  int k_;
  Image large_;  // the K× frame, kept between frames
};

}  // namespace rotviz

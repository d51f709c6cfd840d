#include "figure/supersample.hpp"

#include "figure/usage_error.hpp"
#include "output/downsample.hpp"

#include <stdexcept>
#include <string>

namespace rotviz {

void check_supersample(const Size& size, int k) {
  if (k < 1 || k > kMaxSupersample) {
    throw UsageError("--supersample " + std::to_string(k) + ": expected 1.." +
                     std::to_string(kMaxSupersample));
  }
  const long w = static_cast<long>(size.width) * k, h = static_cast<long>(size.height) * k;
  if (w > kMaxRenderSide || h > kMaxRenderSide || w * h > kMaxRenderPixels) {
    throw UsageError("--supersample " + std::to_string(k) + " at " + std::to_string(size.width) +
                     "x" + std::to_string(size.height) + " renders " + std::to_string(w) + "x" +
                     std::to_string(h) + " pixels; each side may be at most " +
                     std::to_string(kMaxRenderSide) +
                     " and the area at most 8192x8192: use a smaller --size or factor");
  }
}

SupersampledRenderer::SupersampledRenderer(Renderer& renderer, const RenderOptions& options, int k)
    : renderer_(renderer), options_(options), k_(k) {
  options_.width *= k;
  options_.height *= k;
}

void SupersampledRenderer::render(const scene::Scene& scene, Image& out) {
  if (k_ == 1) {
    renderer_.render(scene, options_, out);
    return;
  }
  renderer_.render(scene, options_, large_);
  downsample(large_, k_, out);
}

}  // namespace rotviz

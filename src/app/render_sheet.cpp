#include "app/render_sheet.hpp"

#include "app/progress.hpp"
#include "app/supersample.hpp"
#include "output/png.hpp"
#include "render/context.hpp"
#include "scene/evaluate.hpp"

#include <cstdio>

namespace rotviz {

int render_sheet(const LoadedScene& scene, const std::vector<int>& frames,
                 const SheetLayout& layout, const RenderOptions& options, int supersample,
                 const std::string& out, const PngWriteOptions& png, bool quiet,
                 InterruptSignals& signals) {
  std::vector<scene::Scene> scenes;
  for (int f : frames) scenes.push_back(scene::evaluate(scene.description, scene.params, f));

  Progress progress(static_cast<int>(frames.size()), quiet);
  Context context;
  Renderer gl_renderer(context);
  SupersampledRenderer renderer(gl_renderer, options, supersample);
  Image sheet = blank_sheet(layout, options.transparent);
  Image tile;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (const int signal = signals.received(); signal != 0) {
      progress.end();
      std::fprintf(stderr, "rotviz: stopped by %s; %s was not written\n", signal_name(signal),
                   out.c_str());
      return interrupted_status(signal);
    }
    renderer.render(scenes[i], tile);
    place_tile(sheet, layout, static_cast<int>(i), tile);
    progress.frame_done();
  }
  save_png(out, sheet, png);
  progress.summary(static_cast<int>(frames.size()), out);
  return 0;
}

}  // namespace rotviz

#include "app/animation/render_sheet.hpp"

#include "app/animation/progress.hpp"
#include "app/animation/supersample.hpp"
#include "output/png.hpp"
#include "render/context.hpp"
#include "scene/evaluate.hpp"
#include "scene/text_template.hpp"

#include <algorithm>

#include <cstdio>

namespace rotviz {

scene::Scene sheet_tile_scene(const LoadedScene& scene, int frame, const scene::StopCheck& stop) {
  scene::Scene tile = scene::evaluate(scene.description, scene.params, frame, stop);
  tile.title.clear();
  tile.caption.clear();
  return tile;
}

int render_sheet(const LoadedScene& scene, const std::vector<int>& frames,
                 const SheetLayout& layout, const RenderOptions& options, int supersample,
                 const std::string& out, const PngWriteOptions& png, bool quiet,
                 InterruptSignals& signals) {
  // The band under each tile says its frame and time.
  std::vector<scene::Scene> scenes;
  for (int f : frames) scenes.push_back(sheet_tile_scene(scene, f, signals.stop_check()));

  Progress progress(static_cast<int>(frames.size()), quiet);
  Context context;
  Renderer gl_renderer(context);
  SupersampledRenderer renderer(gl_renderer, options, supersample);
  Image sheet = blank_sheet(layout, options.transparent);
  Image tile, band;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (const int signal = signals.received(); signal != 0) {
      progress.end();
      std::fprintf(stderr, "rotviz: stopped by %s; %s was not written\n", signal_name(signal),
                   out.c_str());
      return interrupted_status(signal);
    }
    renderer.render(scenes[i], tile);
    place_tile(sheet, layout, static_cast<int>(i), tile);
    if (layout.caption_height > 0) {
      RenderOptions band_options = options;
      band_options.width = layout.tile_width;
      band_options.height = layout.caption_height;
      const std::string caption =
          "frame " + std::to_string(frames[i]) + " · " +
          scene::format_number(frames[i] / scene.description.timeline.fps, 2) + " s";
      // The caption font is 2.7% of the figure height it is sized for: 20 band heights make
      // it about half the band.
      gl_renderer.render_band(caption, band_options, 20 * layout.caption_height, band);
      place_caption(sheet, layout, static_cast<int>(i), band);
    }
    progress.frame_done();
  }
  save_png(out, sheet, png);
  progress.summary(static_cast<int>(frames.size()), out);
  return 0;
}

}  // namespace rotviz

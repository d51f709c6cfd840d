// render_tiles and write_tiles_png (figure.hpp): chosen frames of a figure tiled into one image,
// a handout strip or a contact sheet.
#include "figure/figure.hpp"
#include "figure/figure_record.hpp"
#include "figure/supersample.hpp"
#include "output/png.hpp"
#include "scene/evaluate.hpp"
#include "scene/text_template.hpp"

#include <string>
#include <vector>

namespace rotviz {
namespace {

// Frame `frame` as a tile: without the title and caption, which would repeat in every cell.
scene::Scene tile_scene(const Figure& figure, int frame, const scene::StopCheck& stop) {
  scene::Scene tile = scene::evaluate(figure.scene, figure.values, frame, stop);
  tile.title.clear();
  tile.caption.clear();
  return tile;
}

}  // namespace

SheetLayout tiles_layout(const Figure& figure, const Tiles& tiles, const std::string& option) {
  const int count = static_cast<int>(tiles.frames.size());
  const SheetLayout layout =
      tiles.strip ? strip_layout(count, figure.size.width, figure.size.height)
                  : sheet_layout(count, tiles.columns, figure.size.width, figure.size.height);
  check_sheet_size(layout, option);
  return layout;
}

std::optional<Image> render_tiles(Renderer& renderer, const Figure& figure, const Tiles& tiles,
                                  const scene::StopCheck& stop, const FigureProgress& progress) {
  check_supersample(figure.size, figure.supersample);
  const SheetLayout layout = tiles_layout(figure, tiles, tiles.strip ? "--strip" : "--sheet");
  // Every tile evaluated first: a bad value stops the sheet before any pixel.
  std::vector<scene::Scene> scenes;
  for (int f : tiles.frames) scenes.push_back(tile_scene(figure, f, stop));

  RenderOptions options;
  options.width = figure.size.width;
  options.height = figure.size.height;
  options.transparent = figure.transparent;
  if (progress.started) progress.started(static_cast<int>(scenes.size()));
  SupersampledRenderer supersampled(renderer, options, figure.supersample);
  Image sheet = blank_sheet(layout, options.transparent);
  Image tile, band;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (stop && stop() != 0) return std::nullopt;
    supersampled.render(scenes[i], tile);
    place_tile(sheet, layout, static_cast<int>(i), tile);
    if (layout.caption_height > 0) {  // the band under each tile says its frame and time
      RenderOptions band_options = options;
      band_options.width = layout.tile_width;
      band_options.height = layout.caption_height;
      const std::string caption =
          "frame " + std::to_string(tiles.frames[i]) + " · " +
          scene::format_number(tiles.frames[i] / figure.scene.timeline.fps, 2) + " s";
      // The caption font is 2.7% of the figure height it is sized for: 20 band heights make
      // it about half the band.
      renderer.render_band(caption, band_options, 20 * layout.caption_height, band);
      place_caption(sheet, layout, static_cast<int>(i), band);
    }
    if (progress.frame_done) progress.frame_done();
  }
  return sheet;
}

bool write_tiles_png(const std::filesystem::path& out, const Image& image, const Figure& figure,
                     const Tiles& tiles) {
  // A strip records its frames; a sheet records the figure alone (as it always has).
  const PngWriteOptions png =
      figure_png_options(figure, std::nullopt, tiles.strip ? tiles.text : "");
  save_png(out.string(), image, png);
  return figure_recordable(figure);
}

}  // namespace rotviz

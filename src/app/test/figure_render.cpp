#include "app/test/figure_render.hpp"

#include "app/animation/contact_sheet.hpp"
#include "app/animation/render_sheet.hpp"
#include "app/animation/supersample.hpp"
#include "app/usage_error.hpp"
#include "output/output_error.hpp"
#include "scene/evaluate.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <unistd.h>
#include <cstdio>
#include <memory>

namespace rotviz {

namespace {

// The scene file's text, read through the manifest's confinement (never a file outside its
// folders, whatever links lie on the way).
std::string scene_file_text(const Manifest& manifest, const FigureSpec& figure) {
  const int fd = manifest.files->open_file(figure.scene_label);
  if (fd < 0) throw scene::SceneError("'" + figure.scene_label + "' does not exist");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(fdopen(fd, "rb"), &std::fclose);
  if (!in) {
    close(fd);
    throw scene::SceneError("cannot read '" + figure.scene_label + "'");
  }
  std::string text;
  char buffer[65536];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, in.get())) > 0) {
    text.append(buffer, n);
    if (text.size() > scene::kMaxSceneFileBytes) {
      throw scene::SceneError("'" + figure.scene_label + "' is larger than " +
                              std::to_string(scene::kMaxSceneFileBytes) + " bytes, the limit");
    }
  }
  if (std::ferror(in.get())) throw scene::SceneError("cannot read '" + figure.scene_label + "'");
  if (text.empty()) throw scene::SceneError("'" + figure.scene_label + "' is empty");
  return text;
}

}  // namespace

FigureScene load_figure(const Manifest& manifest, const FigureSpec& figure) {
  const std::string where =
      manifest.path.string() + ": figure '" + figure.name + "' (scene " + figure.scene_label + ")";
  try {
    SceneArguments args{figure.scene_label, figure.assignments, figure.degrees, {}};
    if (figure.scene_file) args.text = scene_file_text(manifest, figure);
    FigureScene s{load_scene(args), {}, !figure.frames.empty()};
    const int count = scene::frame_count(s.scene.description, s.scene.params);
    if (s.strip) {
      s.frames = parse_frame_list("frames", figure.frames, count);
      const SheetLayout layout =
          strip_layout(static_cast<int>(s.frames.size()), figure.size.width, figure.size.height);
      check_sheet_size(layout, "frames");
    } else {
      const int f =
          figure.frame ? *figure.frame : scene::still_frame(s.scene.description, s.scene.params);
      if (f < 0 || f >= count) {
        throw UsageError("frame " + std::to_string(f) + ": the scene has frames 0.." +
                         std::to_string(count - 1));
      }
      s.frames = {f};
    }
    return s;
  } catch (const scene::SceneError& e) {
    throw ManifestError(where + ": " + e.what());
  } catch (const UsageError& e) {
    throw ManifestError(where + ": " + e.what());
  } catch (const OutputError& e) {
    throw ManifestError(where + ": " + e.what());
  }
}

Image render_figure(const FigureSpec& figure, const FigureScene& s, Renderer& renderer,
                    const scene::StopCheck& stop) {
  RenderOptions options;
  options.width = figure.size.width;
  options.height = figure.size.height;
  options.transparent = figure.transparent;
  SupersampledRenderer supersampled(renderer, options, figure.supersample);
  Image image;
  if (!s.strip) {
    supersampled.render(scene::evaluate(s.scene.description, s.scene.params, s.frames[0], stop),
                        image);
    return image;
  }
  const int count = static_cast<int>(s.frames.size());
  const SheetLayout layout = strip_layout(count, options.width, options.height);
  Image strip = blank_sheet(layout, options.transparent);
  for (int i = 0; i < count; ++i) {
    supersampled.render(sheet_tile_scene(s.scene, s.frames[i], stop), image);
    place_tile(strip, layout, i, image);
  }
  return strip;
}

}  // namespace rotviz

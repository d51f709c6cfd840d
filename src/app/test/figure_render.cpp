#include "app/test/figure_render.hpp"

#include "figure/usage_error.hpp"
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

FigureScene load_figure(const Manifest& manifest, const FigureSpec& spec) {
  const std::string where =
      manifest.path.string() + ": figure '" + spec.name + "' (scene " + spec.scene_label + ")";
  try {
    SceneArguments args{spec.scene_label, spec.assignments, spec.degrees, {}};
    if (spec.scene_file) args.text = scene_file_text(manifest, spec);
    LoadedScene loaded = load_scene(args);
    FigureScene s{Figure(std::move(loaded.description), std::move(loaded.params)), {}, args};
    s.figure.frame = spec.frame;
    s.figure.size = spec.size;
    s.figure.transparent = spec.transparent;
    s.figure.supersample = spec.supersample;
    if (spec.frames.empty()) {
      figure_frame(s.figure, "frame");
    } else {
      Tiles strip;
      strip.frames = parse_frame_list("frames", spec.frames,
                                      scene::frame_count(s.figure.scene, s.figure.values));
      strip.text = spec.frames;
      tiles_layout(s.figure, strip, "frames");
      s.strip = std::move(strip);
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

Image render_figure(const FigureScene& s, Renderer& renderer, const scene::StopCheck& stop) {
  try {
    if (!s.strip) return render_image(renderer, s.figure, stop);
    std::optional<Image> strip = render_tiles(renderer, s.figure, *s.strip, stop);
    if (!strip) throw scene::EvaluationStopped(stop());  // between two tiles, as inside one
    return std::move(*strip);
  } catch (const scene::SceneError& e) {
    throw scene::SceneError(located(e, s.source));
  }
}

}  // namespace rotviz

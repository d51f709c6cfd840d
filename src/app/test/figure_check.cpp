#include "app/test/figure_check.hpp"

#include "app/test/figure_render.hpp"
#include "output/png.hpp"
#include "render/render_error.hpp"
#include "scene/scene_error.hpp"
#include "suite/golden_comparison.hpp"

#include <chrono>

namespace rotviz {

FigureResult check_figure(const Manifest& manifest, const FigureSpec& figure, Renderer& renderer,
                          const Directory& figures, bool update, const scene::StopCheck& stop) {
  const auto start = std::chrono::steady_clock::now();
  FigureResult r;
  Image actual;
  try {
    actual = render_figure(load_figure(manifest, figure), renderer, stop);
  } catch (const ManifestError& e) {
    r.message = e.what();
  } catch (const scene::SceneError& e) {
    r.message = e.what();
  } catch (const RenderError& e) {
    r.message = std::string("render error: ") + e.what();
  }
  if (!r.message.empty()) {
    remove_report_images(figures, figure);
    r.verdict = Verdict::error;
  } else {
    // The golden through the manifest's confinement.
    r = compare_with_golden(
        actual, figure, [&] { return manifest.files->open_file(figure.golden_label); }, figures);
    if (update && !passed(r.verdict)) {
      const auto [dir, name] = manifest.files->parent_of(figure.golden_label, true);
      save_png(dir, name, actual);
      r.updated = true;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace rotviz

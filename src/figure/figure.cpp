// One frame of a figure (figure.hpp): its frame, its pixels, its PNG and vector files, and the
// default place of every file a figure becomes.
#include "figure/figure.hpp"
#include "figure/usage_error.hpp"

#include "figure/figure_record.hpp"
#include "figure/output_directory.hpp"
#include "figure/supersample.hpp"
#include "output/latex_overlay.hpp"
#include "output/pdf_writer.hpp"
#include "output/png.hpp"
#include "output/svg_writer.hpp"
#include "scene/evaluate.hpp"
#include "vector/build_display_list.hpp"

#include <optional>
#include <stdexcept>
#include <string>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

RenderOptions render_options(const Figure& figure) {
  RenderOptions options;
  options.width = figure.size.width;
  options.height = figure.size.height;
  options.transparent = figure.transparent;
  return options;
}

// The largest type scale up to `options.type_scale`, in steps of 5%, at which the figure's text
// fits its page (latex_text_fits), down to a quarter of it: a wide table in a figure set at
// \linewidth takes a smaller type than the document's.
double fitted_type_scale(Renderer& renderer, const scene::Scene& scene, RenderOptions options) {
  const double wanted = options.type_scale;
  while (options.type_scale > 0.25 * wanted &&
         !latex_text_fits(renderer.text_layout(scene, options), options.width, options.height)) {
    options.type_scale *= 0.95;
  }
  return options.type_scale;
}

// The directory `out` lies in, created if needed and checked to be writable.
void prepare_parent(const fs::path& out) {
  prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
}

const char* vector_extension(VectorFormat format) {
  return format == VectorFormat::svg ? "svg" : "pdf";
}

// A vector figure has no background and no pixels to supersample.
void check_vector(const Figure& figure, VectorFormat format) {
  const std::string kind = vector_extension(format);
  if (figure.transparent) {
    throw UsageError("--transparent: a ." + kind +
                     " figure has no background (the page shows through); it applies "
                     "to PNG and video");
  }
  if (figure.supersample != 1) {
    throw UsageError("--supersample: a ." + kind +
                     " figure is resolution-free; it applies to PNG and video");
  }
}

}  // namespace

int figure_frame(const Figure& figure, const std::string& option) {
  check_supersample(figure.size, figure.supersample);
  const int frames = scene::frame_count(figure.scene, figure.values);
  const int f = figure.frame ? *figure.frame : scene::still_frame(figure.scene, figure.values);
  if (f < 0 || f >= frames) {
    throw UsageError(option + " " + std::to_string(f) + ": the scene has frames 0.." +
                     std::to_string(frames - 1));
  }
  return f;
}

scene::Scene evaluate_figure(const Figure& figure, const scene::StopCheck& stop) {
  return scene::evaluate(figure.scene, figure.values, figure_frame(figure), stop);
}

Image render_image(Renderer& renderer, const Figure& figure, const scene::Scene& scene,
                   Image reuse) {
  // The image holds no previous frame (a new one, or another figure's), so the dirty region
  // (which keeps the previous frame's pixels outside it) is off: with it, a figure drawn again
  // with nothing moving and no text came out blank, OSMesa copying nothing into the new buffer.
  RenderOptions options = render_options(figure);
  options.dirty_region = false;
  SupersampledRenderer supersampled(renderer, options, figure.supersample);
  supersampled.render(scene, reuse);
  return reuse;
}

Image render_image(Renderer& renderer, const Figure& figure, const scene::StopCheck& stop,
                   Image reuse) {
  return render_image(renderer, figure, evaluate_figure(figure, stop), std::move(reuse));
}

bool write_figure_png(const fs::path& out, const Image& image, const Figure& figure, int frame) {
  prepare_parent(out);
  save_png(out.string(), image, figure_png_options(figure, frame, ""));
  return figure_recordable(figure);
}

void write_vector(Renderer& renderer, const Figure& figure, const fs::path& out,
                  VectorFormat format, const scene::StopCheck& stop) {
  check_vector(figure, format);
  const int f = figure_frame(figure);
  prepare_parent(out);
  write_vector(renderer, figure, scene::evaluate(figure.scene, figure.values, f, stop),
               {{out, format}});
}

void write_vector(Renderer& renderer, const Figure& figure, const scene::Scene& scene,
                  const std::vector<VectorFile>& files) {
  std::optional<LatexWidth> document_width;
  for (const VectorFile& file : files) {
    check_vector(figure, file.format);
    if (file.format == VectorFormat::pdf_latex && !document_width) {
      document_width = latex_width(
          figure.latex_width.empty() ? kLatexDefaultWidth : figure.latex_width, "--latex-width");
    }
  }
  const RenderOptions options = render_options(figure);
  const DisplayList list = build_display_list(renderer, scene, options);
  // With the overlay, the text is laid out for the figure's width in the document.
  std::optional<DisplayList> laid_out;
  if (document_width) {
    RenderOptions latex_options = options;
    latex_options.type_scale =
        latex_type_scale(options.width, options.height, document_width->points, "--latex-width");
    latex_options.type_scale = fitted_type_scale(renderer, scene, latex_options);
    laid_out = build_display_list(renderer, scene, latex_options);
  }
  for (const VectorFile& file : files) {
    const std::string out = file.out.string();
    switch (file.format) {
      case VectorFormat::svg:
        write_svg(out, list, figure.dpi);
        break;
      case VectorFormat::pdf:
        write_pdf(out, list, figure.dpi, true);
        break;
      case VectorFormat::pdf_latex: {
        // The overlay first: should the PDF fail, no .pdf_tex points at an old figure.
        const std::string tex = out + "_tex";
        write_latex_overlay(tex, *laid_out, file.out.filename().string(), *document_width);
        try {
          write_pdf(out, *laid_out, figure.dpi, false);
        } catch (...) {
          fs::remove(tex);
          throw;
        }
        break;
      }
    }
  }
}

fs::path default_output(const std::string& name, OutputKind kind, std::optional<VideoFormat> video,
                        const fs::path& dir) {
  switch (kind) {
    case OutputKind::png:
      return dir / (name + ".png");
    case OutputKind::sheet:
      return dir / (name + "-sheet.png");
    case OutputKind::strip:
      return dir / (name + "-strip.png");
    case OutputKind::svg:
      return dir / (name + ".svg");
    case OutputKind::pdf:
      return dir / (name + ".pdf");
    case OutputKind::png_sequence:
      return dir / name;
    case OutputKind::video:
      return dir / (name + (video ? video_extension(*video) : std::string()));
    case OutputKind::scene:
      return dir / (name + ".json");
  }
  return dir / name;
}

}  // namespace rotviz

#pragma once
// The figure layer: one `Figure` (a scene, its parameter values, a frame, a size, a few options)
// and everything it can become. `rotviz render`, `gallery`, `test` and `view` make their figures
// through these functions and keep only their argument handling; the Python module binds them.
//
//   Figure  --render_image-->       Image (RGBA8, straight alpha, row 0 at the top)
//           --write_figure_png-->   NAME.png with the record `render --from-png` reads
//           --write_vector-->       NAME.svg, NAME.pdf, or NAME.pdf + NAME.pdf_tex
//           --render_tiles-->       one Image of several frames (a contact sheet or a strip)
//           --write_tiles_png-->    that Image as a PNG, recorded
//           --write_sequence-->     NAME/frame_%05d.png, or a video NAME.mp4/.gif/.webm
//
// What they throw: UsageError for a request the figure cannot satisfy (a frame out of
// range, a size beyond the limits: one line naming the option), scene::SceneError for a scene that
// cannot be evaluated, RenderError for the GL side, OutputError for a file that cannot be written
// (nothing already there is damaged: every file is written atomically). A stop request (the
// StopCheck, e.g. SIGINT through the app's InterruptSignals) is no error: a job of several frames
// returns where it stopped; one frame's evaluation throws scene::EvaluationStopped.
//
// Nothing here prints or reads the command line; progress goes through `FigureProgress`.
#include "figure/contact_sheet.hpp"
#include "figure/frame_range.hpp"
#include "figure/output_format.hpp"
#include "figure/usage_error.hpp"
#include "image/image.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "scene/parameter.hpp"
#include "scene/scene.hpp"
#include "scene/scene_description.hpp"
#include "scene/work_budget.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rotviz {

/// Where a figure's scene came from, as its PNG records it (so `--from-png` can say so).
struct FigureSource {
  std::string origin;                    // a preset's name, or the scene file as recorded
  std::vector<std::string> assignments;  // the --set name=value that made `values`, in order
  bool degrees = false;                  // whether they were read in degrees
};

/// A figure: what to draw, at which frame, how large. Plain data; copy it to vary one thing.
struct Figure {
  /// The scene at its parameters' defaults.
  explicit Figure(scene::SceneDescription description)
      : scene(std::move(description)), values(scene.parameters) {}
  Figure(scene::SceneDescription description, scene::ParameterSet parameter_values)
      : scene(std::move(description)), values(std::move(parameter_values)) {}

  scene::SceneDescription scene;
  scene::ParameterSet values;  // of scene.parameters
  std::optional<int> frame;    // nullopt: the scene's still figure (scene::still_frame)
  Size size{1280, 720};        // pixels (of each tile of a sheet or strip)
  bool transparent = false;    // a transparent background (PNG and video)
  int supersample = 1;         // render K× larger with MSAA, filter down (1..kMaxSupersample)
  double dpi = 96;             // a PNG's pHYs; an SVG's or PDF's page size
  /// A PDF with its LaTeX overlay: the figure's width in the document, which its text is laid out
  /// for ("12cm", "345pt", "0.5\\linewidth"; latex_width() in output/latex_overlay.hpp); empty:
  /// kLatexDefaultWidth.
  std::string latex_width;
  FigureSource source;
};

/// The GL side a figure is drawn with: one context and renderer, made once, used for every
/// figure after (one context per process, as the Python module keeps it).
struct FigureContext {
  Context context;
  Renderer renderer{context};
};

/// Reports how a job of several frames goes; each callback may be empty.
struct FigureProgress {
  std::function<void(int total)> started;        // before the first of `total` frames renders
  std::function<void()> frame_done;              // after each
  std::function<void(const std::string&)> note;  // a line for the user (frames already done, ...)
};

/// Where a job of several frames stopped at a stop request instead of finishing.
struct Stopped {
  int signal = 0;             // what the StopCheck returned (SIGINT, SIGTERM)
  int done = 0;               // frames rendered in the pass that ran
  int total = 0;              // frames to render in a pass
  int pass = 0;               // the pass that ran, from 1, of
  int passes = 1;             // a video's passes (a GIF takes two)
  bool before_first = false;  // stopped while the frames were evaluated: nothing was written
};
/// How a job of several frames ended.
struct Outcome {
  int frames = 0;                  // frames rendered (0: all were complete already, --resume)
  std::optional<Stopped> stopped;  // set when it stopped early
};

// --- One frame -----------------------------------------------------------------------------

/// The frame `figure` shows: its `frame`, or the still. Throws UsageError ("--frame N:
/// the scene has frames 0..M", naming `option`) when out of range, and for a size or
/// supersampling the renderer cannot do.
int figure_frame(const Figure& figure, const std::string& option = "--frame");
/// The figure's frame evaluated (throws as figure_frame, and SceneError).
scene::Scene evaluate_figure(const Figure& figure, const scene::StopCheck& stop = {});
/// The figure in pixels (figure.size; supersampled and transparent as it says). `renderer` is a
/// FigureContext's (or another of a current context), here and below. `reuse`: an image drawn
/// into when it has the figure's size, so that its pages are not faulted in and zeroed again (a
/// caller that writes many figures of one size hands back the last one's image).
Image render_image(Renderer& renderer, const Figure& figure, const scene::StopCheck& stop = {},
                   Image reuse = {});
/// `scene` (an evaluation of `figure`) in pixels.
Image render_image(Renderer& renderer, const Figure& figure, const scene::Scene& scene,
                   Image reuse = {});

/// The PNG of one rendered frame of `figure` (`image`), recorded so that `render --from-png`
/// makes it again; `frame` is the frame it shows. Returns false when the scene was too large
/// to record (the PNG is written all the same, without the record).
bool write_figure_png(const std::filesystem::path& out, const Image& image, const Figure& figure,
                      int frame);
/// Whether the figure's record fits in a PNG's text (false: --from-png cannot render it again).
bool figure_recordable(const Figure& figure);

/// Vector figures of one frame.
enum class VectorFormat { svg, pdf, pdf_latex /* a PDF without text + OUT.pdf_tex */ };
struct VectorFile {
  std::filesystem::path out;
  VectorFormat format;
};
/// Writes the figure's frame as `format` into `out` (its visibility from the renderer's depth at
/// the figure's size). For pdf_latex the overlay `out` + "_tex" comes first and is removed
/// again should the PDF fail. Throws UsageError for transparent or supersampled
/// figures (a vector figure has neither).
void write_vector(Renderer& renderer, const Figure& figure, const std::filesystem::path& out,
                  VectorFormat format, const scene::StopCheck& stop = {});
/// The same for `scene` (an evaluation of `figure`) into several files from one display list;
/// their folders must exist.
void write_vector(Renderer& renderer, const Figure& figure, const scene::Scene& scene,
                  const std::vector<VectorFile>& files);

// --- Several frames ------------------------------------------------------------------------

/// Frames tiled into one image: a strip (one row, nothing between) or a contact sheet (a grid
/// with each frame's number and time under it).
struct Tiles {
  std::vector<int> frames;  // parse_frame_list
  std::string text;         // the list as given, recorded with a strip
  bool strip = true;
  int columns = 0;  // of a sheet; 0: about a square
};
/// The layout of `tiles` at the figure's size, checked against the size limits (throws
/// UsageError naming `option`).
SheetLayout tiles_layout(const Figure& figure, const Tiles& tiles, const std::string& option);
/// The frames rendered into one image; nullopt when stopped.
std::optional<Image> render_tiles(Renderer& renderer, const Figure& figure, const Tiles& tiles,
                                  const scene::StopCheck& stop = {},
                                  const FigureProgress& progress = {});
/// The tiles as a PNG (recorded as a figure of these frames).
bool write_tiles_png(const std::filesystem::path& out, const Image& image, const Figure& figure,
                     const Tiles& tiles);

/// An animation: frames rendered in order while a worker thread writes the last one.
struct Sequence {
  FrameRange range;
  std::filesystem::path out;         // the directory of a PNG sequence, or the video file
  std::optional<VideoFormat> video;  // nullopt: PNG files frame_%05d.png
  double fps = 30;                   // of a video
  bool resume = false;               // skip the PNG frames already complete
};
/// Checks the sequence before any pixel, renders it with a context of its own, and writes it:
/// PNG frames each complete and recorded, or a video renamed into place once whole. On a stop
/// (Outcome::stopped) the PNG frames written stay complete; a video is not written. Throws
/// UsageError for what the format does not allow (MP4's odd sizes, alpha; --resume of a
/// video).
Outcome write_sequence(const Figure& figure, const Sequence& sequence,
                       const scene::StopCheck& stop = {}, const FigureProgress& progress = {});

// --- Where files go by default --------------------------------------------------------------

/// What is written, for its default name.
enum class OutputKind { png, sheet, strip, svg, pdf, png_sequence, video, scene };
/// DIR/NAME.png, NAME-sheet.png, NAME-strip.png, NAME.svg, NAME.pdf, NAME/ (a sequence),
/// NAME + the video's extension, or NAME.json (the viewer's Save scene): the one place the
/// default output path is decided.
std::filesystem::path default_output(const std::string& name, OutputKind kind,
                                     std::optional<VideoFormat> video = std::nullopt,
                                     const std::filesystem::path& dir = "renders");

}  // namespace rotviz

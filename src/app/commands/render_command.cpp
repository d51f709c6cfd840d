#include "app/commands/render_command.hpp"

#include "app/error_report.hpp"

#include "app/animation/contact_sheet.hpp"
#include "app/animation/output_format.hpp"
#include "app/animation/progress.hpp"
#include "app/animation/render_sequence.hpp"
#include "app/animation/render_sheet.hpp"
#include "app/animation/supersample.hpp"
#include "app/commands/figure_record.hpp"
#include "app/commands/frame_range.hpp"
#include "app/commands/output_directory.hpp"
#include "app/commands/scene_arguments.hpp"
#include "app/process/file_watch.hpp"
#include "app/process/interrupt_signals.hpp"
#include "output/downsample.hpp"
#include "output/latex_overlay.hpp"
#include "output/pdf_writer.hpp"
#include "output/png.hpp"
#include "output/svg_writer.hpp"
#include "render/context.hpp"
#include "render/render_error.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/scene_error.hpp"
#include "scene/user_text.hpp"
#include "vector/build_display_list.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

struct RenderArguments {
  SceneArguments scene;
  std::string out;
  std::string size = "1280x720";
  std::optional<int> frame;
  std::string frames;
  std::string strip;
  std::string sheet;
  int columns = 0;
  std::string format;
  std::optional<double> fps;
  bool resume = false;
  bool transparent = false;
  bool latex = false;
  bool quiet = false;
  bool watch = false;
  int supersample = 1;
  double dpi = 96;
  std::string from_png;
  std::string recorded_origin;  // --from-png: where the recorded scene first came from
  bool record_paths = false;    // --record-paths: the scene file's absolute path in the record
};

// --from-png: the arguments recorded in the figure, with this call's -o and -q.
RenderArguments recorded_arguments(const RenderArguments& given) {
  const FigureRecord r = read_figure_record(given.from_png);
  RenderArguments a;
  a.scene = {given.from_png + " (the scene recorded from " + r.origin + ")", r.assignments,
             r.degrees, r.scene};
  a.recorded_origin = r.origin;
  a.out = given.out;
  a.quiet = given.quiet;
  a.size = r.size;
  a.frame = r.frame;
  a.strip = r.strip;
  a.transparent = r.transparent;
  a.supersample = r.supersample;
  a.dpi = r.dpi;
  return a;
}

// Where the scene came from, as the PNG records it (issue 31): a preset's name; a scene file's
// path relative to the PNG's directory when the file lies there or below, else its file name
// alone (a published figure must not tell the author's directory layout); with --record-paths
// its absolute path; with --from-png what the PNG recorded.
std::string recorded_origin(const RenderArguments& args) {
  if (!args.recorded_origin.empty()) return args.recorded_origin;
  const std::string& scene = args.scene.scene;
  std::error_code ec;
  const bool file = (scene.size() > 5 && scene.compare(scene.size() - 5, 5, ".json") == 0) ||
                    fs::is_regular_file(scene, ec);
  if (!file) return scene;
  const fs::path absolute = fs::absolute(scene, ec).lexically_normal();
  if (args.record_paths) return absolute.string();
  // The PNG's directory: a sequence's frames lie in -o itself, other figures beside -o.
  const fs::path out = args.out.empty() ? fs::path("renders") / "x" : fs::path(args.out);
  const fs::path png_dir = args.frames.empty() ? out.parent_path() : out;
  const fs::path rel = absolute.lexically_relative(fs::absolute(png_dir, ec).lexically_normal());
  if (!rel.empty() && *rel.begin() != "..") return rel.string();
  return absolute.filename().string();
}

// The record of what made a figure (one frame, or the strip or sheet when `frame` is nullopt)
// as PNG text; empty when it is too large for a PNG reader's text limit.
std::string record_text(const RenderArguments& args, const LoadedScene& s,
                        std::optional<int> frame) {
  const FigureRecord record{s.description.source,
                            recorded_origin(args),
                            args.scene.assignments,
                            args.scene.degrees,
                            frame,
                            args.strip,
                            args.size,
                            args.transparent,
                            args.supersample,
                            args.dpi};
  std::string text = to_json(record);
  return text.size() + 64 > kMaxPngTextBytes ? std::string() : text;
}

// A figure's PNG metadata: its resolution, and the record of what made it (unless too large,
// which warn_if_unrecorded says once).
PngWriteOptions figure_png_options(const RenderArguments& args, const LoadedScene& s,
                                   std::optional<int> frame) {
  PngWriteOptions png = still_png_options(s.description);
  png.dpi = args.dpi;
  std::string text = record_text(args, s, frame);
  if (!text.empty()) png.text.emplace_back(kFigureRecordKeyword, std::move(text));
  return png;
}

void warn_if_unrecorded(const RenderArguments& args, const LoadedScene& s) {
  if (!record_text(args, s, 0).empty()) return;
  std::fprintf(stderr,
               "rotviz: warning: the scene is too large to record in the PNG (the limit is %zu "
               "bytes), so --from-png cannot render this figure again\n",
               kMaxPngTextBytes);
}

// -o, or renders/NAME + suffix; a single PNG's directory is created.
fs::path png_output(const RenderArguments& args, const std::string& name,
                    const std::string& suffix) {
  const fs::path out =
      args.out.empty() ? fs::path("renders") / (name + suffix) : fs::path(args.out);
  if (out.extension() != ".png") {
    throw std::invalid_argument("-o " + out.string() + ": " +
                                (suffix == ".png" ? "a single frame" : "a sheet or strip") +
                                " is written to a .png file");
  }
  prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
  return out;
}

// --sheet LIST or --strip LIST: frames tiled into one PNG.
int run_sheet(const RenderArguments& args, const LoadedScene& s, const RenderOptions& options,
              int frames, InterruptSignals& signals) {
  const bool strip = !args.strip.empty();
  const std::string option = strip ? "--strip" : "--sheet";
  const std::vector<int> list = parse_frame_list(option, strip ? args.strip : args.sheet, frames);
  const int count = static_cast<int>(list.size());
  const SheetLayout layout = strip
                                 ? strip_layout(count, options.width, options.height)
                                 : sheet_layout(count, args.columns, options.width, options.height);
  check_sheet_size(layout, option);
  const fs::path out = png_output(args, s.description.name, strip ? "-strip.png" : "-sheet.png");
  return render_sheet(s, list, layout, options, args.supersample, out.string(),
                      figure_png_options(args, s, std::nullopt), args.quiet, signals);
}

// --frames A:B, or any video: a PNG sequence or a video file.
int run_sequence(const RenderArguments& args, const LoadedScene& s, const RenderOptions& options,
                 std::optional<VideoFormat> video, int frames, InterruptSignals& signals) {
  SequenceJob job;
  job.range = parse_frame_range(args.frames.empty() ? ":" : args.frames, frames);
  job.options = options;
  job.options.transparent = options.transparent || video == VideoFormat::webm;  // overlays
  job.video = video;
  const std::string suffix = video ? video_extension(*video) : "";
  job.out =
      args.out.empty() ? (fs::path("renders") / (s.description.name + suffix)).string() : args.out;
  job.fps = args.fps.value_or(s.description.timeline.fps);  // the scene's timeline by default
  job.resume = args.resume;
  job.supersample = args.supersample;
  // Each PNG frame records what made it, as a single figure does: --from-png renders it again.
  job.png_options = [&args, &s](int frame) { return figure_png_options(args, s, frame); };
  job.quiet = args.quiet;
  return render_sequence(s, job, signals);
}

// "svg" or "pdf" when --format or -o's extension asks for a vector figure, else empty.
std::string vector_format(const RenderArguments& args) {
  if (args.format == "svg" || args.format == "pdf") {
    const std::string extension = fs::path(args.out).extension().string();
    if (!args.out.empty() && extension != "." + args.format) {
      throw std::invalid_argument("--format " + args.format + " contradicts -o " + args.out +
                                  "; give one of them, or make them agree");
    }
    return args.format;
  }
  if (!args.format.empty()) return "";
  const std::string extension = fs::path(args.out).extension().string();
  return extension == ".svg" || extension == ".pdf" ? extension.substr(1) : "";
}

// One frame as an SVG or PDF (and with --latex, its .pdf_tex overlay): the display list of the
// frame, its visibility from the renderer's depth at the figure's size.
int run_vector(const RenderArguments& args, const LoadedScene& s, const RenderOptions& options,
               const std::string& format, int frames, InterruptSignals& signals) {
  if (!args.frames.empty() || !args.strip.empty() || !args.sheet.empty()) {
    throw std::invalid_argument(
        "-o " + args.out + ": a ." + format +
        " figure holds one frame; --frames, --strip and --sheet write PNGs");
  }
  if (args.transparent) {
    throw std::invalid_argument("--transparent: a ." + format +
                                " figure has no background (the page shows through); it applies "
                                "to PNG and video");
  }
  if (args.supersample != 1) {
    throw std::invalid_argument("--supersample: a ." + format +
                                " figure is resolution-free; it applies to PNG and video");
  }
  if (args.latex && format != "pdf") {
    throw std::invalid_argument(
        "--latex: the LaTeX overlay goes with a PDF (-o FIG.pdf --latex); "
        "an SVG keeps its text as <text>");
  }
  const int f = args.frame ? *args.frame : scene::still_frame(s.description, s.params);
  if (f < 0 || f >= frames) {
    throw std::invalid_argument("--frame " + std::to_string(f) + ": the scene has frames 0.." +
                                std::to_string(frames - 1));
  }
  const fs::path out = args.out.empty() ? fs::path("renders") / (s.description.name + "." + format)
                                        : fs::path(args.out);
  prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
  const scene::Scene scene = scene::evaluate(s.description, s.params, f, signals.stop_check());
  Progress progress(1, args.quiet);
  Context context;
  Renderer renderer(context);
  const DisplayList list = build_display_list(renderer, scene, options);
  if (format == "svg") {
    write_svg(out.string(), list, args.dpi);
  } else if (!args.latex) {
    write_pdf(out.string(), list, args.dpi, true);
  } else {
    // The overlay first: should the PDF fail, no .pdf_tex points at an old figure.
    const std::string tex = out.string() + "_tex";
    write_latex_overlay(tex, list, out.filename().string(), args.dpi);
    try {
      write_pdf(out.string(), list, args.dpi, false);
    } catch (...) {
      fs::remove(tex);
      throw;
    }
  }
  progress.summary(1, out.string());
  return 0;
}

// One frame to one PNG: the still figure (or --frame) of `s` through `renderer`, written
// atomically to -o. The one path of a single figure, for a plain render and every --watch update.
// `progress` times it (a plain render's from before the context is made, as a whole process).
int render_still(const RenderArguments& args, const LoadedScene& s, SupersampledRenderer& renderer,
                 Progress& progress, InterruptSignals& signals) {
  const int frames = scene::frame_count(s.description, s.params);
  const int f = args.frame ? *args.frame : scene::still_frame(s.description, s.params);
  if (f < 0 || f >= frames) {
    throw std::invalid_argument("--frame " + std::to_string(f) + ": the scene has frames 0.." +
                                std::to_string(frames - 1));
  }
  warn_if_unrecorded(args, s);
  const fs::path out = png_output(args, s.description.name, ".png");
  const scene::Scene scene = scene::evaluate(s.description, s.params, f, signals.stop_check());
  Image image;
  renderer.render(scene, image);
  if (const int signal = signals.received(); signal != 0) {
    std::fprintf(stderr, "rotviz: stopped by %s; %s was not written\n", signal_name(signal),
                 out.c_str());
    return interrupted_status(signal);
  }
  save_png(out.string(), image, figure_png_options(args, s, f));
  progress.summary(1, out.string());
  return 0;
}

RenderOptions render_options(const RenderArguments& args) {
  const Size size = parse_size(args.size);
  check_supersample(size, args.supersample);
  RenderOptions options;
  options.width = size.width;
  options.height = size.height;
  options.transparent = args.transparent;
  return options;
}

// --watch: the still figure again after every save of the scene file, until SIGINT or SIGTERM
// (exit 0). A scene that fails to load or render is one line on stderr and leaves -o as it was;
// the next save is tried afresh. The context and the renderer live across updates.
int run_watch(const RenderArguments& args, InterruptSignals& signals) {
  const std::string& file = args.scene.scene;
  check_watchable(file);
  if (choose_video_format(args.format, args.out)) {
    throw std::invalid_argument("--watch re-renders one still figure into a .png, not a video");
  }
  // A vector figure (-o FIG.svg or FIG.pdf) makes its own context at every update; a PNG keeps one.
  const std::string vector = vector_format(args);
  if (!args.out.empty() && vector.empty()) png_output(args, "", ".png");  // a bad -o now
  const RenderOptions options = render_options(args);
  FileWatch watch(file, "--watch");
  std::optional<Context> context;
  std::optional<Renderer> gl_renderer;
  std::optional<SupersampledRenderer> renderer;
  if (vector.empty()) {
    context.emplace();
    gl_renderer.emplace(*context);
    renderer.emplace(*gl_renderer, options, args.supersample);
  }
  std::fprintf(stderr, "rotviz: watching %s (Ctrl-C ends)\n", file.c_str());
  const auto update = [&] {
    try {
      const LoadedScene s = load_scene(args.scene);
      if (!vector.empty()) {
        run_vector(args, s, options, vector, scene::frame_count(s.description, s.params), signals);
        return;
      }
      Progress progress(1, args.quiet);
      render_still(args, s, *renderer, progress, signals);
    } catch (const scene::EvaluationStopped&) {
      // The signal stays received: watch_file ends the watch (exit 0) as after any update.
    } catch (const std::exception& e) {  // the line main would print, and watching goes on
      report_error(e, &args.scene);
    }
  };
  const auto removed = [&] {
    std::fprintf(stderr, "rotviz: %s was removed; waiting for it to come back\n", file.c_str());
  };
  const int signal = watch_file(watch, signals, update, removed);
  std::fprintf(stderr, "rotviz: stopped watching %s (%s)\n", file.c_str(), signal_name(signal));
  return 0;
}

int render(const RenderArguments& given) {
  // --- Signals first: every thread started later (llvmpipe's, the encoder) inherits the mask
  InterruptSignals signals;
  if (given.watch) return run_watch(given, signals);

  // --- Scene, size, and what to write -----------------------------------------------------
  const RenderArguments args = given.from_png.empty() ? given : recorded_arguments(given);
  if (args.scene.scene.empty()) {
    throw std::invalid_argument("render: give a PRESET or FILE.json, or --from-png FIG.png");
  }
  const LoadedScene s = load_scene(args.scene);
  const RenderOptions options = render_options(args);
  const int frames = scene::frame_count(s.description, s.params);
  if (const std::string vector = vector_format(args); !vector.empty()) {
    return run_vector(args, s, options, vector, frames, signals);
  }
  if (args.latex) {
    throw std::invalid_argument("--latex: the LaTeX overlay goes with a PDF (-o FIG.pdf --latex)");
  }
  const std::optional<VideoFormat> video = choose_video_format(args.format, args.out);
  const bool several = !args.strip.empty() || !args.sheet.empty();
  if (video && several) {
    throw std::invalid_argument(std::string(args.strip.empty() ? "--sheet" : "--strip") +
                                " writes one .png, not a video");
  }
  if (video && args.frame) {
    throw std::invalid_argument(
        "--frame: a video holds a range of frames; use --frames A:B "
        "(default: all of them)");
  }
  if (args.fps && !video) {
    throw std::invalid_argument(
        "--fps applies to videos (-o NAME.mp4, .gif or .webm, or --format)");
  }
  if (args.resume && (several || (!video && args.frames.empty()))) {
    throw std::invalid_argument(
        "--resume applies to a PNG sequence (--frames A:B into a directory)");
  }
  if (several) {
    warn_if_unrecorded(args, s);
    return run_sheet(args, s, options, frames, signals);
  }
  if (video || !args.frames.empty()) {
    if (!video) warn_if_unrecorded(args, s);
    return run_sequence(args, s, options, video, frames, signals);
  }

  // --- One frame to one PNG -----------------------------------------------------------------
  Progress progress(1, args.quiet);
  Context context;
  Renderer gl_renderer(context);
  SupersampledRenderer renderer(gl_renderer, options, args.supersample);
  return render_still(args, s, renderer, progress, signals);
}

// A scene error found while evaluating a frame names its place by line and column too.
int run(const RenderArguments& given) {
  try {
    return render(given);
  } catch (const scene::SceneError& e) {
    throw scene::SceneError(located(e, given.scene));
  }
}

}  // namespace

Command add_render_command(CLI::App& root) {
  Command cmd;
  auto args = std::make_shared<RenderArguments>();
  cmd.app = root.add_subcommand("render", "Render a preset or scene file to PNG or video");
  CLI::App& app = *cmd.app;
  args->scene.add_to(app, true);
  app.add_option(
      "-o,--output", args->out,
      "a .png, .svg or .pdf file for one frame, a directory for --frames, or a .mp4, .gif or .webm "
      "video (default: renders/NAME.png, renders/NAME/ or renders/NAME.EXT)");
  app.add_option("--size", args->size, "image size WIDTHxHEIGHT (of each tile of a sheet)")
      ->capture_default_str();
  auto* frame =
      app.add_option("--frame", args->frame, "render frame N (default: the scene's still figure)");
  // An empty range or list would read as no option at all (one still instead of frames).
  const CLI::Validator non_empty(
      [](std::string& v) { return v.empty() ? std::string("is empty") : std::string(); }, "");
  app.add_option("--frames", args->frames,
                 "render frames A:B (half-open; A: and :B and : too) as frame_%05d.png, or into "
                 "a video (default for a video: all)")
      ->excludes(frame)
      ->check(non_empty);
  app.add_option("--format", args->format,
                 "png, svg, pdf, mp4 (H.264), gif or webm (VP9 with alpha); default: from -o's "
                 "extension");
  app.add_option("--fps", args->fps,
                 "frames per second of a video, 0.01 to 240 (default: the scene's)");
  auto* strip = app.add_option("--strip", args->strip,
                               "render frames F1,F2,... or A:B:STEP side by side into one .png (a "
                               "handout strip)");
  strip->excludes(frame)->excludes("--frames")->check(non_empty);
  auto* sheet = app.add_option("--sheet", args->sheet,
                               "render frames F1,F2,... or A:B:STEP into a grid in one .png (a "
                               "contact sheet, a caption band under each frame)");
  sheet->excludes(frame)->excludes("--frames")->excludes(strip)->check(non_empty);
  app.add_option("--columns", args->columns, "columns of a --sheet (default: about a square)")
      ->check(CLI::Range(1, kMaxSheetFrames))
      ->needs(sheet);
  app.add_flag("--resume", args->resume,
               "with --frames into a directory: skip frames already complete (a decodable PNG "
               "of the right size)");
  app.add_flag("--record-paths", args->record_paths,
               "record the scene file's absolute path in the PNG (by default only its path "
               "relative to the PNG, when it lies beside or below it, or else its file name)");
  app.add_flag("--transparent", args->transparent,
               "transparent background (straight alpha); always on for .webm");
  app.add_flag("-q,--quiet", args->quiet, "print nothing on success (no progress)");
  app.add_flag("--watch", args->watch,
               "render the still figure again whenever FILE.json changes (one line a render; "
               "Ctrl-C ends, exit 0)")
      ->excludes("--frames")
      ->excludes("--strip")
      ->excludes("--sheet")
      ->excludes("--resume")
      ->excludes("--fps");
  app.add_option("--supersample", args->supersample,
                 "render K times wider and taller with MSAA, then filter down (1..4)")
      ->check(CLI::Range(1, kMaxSupersample))
      ->capture_default_str();
  app.add_flag("--latex", args->latex,
               "with -o FIG.pdf: the text as a LaTeX overlay FIG.pdf_tex (\\input it; the PDF "
               "has no text)");
  app.add_option("--dpi", args->dpi,
                 "resolution: the PNG's pHYs chunk; the page size of an SVG or PDF (--size in "
                 "pixels at DPI)")
      ->check(CLI::Range(kMinDpi, kMaxDpi))
      ->capture_default_str();
  app.get_option("scene")->required(false);
  app.add_option("--from-png", args->from_png,
                 "render again the figure recorded in FIG.png (by an earlier render)")
      ->type_name("FIG.png")
      ->excludes("scene")
      ->excludes("--set")
      ->excludes("--degrees")
      ->excludes("--size")
      ->excludes("--frame")
      ->excludes("--frames")
      ->excludes("--strip")
      ->excludes("--sheet")
      ->excludes("--transparent")
      ->excludes("--supersample")
      ->excludes("--dpi")
      ->excludes("--watch");
  cmd.run = [args] { return run(*args); };
  return cmd;
}

}  // namespace rotviz

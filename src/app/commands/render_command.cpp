#include "app/commands/render_command.hpp"

#include "app/animation/figure_progress.hpp"
#include "app/animation/progress.hpp"
#include "app/commands/scene_arguments.hpp"
#include "app/error_report.hpp"
#include "app/process/file_watch.hpp"
#include "app/process/interrupt_signals.hpp"
#include "figure/figure.hpp"
#include "figure/figure_record.hpp"
#include "figure/output_directory.hpp"
#include "figure/supersample.hpp"
#include "figure/usage_error.hpp"
#include "output/downsample.hpp"
#include "output/png.hpp"
#include "render/render_error.hpp"
#include "scene/evaluate.hpp"
#include "scene/scene_error.hpp"
#include "scene/user_text.hpp"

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
  std::string latex_width;  // --latex-width; empty: kLatexDefaultWidth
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

// The figure the arguments describe (size, supersampling and the record checked).
Figure make_figure(const RenderArguments& args, LoadedScene s) {
  Figure figure(std::move(s.description), std::move(s.params));
  figure.frame = args.frame;
  figure.size = parse_size(args.size);
  check_supersample(figure.size, args.supersample);
  figure.transparent = args.transparent;
  figure.supersample = args.supersample;
  figure.dpi = args.dpi;
  figure.latex_width = args.latex_width;
  figure.source = {recorded_origin(args), args.scene.assignments, args.scene.degrees};
  return figure;
}

void warn_unrecorded() {
  std::fprintf(stderr,
               "rotviz: warning: the scene is too large to record in the PNG (the limit is %zu "
               "bytes), so --from-png cannot render this figure again\n",
               kMaxPngTextBytes);
}

// What `render` writes, decided by -o, --format, --frames, --strip and --sheet.
struct RenderPlan {
  std::string vector;                // "svg" or "pdf": one frame as a vector figure
  std::optional<VideoFormat> video;  // a video
  bool tiles = false;                // --strip or --sheet: one PNG of several frames
  bool sequence = false;             // --frames or a video
};

// "svg" or "pdf" when --format or -o's extension asks for a vector figure, else empty.
std::string vector_format(const RenderArguments& args) {
  if (args.format == "svg" || args.format == "pdf") {
    const std::string extension = fs::path(args.out).extension().string();
    if (!args.out.empty() && extension != "." + args.format) {
      throw UsageError("--format " + args.format + " contradicts -o " + args.out +
                       "; give one of them, or make them agree");
    }
    return args.format;
  }
  if (!args.format.empty()) return "";
  const std::string extension = fs::path(args.out).extension().string();
  return extension == ".svg" || extension == ".pdf" ? extension.substr(1) : "";
}

RenderPlan plan_of(const RenderArguments& args) {
  RenderPlan plan;
  plan.vector = vector_format(args);
  if (plan.vector.empty()) plan.video = choose_video_format(args.format, args.out);
  plan.tiles = !args.strip.empty() || !args.sheet.empty();
  plan.sequence = plan.vector.empty() && !plan.tiles && (plan.video || !args.frames.empty());
  return plan;
}

// The options that do not go together, in the order they are checked: the first that applies is
// the error. (CLI11's excludes/needs in add_render_command refuse the pairs that never go
// together whatever -o says; these depend on what is written.)
struct Conflict {
  bool (*applies)(const RenderArguments&, const RenderPlan&);
  std::string (*message)(const RenderArguments&, const RenderPlan&);
};
const Conflict kConflicts[] = {
    {[](const RenderArguments& a, const RenderPlan& p) {
       return !p.vector.empty() && (!a.frames.empty() || p.tiles);
     },
     [](const RenderArguments& a, const RenderPlan& p) {
       return "-o " + a.out + ": a ." + p.vector +
              " figure holds one frame; --frames, --strip and --sheet write PNGs";
     }},
    {[](const RenderArguments& a, const RenderPlan& p) { return a.latex && p.vector == "svg"; },
     [](const RenderArguments&, const RenderPlan&) {
       return std::string(
           "--latex: the LaTeX overlay goes with a PDF (-o FIG.pdf --latex); an SVG keeps its "
           "text as <text>");
     }},
    {[](const RenderArguments& a, const RenderPlan& p) { return a.latex && p.vector.empty(); },
     [](const RenderArguments&, const RenderPlan&) {
       return std::string("--latex: the LaTeX overlay goes with a PDF (-o FIG.pdf --latex)");
     }},
    {[](const RenderArguments&, const RenderPlan& p) { return p.video && p.tiles; },
     [](const RenderArguments& a, const RenderPlan&) {
       return std::string(a.strip.empty() ? "--sheet" : "--strip") +
              " writes one .png, not a video";
     }},
    {[](const RenderArguments& a, const RenderPlan& p) { return p.video && a.frame.has_value(); },
     [](const RenderArguments&, const RenderPlan&) {
       return std::string(
           "--frame: a video holds a range of frames; use --frames A:B (default: all of them)");
     }},
    {[](const RenderArguments& a, const RenderPlan& p) {
       return p.vector.empty() && a.fps && !p.video;
     },
     [](const RenderArguments&, const RenderPlan&) {
       return std::string("--fps applies to videos (-o NAME.mp4, .gif or .webm, or --format)");
     }},
    {[](const RenderArguments& a, const RenderPlan& p) {
       return p.vector.empty() && a.resume && (p.tiles || (!p.video && a.frames.empty()));
     },
     [](const RenderArguments&, const RenderPlan&) {
       return std::string("--resume applies to a PNG sequence (--frames A:B into a directory)");
     }},
};

void check_conflicts(const RenderArguments& args, const RenderPlan& plan) {
  for (const Conflict& c : kConflicts) {
    if (c.applies(args, plan)) throw UsageError(c.message(args, plan));
  }
}

// -o, or the default path of `kind`; a single PNG's -o must be a .png.
fs::path output_path(const RenderArguments& args, const std::string& name, OutputKind kind,
                     std::optional<VideoFormat> video = std::nullopt) {
  const fs::path out = args.out.empty() ? default_output(name, kind, video) : fs::path(args.out);
  const bool png =
      kind == OutputKind::png || kind == OutputKind::sheet || kind == OutputKind::strip;
  if (png && out.extension() != ".png") {
    throw UsageError("-o " + out.string() + ": " +
                     (kind == OutputKind::png
                          ? "a single frame is written to a .png, .svg or .pdf file"
                          : "a sheet or strip is written to a .png file") +
                     " (lower case)");
  }
  return out;
}

// --sheet LIST or --strip LIST: frames tiled into one PNG.
int run_tiles(const RenderArguments& args, const Figure& figure, InterruptSignals& signals) {
  Tiles tiles;
  tiles.strip = !args.strip.empty();
  const std::string option = tiles.strip ? "--strip" : "--sheet";
  tiles.text = tiles.strip ? args.strip : args.sheet;
  tiles.frames =
      parse_frame_list(option, tiles.text, scene::frame_count(figure.scene, figure.values));
  tiles.columns = args.columns;
  tiles_layout(figure, tiles, option);
  const fs::path out =
      output_path(args, figure.scene.name, tiles.strip ? OutputKind::strip : OutputKind::sheet);
  prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
  ProgressReport report(args.quiet);
  FigureContext gl;
  const std::optional<Image> image =
      render_tiles(gl.renderer, figure, tiles, signals.stop_check(), report.callbacks());
  if (!image) {
    report.end();
    const int signal = signals.received();
    std::fprintf(stderr, "rotviz: stopped by %s; %s was not written\n", signal_name(signal),
                 out.c_str());
    return interrupted_status(signal);
  }
  write_tiles_png(out, *image, figure, tiles);
  report.summary(static_cast<int>(tiles.frames.size()), out.string());
  return 0;
}

// --frames A:B, or any video: a PNG sequence or a video file.
int run_sequence(const RenderArguments& args, const Figure& figure,
                 std::optional<VideoFormat> video, InterruptSignals& signals) {
  Sequence sequence;
  sequence.range = parse_frame_range(args.frames.empty() ? ":" : args.frames,
                                     scene::frame_count(figure.scene, figure.values));
  sequence.video = video;
  sequence.out = output_path(args, figure.scene.name,
                             video ? OutputKind::video : OutputKind::png_sequence, video);
  sequence.fps = args.fps.value_or(figure.scene.timeline.fps);  // the scene's by default
  sequence.resume = args.resume;
  ProgressReport report(args.quiet);
  const Outcome outcome =
      write_sequence(figure, sequence, signals.stop_check(), report.callbacks());
  if (outcome.stopped) {
    return report_stopped(*outcome.stopped, sequence.out.string(), video.has_value(), report);
  }
  if (outcome.frames > 0) report.summary(outcome.frames, sequence.out.string());
  return 0;
}

// One frame as an SVG or PDF (and with --latex, its .pdf_tex overlay).
int run_vector(const RenderArguments& args, const Figure& figure, const std::string& format,
               InterruptSignals& signals) {
  const fs::path out =
      output_path(args, figure.scene.name, format == "svg" ? OutputKind::svg : OutputKind::pdf);
  Progress progress(1, args.quiet);
  const VectorFormat kind = format == "svg" ? VectorFormat::svg
                            : args.latex    ? VectorFormat::pdf_latex
                                            : VectorFormat::pdf;
  FigureContext gl;
  write_vector(gl.renderer, figure, out, kind, signals.stop_check());
  progress.summary(1, out.string());
  return 0;
}

// One frame to one PNG: the still figure (or --frame) through `renderer`, written atomically to
// -o. The one path of a single figure, for a plain render and every --watch update. `progress`
// times it (a plain render's from before the context is made, as a whole process).
int render_still(const RenderArguments& args, const Figure& figure, Renderer& renderer,
                 Progress& progress, InterruptSignals& signals) {
  const int f = figure_frame(figure);
  if (!figure_recordable(figure)) warn_unrecorded();
  const fs::path out = output_path(args, figure.scene.name, OutputKind::png);
  prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
  const Image image = render_image(
      renderer, figure, scene::evaluate(figure.scene, figure.values, f, signals.stop_check()));
  if (const int signal = signals.received(); signal != 0) {
    std::fprintf(stderr, "rotviz: stopped by %s; %s was not written\n", signal_name(signal),
                 out.c_str());
    return interrupted_status(signal);
  }
  write_figure_png(out, image, figure, f);
  progress.summary(1, out.string());
  return 0;
}

// --watch: the still figure again after every save of the scene file, until SIGINT or SIGTERM
// (exit 0). A scene that fails to load or render is one line on stderr and leaves -o as it was;
// the next save is tried afresh. The context and the renderer live across updates.
int run_watch(const RenderArguments& args, InterruptSignals& signals) {
  const std::string& file = args.scene.scene;
  check_watchable(file);
  if (choose_video_format(args.format, args.out)) {
    throw UsageError("--watch re-renders one still figure into a .png, not a video");
  }
  // A vector figure (-o FIG.svg or FIG.pdf) makes its own context at every update; a PNG keeps one.
  const RenderPlan plan = plan_of(args);
  check_conflicts(args, plan);
  if (!args.out.empty() && plan.vector.empty()) {  // a bad -o now, not at the first update
    const fs::path out = output_path(args, "", OutputKind::png);
    prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
  }
  check_supersample(parse_size(args.size), args.supersample);
  FileWatch watch(file, "--watch");
  std::optional<FigureContext> gl;
  if (plan.vector.empty()) gl.emplace();
  std::fprintf(stderr, "rotviz: watching %s (Ctrl-C ends)\n", file.c_str());
  const auto update = [&] {
    try {
      const Figure figure = make_figure(args, load_scene(args.scene));
      if (!plan.vector.empty()) {
        run_vector(args, figure, plan.vector, signals);
        return;
      }
      Progress progress(1, args.quiet);
      render_still(args, figure, gl->renderer, progress, signals);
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
    throw UsageError("render: give a PRESET or FILE.json, or --from-png FIG.png");
  }
  const Figure figure = make_figure(args, load_scene(args.scene));
  const RenderPlan plan = plan_of(args);
  check_conflicts(args, plan);
  if (!plan.vector.empty()) return run_vector(args, figure, plan.vector, signals);
  if (plan.tiles || (plan.sequence && !plan.video)) {
    if (!figure_recordable(figure)) warn_unrecorded();
  }
  if (plan.tiles) return run_tiles(args, figure, signals);
  if (plan.sequence) return run_sequence(args, figure, plan.video, signals);

  // --- One frame to one PNG -----------------------------------------------------------------
  Progress progress(1, args.quiet);
  FigureContext gl;
  return render_still(args, figure, gl.renderer, progress, signals);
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
  CLI::Option* latex = app.add_flag("--latex", args->latex,
                                    "with -o FIG.pdf: the text as a LaTeX overlay FIG.pdf_tex "
                                    "(\\input it; the PDF has no text)");
  app.add_option("--latex-width", args->latex_width,
                 "with --latex: the figure's width in the document, which the text is laid out "
                 "for (12cm, 345pt, 0.5\\linewidth; default \\linewidth, taken as 345pt)")
      ->needs(latex);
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

#include "app/commands/gallery.hpp"

#include "app/animation/figure_progress.hpp"
#include "app/process/interrupt_signals.hpp"
#include "figure/figure.hpp"
#include "figure/output_directory.hpp"
#include "output/atomic_file.hpp"
#include "output/markup_text.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

struct GalleryArguments {
  std::string out = "renders";
  std::string size = "1920x1080";
  std::string animation_size = "640x360";
  bool stills_only = false;
  bool quiet = false;
};

// One preset's files in the gallery.
struct Entry {
  std::string name, title, description;
  bool animated = false;
};

// renders/index.html: every still, and for the animated presets the GIF and the MP4.
std::string index_html(const std::vector<Entry>& entries) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>rotviz gallery</title>\n<style>\n"
      "body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; color: #222; }\n"
      "figure { margin: 0 0 3em; } img { width: 100%; border: 1px solid #ddd; }\n"
      "figcaption { margin-top: .5em; } .files { font-size: 90%; }\n"
      "</style>\n</head>\n<body>\n<h1>rotviz gallery</h1>\n"
      "<p>Every preset's still figure (<code>rotviz gallery</code>), with its PDF and SVG; "
      "animated presets link to their GIF and MP4.</p>\n";
  for (const Entry& e : entries) {
    h += "<figure id=\"" + e.name + "\">\n<img src=\"" + e.name + ".png\" alt=\"" +
         markup_escape(e.title) + "\">\n<figcaption><b>" + e.name +
         "</b>: " + markup_escape(e.title) + "<br>" + markup_escape(e.description) + "\n";
    h += "<div class=\"files\">Vector: <a href=\"" + e.name + ".pdf\">PDF</a> · <a href=\"" +
         e.name + ".svg\">SVG</a></div>\n";
    if (e.animated) {
      h += "<div class=\"files\">Animation: <a href=\"" + e.name + ".gif\">GIF</a> · <a href=\"" +
           e.name + ".mp4\">MP4</a></div>\n";
    }
    h += "</figcaption>\n</figure>\n";
  }
  return h + "</body>\n</html>\n";
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run(const GalleryArguments& args) {
  InterruptSignals signals;  // before any thread starts: a stop leaves complete files only
  const Size size = parse_size(args.size);
  const Size animation = parse_size(args.animation_size);
  const fs::path dir(args.out);
  prepare_directory(dir);
  const auto start = std::chrono::steady_clock::now();

  // --- Stills, with one renderer -------------------------------------------------------------
  std::vector<Entry> entries;
  {
    FigureContext gl;
    for (const std::string& name : scene::preset_names()) {
      if (const int signal = signals.received(); signal != 0) return interrupted_status(signal);
      const auto t0 = std::chrono::steady_clock::now();
      // `rotviz render NAME --size SIZE`, recorded so that --from-png renders it again, and the
      // same still as vector figures for documents (96 dpi: the PNG's size in points).
      Figure figure(scene::load_scene(name));
      figure.size = size;
      figure.source.origin = name;
      const int still = figure_frame(figure);
      const scene::Scene scene = evaluate_figure(figure, signals.stop_check());
      const fs::path png = default_output(name, OutputKind::png, std::nullopt, dir);
      write_figure_png(png, render_image(gl.renderer, figure, scene), figure, still);
      write_vector(gl.renderer, figure, scene,
                   {{default_output(name, OutputKind::pdf, std::nullopt, dir), VectorFormat::pdf},
                    {default_output(name, OutputKind::svg, std::nullopt, dir), VectorFormat::svg}});
      entries.push_back({name, figure.scene.title, figure.scene.description,
                         !args.stills_only && scene::frame_count(figure.scene, figure.values) > 1});
      if (!args.quiet)
        std::fprintf(stderr, "rotviz: %s (%.2f s)\n", png.c_str(), seconds_since(t0));
    }
  }

  // --- The animations: a GIF for web pages, an MP4 for slides --------------------------------
  for (const Entry& e : entries) {
    if (!e.animated) continue;
    for (VideoFormat format : {VideoFormat::gif, VideoFormat::mp4}) {
      const auto t0 = std::chrono::steady_clock::now();
      Figure figure(scene::load_scene(e.name));
      figure.size = animation;
      Sequence sequence;
      sequence.range = {0, scene::frame_count(figure.scene, figure.values)};
      sequence.video = format;
      sequence.fps = figure.scene.timeline.fps;
      sequence.out = default_output(e.name, OutputKind::video, format, dir);
      ProgressReport report(true);
      const Outcome outcome =
          write_sequence(figure, sequence, signals.stop_check(), report.callbacks());
      if (outcome.stopped) {
        return report_stopped(*outcome.stopped, sequence.out.string(), true, report);
      }
      if (!args.quiet) {
        std::fprintf(stderr, "rotviz: %s (%d frames, %.2f s)\n", sequence.out.c_str(),
                     sequence.range.end, seconds_since(t0));
      }
    }
  }

  // --- The index ------------------------------------------------------------------------------
  const std::string html = index_html(entries);
  const std::string index = (dir / "index.html").string();
  write_atomically(index, [&](std::FILE* f) { std::fwrite(html.data(), 1, html.size(), f); });
  if (!args.quiet) {
    std::fprintf(stderr, "rotviz: %s: %zu presets in %.1f s\n", index.c_str(), entries.size(),
                 seconds_since(start));
  }
  return 0;
}

}  // namespace

Command add_gallery_command(CLI::App& root) {
  Command cmd;
  auto args = std::make_shared<GalleryArguments>();
  cmd.app = root.add_subcommand(
      "gallery",
      "Render every preset's still figure, a GIF and an MP4 of the animated ones, "
      "and an index.html");
  cmd.app
      ->add_option("-o,--output", args->out,
                   "directory for NAME.png, .pdf, .svg, .gif, .mp4, index.html")
      ->capture_default_str();
  cmd.app->add_option("--size", args->size, "still size WIDTHxHEIGHT")->capture_default_str();
  cmd.app
      ->add_option("--animation-size", args->animation_size,
                   "GIF and MP4 size WIDTHxHEIGHT (even numbers for MP4)")
      ->capture_default_str();
  cmd.app->add_flag("--stills", args->stills_only, "only the still figures (and the index)");
  cmd.app->add_flag("-q,--quiet", args->quiet, "print nothing on success");
  cmd.run = [args] { return run(*args); };
  return cmd;
}

}  // namespace rotviz

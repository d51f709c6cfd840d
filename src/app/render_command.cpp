#include "app/render_command.hpp"

#include "app/frame_range.hpp"
#include "app/output_directory.hpp"
#include "app/scene_arguments.hpp"
#include "app/strip.hpp"
#include "output/frame_writer.hpp"
#include "output/png.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"

#include <chrono>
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
  bool transparent = false;
  bool quiet = false;
};

std::string frame_file(const fs::path& dir, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", frame);
  return (dir / name).string();
}

int run(const RenderArguments& args) {
  // --- Scene, size and frames -------------------------------------------------------------
  const LoadedScene s = load_scene(args.scene);
  const Size size = parse_size(args.size);
  const int frames = scene::frame_count(s.description, s.params);
  FrameRange range{};
  bool sequence = false;
  std::vector<int> strip;
  if (!args.strip.empty()) {
    strip = parse_frame_list(args.strip, frames);
    if (static_cast<long long>(size.width) * static_cast<long long>(strip.size()) >
        kMaxStripWidth) {
      throw std::invalid_argument("--strip: " + std::to_string(strip.size()) + " frames of width " +
                                  std::to_string(size.width) + " exceed " +
                                  std::to_string(kMaxStripWidth) + " pixels");
    }
  } else if (!args.frames.empty()) {
    range = parse_frame_range(args.frames, frames);
    sequence = true;
  } else {
    const int f = args.frame ? *args.frame : scene::still_frame(s.description, s.params);
    if (f < 0 || f >= frames) {
      throw std::invalid_argument("--frame " + std::to_string(f) + ": the scene has frames 0.." +
                                  std::to_string(frames - 1));
    }
    range = {f, f + 1};
  }

  // --- Output path, checked before any rendering ------------------------------------------
  const std::string suffix = sequence ? "" : strip.empty() ? ".png" : "-strip.png";
  const fs::path out =
      args.out.empty() ? fs::path("renders") / (s.description.name + suffix) : fs::path(args.out);
  if (sequence) {
    if (out.extension() == ".png") {
      throw std::invalid_argument("-o " + out.string() +
                                  ": --frames writes a directory of frame_NNNNN.png files, not one .png");
    }
    prepare_directory(out);
  } else {
    if (out.extension() != ".png") {
      throw std::invalid_argument("-o " + out.string() + ": a single frame is written to a .png file");
    }
    prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
  }

  // Every frame's scene is evaluated before the first pixel, so a bad value cannot stop a
  // sequence half-way. A sequence's scenes are evaluated again as they are rendered rather than
  // kept: up to kMaxFrames of them could not all be held in memory.
  std::vector<scene::Scene> scenes;
  if (!strip.empty()) {
    for (int f : strip) scenes.push_back(scene::evaluate(s.description, s.params, f));
  }
  for (int f = range.begin; f < range.end && strip.empty(); ++f) {
    scene::Scene checked = scene::evaluate(s.description, s.params, f);
    if (!sequence) scenes.push_back(std::move(checked));
  }

  // --- Render -----------------------------------------------------------------------------
  const auto start = std::chrono::steady_clock::now();
  Context context;
  Renderer renderer(context);
  RenderOptions options;
  options.width = size.width;
  options.height = size.height;
  options.transparent = args.transparent;
  if (!strip.empty()) {
    std::vector<Image> tiles(scenes.size());
    for (std::size_t i = 0; i < scenes.size(); ++i) renderer.render(scenes[i], options, tiles[i]);
    save_png(out.string(), tile_horizontally(tiles), still_png_options(s.description));
  } else if (!sequence) {
    Image image;
    renderer.render(scenes.front(), options, image);
    save_png(out.string(), image, still_png_options(s.description));
  } else {
    // One encoder thread beside the renderer: encoding frame n overlaps rendering frame n + 1.
    FrameWriter writer(1, 4, still_png_options(s.description));
    for (int f = range.begin; f < range.end; ++f) {
      Image image = writer.take_buffer();
      renderer.render(scene::evaluate(s.description, s.params, f), options, image);
      writer.submit(std::move(image), frame_file(out, f));
    }
    writer.finish();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!args.quiet) {
    const int n = strip.empty() ? range.end - range.begin : static_cast<int>(strip.size());
    std::fprintf(stderr, "rotviz: wrote %d frame%s to %s in %.2f s (%.1f frames/s)\n", n,
                 n == 1 ? "" : "s", out.c_str(), seconds, n / seconds);
  }
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& root) {
  Command cmd;
  auto args = std::make_shared<RenderArguments>();
  cmd.app = root.add_subcommand("render", "Render a preset or scene file to PNG");
  CLI::App& app = *cmd.app;
  args->scene.add_to(app, true);
  app.add_option("-o,--output", args->out,
                 "a .png file for one frame, a directory for --frames (default: renders/NAME.png "
                 "or renders/NAME/)");
  app.add_option("--size", args->size, "image size WIDTHxHEIGHT")->capture_default_str();
  auto* frame = app.add_option("--frame", args->frame,
                               "render frame N (default: the scene's still figure)");
  app.add_option("--frames", args->frames,
                 "render frames A:B (half-open; A: and :B and : too) as frame_%05d.png")
      ->excludes(frame);
  app.add_option("--strip", args->strip,
                 "render frames F1,F2,... side by side into one .png (a handout strip)")
      ->excludes(frame)
      ->excludes("--frames");
  app.add_flag("--transparent", args->transparent, "transparent background (straight alpha)");
  app.add_flag("-q,--quiet", args->quiet, "print nothing on success");
  cmd.run = [args] { return run(*args); };
  return cmd;
}

}  // namespace rotviz

#include "app/gallery.hpp"

#include "app/frame_range.hpp"
#include "app/output_directory.hpp"
#include "output/png.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace rotviz {
namespace {

struct GalleryArguments {
  std::string out = "renders";
  std::string size = "1920x1080";
  bool quiet = false;
};

int run(const GalleryArguments& args) {
  const Size size = parse_size(args.size);
  const std::filesystem::path dir(args.out);
  prepare_directory(dir);

  Context context;
  Renderer renderer(context);
  RenderOptions options;
  options.width = size.width;
  options.height = size.height;
  Image image;
  for (const std::string& name : scene::preset_names()) {
    const auto start = std::chrono::steady_clock::now();
    const scene::SceneDescription d = scene::load_scene(name);
    const scene::ParameterSet params(d.parameters);
    renderer.render(scene::evaluate(d, params, scene::still_frame(d, params)), options, image);
    const std::string path = (dir / (name + ".png")).string();
    save_png(path, image, still_png_options(d));
    if (!args.quiet) {
      std::fprintf(stderr, "rotviz: %s (%.2f s)\n", path.c_str(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  return 0;
}

}  // namespace

Command add_gallery_command(CLI::App& root) {
  Command cmd;
  auto args = std::make_shared<GalleryArguments>();
  cmd.app = root.add_subcommand("gallery", "Render every preset's still figure into a directory");
  cmd.app->add_option("-o,--output", args->out, "directory for NAME.png")->capture_default_str();
  cmd.app->add_option("--size", args->size, "image size WIDTHxHEIGHT")->capture_default_str();
  cmd.app->add_flag("-q,--quiet", args->quiet, "print nothing on success");
  cmd.run = [args] { return run(*args); };
  return cmd;
}

}  // namespace rotviz

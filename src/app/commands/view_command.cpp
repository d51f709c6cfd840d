#include "app/commands/view_command.hpp"

#include "app/commands/frame_range.hpp"
#include "app/commands/output_directory.hpp"
#include "app/commands/scene_arguments.hpp"
#include "app/viewer/script_runner.hpp"
#include "app/viewer/ui_script.hpp"
#include "app/viewer/viewer.hpp"
#include "output/png.hpp"
#ifdef ROTVIZ_HAVE_SDL2
#include "app/viewer/sdl_window.hpp"
#endif

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

struct ViewArguments {
  SceneArguments scene;
  std::string size = "1280x720";
  bool headless = false;
  std::string script;
  std::string screenshot;
  std::string export_path;
  std::string save_path;
};

/// The largest script file read (a script of 10,000 steps fits in well under this).
constexpr std::uintmax_t kMaxScriptBytes = 1u << 20;

std::string read_script(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw std::invalid_argument("--script " + path + ": cannot read it (" + ec.message() + ")");
  if (size > kMaxScriptBytes) throw std::invalid_argument("--script " + path + ": larger than 1 MiB");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int run(const ViewArguments& args) {
  // --- Scene, script and output paths, all checked before a frame is drawn -----------------
  LoadedScene s = load_scene(args.scene);
  const Size size = parse_size(args.size);
  std::vector<ScriptStep> steps;
  if (!args.script.empty()) steps = parse_script(read_script(args.script), args.script);
  if (args.headless && args.script.empty() && args.screenshot.empty()) {
    throw std::invalid_argument("--headless needs --script STEPS.json or --screenshot PATH.png");
  }
  if (!args.screenshot.empty()) steps.push_back(ScreenshotStep{args.screenshot});
  ViewerOptions options;
  options.figure = size;
  const fs::path renders = "renders";
  options.export_path = args.export_path.empty()
                            ? (renders / (s.description.name + ".png")).string()
                            : args.export_path;
  options.save_path = args.save_path.empty() ? (renders / (s.description.name + ".json")).string()
                                             : args.save_path;
  if (fs::path(options.export_path).extension() != ".png") {
    throw std::invalid_argument("-o " + options.export_path + ": Export PNG writes a .png file");
  }
  if (fs::path(options.save_path).extension() != ".json") {
    throw std::invalid_argument("--save-scene " + options.save_path + ": a scene is a .json file");
  }
  for (const std::string& p : {options.export_path, options.save_path}) {
    const fs::path parent = fs::path(p).parent_path();
    prepare_directory(parent.empty() ? fs::path(".") : parent);
  }

  Viewer viewer(std::move(s), options);
  if (args.headless) {
    run_script(steps, viewer);
    return 0;
  }
#ifdef ROTVIZ_HAVE_SDL2
  SdlWindow window("rotviz view " + args.scene.scene, viewer.width(), viewer.height());
  if (!steps.empty()) {
    run_script(steps, viewer, [&](const Viewer& v) { window.present(v.pixels()); });
    return 0;
  }
  UiInput input;
  while (window.poll(input)) {
    viewer.frame(input);
    window.present(viewer.pixels());
  }
  return 0;
#else
  throw std::invalid_argument(
      "this rotviz was built without a window library (libsdl2-dev was missing): use --headless");
#endif
}

}  // namespace

Command add_view_command(CLI::App& root) {
  Command cmd;
  auto args = std::make_shared<ViewArguments>();
  cmd.app = root.add_subcommand(
      "view", "Turn a preset or scene by hand: a control per parameter, orbit camera, timeline");
  CLI::App& app = *cmd.app;
  args->scene.add_to(app, true);
  app.add_option("--size", args->size, "figure size WIDTHxHEIGHT (the panel is beside it)")
      ->capture_default_str();
  app.add_flag("--headless", args->headless, "no window: run --script or --screenshot and exit");
  app.add_option("--script", args->script,
                 "drive the controls with a JSON script of steps (see docs/cli.md), then exit");
  app.add_option("--screenshot", args->screenshot,
                 "write the window (figure and controls) to this .png after the script, then exit");
  app.add_option("-o,--output", args->export_path,
                 "where Export PNG writes (default: renders/NAME.png)");
  app.add_option("--save-scene", args->save_path,
                 "where Save scene writes (default: renders/NAME.json)");
  cmd.run = [args] { return run(*args); };
  return cmd;
}

}  // namespace rotviz

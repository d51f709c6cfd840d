#include "app/commands/view_command.hpp"

#include "app/commands/scene_arguments.hpp"
#include "app/error_report.hpp"
#include "app/process/file_watch.hpp"
#include "app/viewer/script_runner.hpp"
#include "app/viewer/ui_script.hpp"
#include "app/viewer/viewer.hpp"
#include "figure/figure.hpp"
#include "figure/frame_range.hpp"
#include "figure/output_directory.hpp"
#include "figure/usage_error.hpp"
#include "output/png.hpp"
#ifdef ROTVIZ_HAVE_SDL2
#include "app/viewer/sdl_window.hpp"
#include "scene/user_text.hpp"
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <variant>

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
  bool watch = false;
};

/// The largest script file read (a script of 10,000 steps fits in well under this).
constexpr std::uintmax_t kMaxScriptBytes = 1u << 20;

std::string read_script(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw UsageError("--script " + path + ": cannot read it (" + ec.message() + ")");
  if (size > kMaxScriptBytes) throw UsageError("--script " + path + ": larger than 1 MiB");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The CPU time of the whole process (every thread, llvmpipe's too), in ms.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// --watch: re-reads the scene file into the viewer, one line on stderr either way ("reloaded
// FILE in N ms (CPU M ms)", timed from the save seen to the new figure drawn; or the error, the
// panel showing it under the last good figure). --set applies at the start only: its values live
// on as the user's.
void reload(Viewer& viewer, const SceneArguments& args) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const double cpu_start = process_cpu_ms();
  SceneArguments file = args;
  file.assignments.clear();
  try {
    viewer.reload(load_scene(file));
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    std::fprintf(stderr, "rotviz: reloaded %s in %.0f ms (CPU %.0f ms)\n", args.scene.c_str(), ms,
                 process_cpu_ms() - cpu_start);
  } catch (const std::exception& e) {  // loading, or evaluating the frame shown
    viewer.show_reload_error(error_message(e, &file));
    report_error(e, &file, " (showing the last good figure)");
  }
}

// What the viewer does with a change of the watched file; whether it showed anything new (a
// reload or its error, the file's removal).
bool follow(FileChange change, Viewer& viewer, const SceneArguments& args) {
  if (change == FileChange::written) reload(viewer, args);
  if (change == FileChange::removed) {
    viewer.show_reload_error(args.scene + " was removed");
    std::fprintf(stderr, "rotviz: %s was removed; waiting for it to come back\n",
                 args.scene.c_str());
  }
  return change == FileChange::written || change == FileChange::removed;
}

#ifdef ROTVIZ_HAVE_SDL2
// Frames drawn after the last event or reload: Dear ImGui shows some effects of an input a frame
// or two late (a hover, a button's release, a value typed).
constexpr int kSettleFrames = 3;
// With --watch, how long the idle window sleeps on its events before it looks at the file.
constexpr int kWatchPollMs = 100;

// The window's loop. It draws while the timeline plays, and for every event (input, exposure),
// reload and kSettleFrames frames after it; otherwise it sleeps on the window's events (with
// --watch, kWatchPollMs at a time), so an idle viewer takes no CPU (docs/cli.md: 51% of a core
// before, 0.0% after, 10 s under Xvfb). With ROTVIZ_VIEW_TRACE set it says on stderr how many
// frames it has drawn each time it starts to sleep: the test of this loop counts frames, not
// CPU time.
void window_loop(SdlWindow& window, Viewer& viewer, FileWatch* watch, const SceneArguments& args) {
  const bool trace = std::getenv("ROTVIZ_VIEW_TRACE") != nullptr;
  UiInput input;
  long long drawn = 0;
  int settle = kSettleFrames;
  bool asleep = false;
  for (;;) {
    const bool busy = viewer.playing() || settle > 0;
    if (!busy && !asleep) {
      if (trace)
        std::fprintf(stderr, "rotviz: view: %lld frames drawn; waiting for events\n", drawn);
      asleep = true;
    }
    const SdlWindow::Events got = window.wait(input, busy ? 0 : watch ? kWatchPollMs : -1);
    if (got == SdlWindow::Events::closed) return;
    bool changed = got == SdlWindow::Events::some;
    if (watch && follow(watch->wait(0), viewer, args)) changed = true;
    if (changed) settle = kSettleFrames;
    if (!busy && !changed) continue;
    asleep = false;
    viewer.frame(input);
    window.present(viewer.pixels());
    ++drawn;
    if (settle > 0) --settle;
  }
}
#endif

int run(const ViewArguments& args) {
  // --- Scene, script and output paths, all checked before a frame is drawn -----------------
  LoadedScene s = load_scene(args.scene);
  const Size size = parse_size(args.size);
  std::vector<ScriptStep> steps;
  if (!args.script.empty()) steps = parse_script(read_script(args.script), args.script);
  if (args.headless && args.script.empty() && args.screenshot.empty()) {
    throw UsageError("--headless needs --script STEPS.json or --screenshot PATH.png");
  }
  if (!args.screenshot.empty()) steps.push_back(ScreenshotStep{args.screenshot});
  if (args.watch) check_watchable(args.scene.scene);
  for (std::size_t i = 0; i < steps.size() && !args.watch; ++i) {
    if (std::holds_alternative<WaitReloadStep>(steps[i])) {
      throw UsageError("--script " + args.script + ": step " + std::to_string(i + 1) +
                       " waits for a reload; add --watch (and give a FILE.json)");
    }
  }
  ViewerOptions options;
  options.figure = size;
  const std::string& name = s.description.name;
  options.export_path =
      args.export_path.empty() ? default_output(name, OutputKind::png).string() : args.export_path;
  options.save_path =
      args.save_path.empty() ? default_output(name, OutputKind::scene).string() : args.save_path;
  if (fs::path(options.export_path).extension() != ".png") {
    throw UsageError("-o " + options.export_path + ": Export PNG writes a .png file");
  }
  if (fs::path(options.save_path).extension() != ".json") {
    throw UsageError("--save-scene " + options.save_path + ": a scene is a .json file");
  }
  for (const std::string& p : {options.export_path, options.save_path}) {
    const fs::path parent = fs::path(p).parent_path();
    prepare_directory(parent.empty() ? fs::path(".") : parent);
  }

  std::unique_ptr<FileWatch> watch;
  if (args.watch) watch = std::make_unique<FileWatch>(args.scene.scene, "--watch");
  Viewer viewer(std::move(s), options);
  // A wait_reload step: the next save within the time, a removal on the way shown.
  const ReloadWait wait_reload = [&](int timeout_ms) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      const auto left =
          std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      const FileChange change = watch->wait(static_cast<int>(std::max<long long>(0, left.count())));
      follow(change, viewer, args.scene);
      if (change == FileChange::written) return true;
      if (change == FileChange::none) return false;
    }
  };
  const ReloadWait no_wait;
  const ReloadWait& waits = watch ? wait_reload : no_wait;
  if (args.headless) {
    run_script(steps, viewer, {}, waits);
    return 0;
  }
#ifdef ROTVIZ_HAVE_SDL2
  SdlWindow window("rotviz view " + args.scene.scene, viewer.width(), viewer.height());
  if (!steps.empty()) {
    run_script(
        steps, viewer, [&](const Viewer& v) { window.present(v.pixels()); }, waits);
    return 0;
  }
  window_loop(window, viewer, watch.get(), args.scene);
  return 0;
#else
  throw UsageError(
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
  app.add_flag("--watch", args->watch,
               "re-read FILE.json whenever it is saved: the new figure, or the error in the "
               "panel under the last good one");
  cmd.run = [args] { return run(*args); };
  return cmd;
}

}  // namespace rotviz

#include "app/commands/test_command.hpp"

#include "app/test/suite_init.hpp"
#include "app/test/suite_runner.hpp"
#include "app/test/test_worker.hpp"
#include "figure/usage_error.hpp"

#include <memory>
#include <stdexcept>
#include <thread>

namespace rotviz {
namespace {

struct TestArguments {
  std::vector<std::string> paths;
  int jobs = 0;
  std::vector<std::string> only;
  std::string report;
  std::string init;
  bool update = false;
  bool worker = false;
  std::vector<std::string> allow_outside;
};

int run(const TestArguments& args) {
  const int jobs = args.jobs > 0
                       ? args.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (!args.init.empty()) {
    if (args.update || !args.only.empty() || !args.report.empty()) {
      throw UsageError("test --init DIR [SCENE.json...] takes only -j");
    }
    return init_suite(args.init, args.paths, jobs);
  }
  const auto json = [](const std::string& s) {
    return s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0;
  };
  if (args.paths.empty() && !args.only.empty() && json(args.only.back())) {
    throw UsageError("test: --only takes every name after it, so '" + args.only.back() +
                     "' was read as a figure's name: give MANIFEST.json first");
  }
  if (args.paths.size() != 1) {
    throw UsageError(
        "test: give one MANIFEST.json (or --init DIR to start a suite); see `rotviz test --help`");
  }
  if (args.worker) {
    return run_test_worker(args.paths[0], args.report, args.allow_outside, args.update);
  }
  return run_suite({args.paths[0], jobs, args.only, args.report, args.update, args.allow_outside});
}

}  // namespace

Command add_test_command(CLI::App& root) {
  Command cmd;
  auto args = std::make_shared<TestArguments>();
  cmd.app = root.add_subcommand(
      "test",
      "Render the figures of a manifest and compare each with its golden (exit 0 all "
      "passed, 1 any failed, 2 on error); --init DIR starts a suite");
  CLI::App& app = *cmd.app;
  app.add_option("paths", args->paths, "MANIFEST.json; with --init, scene files to start from")
      ->type_name("MANIFEST.json");
  app.add_option("-j,--jobs", args->jobs,
                 "figures rendered at once, each by its own worker process (default: the "
                 "number of cores)")
      ->check(CLI::Range(1, 256));
  app.add_option("--only", args->only, "check only the figures of these names")
      ->type_name("NAME...");
  app.add_option("--report", args->report,
                 "directory for index.html, junit.xml, summary.json and the figures' images "
                 "(default: rotviz-report/ beside the manifest)");
  app.add_option("--allow-outside", args->allow_outside,
                 "a folder the manifest may also name scenes and goldens in (repeatable); "
                 "without it, every file a manifest names lies inside the manifest's folder")
      ->type_name("DIR")
      ->allow_extra_args(false);
  app.add_flag("--update", args->update,
               "write the goldens of failing and missing figures (never of passing ones)");
  app.add_option("--init", args->init,
                 "write DIR/rotviz-test.json for the presets (or the scene files given) and "
                 "make its goldens")
      ->type_name("DIR");
  app.add_flag("--worker", args->worker)->group("");  // the runner's own worker processes
  cmd.run = [args] { return run(*args); };
  return cmd;
}

}  // namespace rotviz

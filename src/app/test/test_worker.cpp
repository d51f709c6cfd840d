#include "app/test/test_worker.hpp"

#include "app/process/interrupt_signals.hpp"
#include "app/test/figure_check.hpp"
#include "app/test/report_directory.hpp"
#include "render/context.hpp"
#include "scene/user_text.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <string>

namespace rotviz {

int run_test_worker(const std::string& manifest_path, const std::string& report,
                    const std::vector<std::string>& allow_outside, bool update) {
  // Before the context's threads: the parent's SIGTERM stops a figure in its evaluation
  // (EvaluationStopped, exit 143 from main) or after it, with no file half-written.
  InterruptSignals signals;
  const Manifest manifest = read_manifest(manifest_path, allow_outside);
  const Directory figures = open_report_figures(open_report_directory(manifest, report));
  Context context;
  Renderer renderer(context);
  const nlohmann::json hello = {{"renderer", context.renderer()}, {"version", context.version()}};
  std::printf("%s\n", hello.dump().c_str());
  std::fflush(stdout);
  std::string line;
  while (std::getline(std::cin, line)) {
    std::size_t index = 0;
    try {
      index = std::stoul(line);
    } catch (const std::exception&) {
      index = manifest.figures.size();
    }
    if (index >= manifest.figures.size()) {
      std::fprintf(stderr, "rotviz: test worker: '%s' is not a figure's index\n",
                   scene::printable_text(line, scene::kQuotedChars).c_str());
      return 2;
    }
    const FigureResult r = check_figure(manifest, manifest.figures[index], renderer, figures,
                                        update, signals.stop_check());
    if (const int signal = signals.received(); signal != 0) return interrupted_status(signal);
    std::printf("%s\n", to_json_line(r).c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace rotviz

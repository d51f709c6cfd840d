#include "app/test/suite_runner.hpp"

#include "app/process/interrupt_signals.hpp"
#include "app/test/figure_render.hpp"
#include "app/test/manifest.hpp"
#include "app/test/report_directory.hpp"
#include "app/test/report_html.hpp"
#include "app/test/report_junit.hpp"
#include "app/test/report_summary.hpp"
#include "app/test/suite_run.hpp"
#include "app/test/worker_pool.hpp"
#include "output/atomic_file.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/parameter.hpp"
#include "scene/user_text.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

std::vector<std::size_t> selected(const Manifest& m, const std::vector<std::string>& only) {
  std::vector<std::size_t> indices;
  std::vector<std::string> names;
  for (const FigureSpec& f : m.figures) names.push_back(f.name);
  for (std::size_t i = 0; i < m.figures.size(); ++i) {
    if (only.empty() || std::find(only.begin(), only.end(), m.figures[i].name) != only.end()) {
      indices.push_back(i);
    }
  }
  for (const std::string& name : only) {
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    std::string hint;
    for (const std::string& s : scene::suggestions(name, names))
      hint += (hint.empty() ? "" : ", ") + s;
    throw ManifestError("--only " + name + ": " + m.path.string() + " has no figure of that name" +
                        (hint.empty() ? "" : " (did you mean " + hint + "?)"));
  }
  return indices;
}

void write_text(const Directory& dir, const std::string& name, const std::string& text) {
  write_atomically(dir, name, [&](std::FILE* f) { std::fwrite(text.data(), 1, text.size(), f); });
}

// `path` from `base`, both as the command line gives them (relative to the working directory);
// lexically, as `..` steps where needed; absolute when no relative path leads there.
std::string relative_to(const std::string& path, const fs::path& base) {
  const fs::path to = fs::absolute(path).lexically_normal();
  const fs::path rel = to.lexically_relative(fs::absolute(base).lexically_normal());
  std::string s = (rel.empty() ? to : rel).string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s.empty() ? "." : s;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

int run_suite(const SuiteOptions& options) {
  InterruptSignals signals;  // before any thread starts
  const auto start = std::chrono::steady_clock::now();
  const std::time_t started = std::time(nullptr);

  // --- The manifest and every figure's scene, checked before anything is written ------------
  const Manifest m = read_manifest(options.manifest, options.allow_outside);
  const std::vector<std::size_t> indices = selected(m, options.only);
  for (std::size_t i : indices) load_figure(m, m.figures[i]);
  const Directory report = open_report_directory(m, options.report);
  open_report_figures(report);

  // --- The figures, by the workers; one line each, in manifest order ------------------------
  // Each worker opens the same report directory the same way (--report only when it was given).
  std::vector<std::string> argv = {"/proc/self/exe", "test", options.manifest, "--worker"};
  if (!options.report.empty()) argv.insert(argv.end(), {"--report", options.report});
  for (const std::string& dir : options.allow_outside) {
    argv.insert(argv.end(), {"--allow-outside", dir});
  }
  if (options.update) argv.push_back("--update");
  SuiteRun run;
  run.manifest = &m;
  run.started = started;
  run.report = relative_to(report.label().empty() ? "." : report.label(), m.dir);
  for (std::size_t i : indices) run.figures.push_back(&m.figures[i]);
  const PoolRun pool = run_worker_pool(
      argv, indices, options.jobs,
      [&](std::size_t k, const FigureResult& r) {
        const FigureSpec& f = *run.figures[k];
        std::string why = explain(r, f, m);
        if (r.updated) {
          why = "wrote " + f.golden_label + " (" +
                (r.verdict == Verdict::missing_golden ? std::string("it was missing")
                                                      : to_string(r.verdict) + (": " + why)) +
                ")";
        }
        std::printf("%-7s %s: %s\n", upper(status_word(r)).c_str(), f.name.c_str(),
                    scene::printable_text(why).c_str());
        std::fflush(stdout);
      },
      signals);
  if (pool.signal != 0) {
    std::fprintf(stderr, "rotviz: stopped by %s; the report was not written\n",
                 signal_name(pool.signal));
    return interrupted_status(pool.signal);
  }
  run.results = pool.results;
  run.renderer = pool.renderer;
  run.version = pool.version;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // --- The report and the summary -------------------------------------------------------------
  write_text(report, "summary.json", report_summary(run));
  write_text(report, "junit.xml", report_junit(run));
  write_text(report, "index.html", report_html(run));
  const int failed = run.count("fail"), errors = run.count("error"), updated = run.count("updated");
  std::printf("rotviz test: %zu figures, %d passed, %d failed, %d errors", run.results.size(),
              run.count("pass"), failed, errors);
  if (updated > 0) std::printf(", %d golden%s written", updated, updated == 1 ? "" : "s");
  std::printf(" (%.2f s); report: %s\n", run.seconds,
              scene::printable_text(report.path_of("index.html")).c_str());
  if (updated > 0) {
    std::printf("look at every golden written (the report shows them) before committing it\n");
  }
  return failed + errors > 0 ? 1 : 0;
}

}  // namespace rotviz

#include "app/test/report_junit.hpp"

#include "output/markup_text.hpp"

#include <cstdio>
#include <cstring>

namespace rotviz {
namespace {

std::string seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", s);
  return buffer;
}

std::string attribute(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + markup_escape(value) + "\"";
}

}  // namespace

std::string report_junit(const SuiteRun& run) {
  const std::string suite = run.manifest->path.stem().string();
  const std::string counts = attribute("tests", std::to_string(run.results.size())) +
                             attribute("failures", std::to_string(run.count("fail"))) +
                             attribute("errors", std::to_string(run.count("error")));
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" +
                  attribute("name", "rotviz test") + counts +
                  attribute("time", seconds(run.seconds)) + ">\n<testsuite" +
                  attribute("name", suite) + counts + attribute("skipped", "0") +
                  attribute("time", seconds(run.seconds)) + ">\n<properties>\n<property" +
                  attribute("name", "manifest") + attribute("value", run.manifest->path.string()) +
                  "/>\n<property" + attribute("name", "renderer") +
                  attribute("value", run.renderer + ", " + run.version) + "/>\n</properties>\n";
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    const FigureSpec& f = *run.figures[i];
    const FigureResult& r = run.results[i];
    const std::string why = explain(r, f, *run.manifest);
    x += "<testcase" + attribute("name", f.name) + attribute("classname", "rotviz." + suite) +
         attribute("file", run.manifest->path.string()) + attribute("time", seconds(r.seconds));
    const std::string status = status_word(r);
    if (status == "pass") {
      x += "/>\n";
      continue;
    }
    x += ">\n";
    if (status == "updated") {
      x += "<system-out>" + markup_escape("golden " + f.golden_label + " written: " + why) +
           "</system-out>\n";
    } else {
      std::string body = "golden: " + f.golden_label + "\n";
      if (r.width > 0) body += "result: " + report_image(f, "result") + "\n";
      if (r.diff_image) body += "difference x10: " + report_image(f, "diff") + "\n";
      if (r.diff.same_size && r.golden_image) {
        char stats[200];
        std::snprintf(stats, sizeof stats,
                      "largest channel difference: %d\npixels beyond %d levels: %zu "
                      "(%.6f%%)\nrms: %.6f\n",
                      r.diff.largest, f.tolerance.max_channel, r.diff.beyond,
                      100.0 * r.diff.fraction, r.diff.rms);
        body += stats;
      }
      const char* element = status == "error" ? "error" : "failure";
      x += std::string("<") + element + attribute("type", to_string(r.verdict)) +
           attribute("message", why) + ">" + markup_escape(body) + "</" + element + ">\n";
    }
    x += "</testcase>\n";
  }
  return x + "</testsuite>\n</testsuites>\n";
}

}  // namespace rotviz

#include "app/test/report_junit.hpp"

#include "output/markup_text.hpp"

#include <unistd.h>
#include <climits>
#include <cstdio>
#include <cstring>
#include <ctime>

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

// Ant's ISO8601_DATETIME_PATTERN, YYYY-MM-DDTHH:MM:SS with no time zone: the time in UTC.
std::string timestamp(std::time_t t) {
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &utc);
  return buffer;
}

// Ant's schema asks for a non-empty host name, "localhost" when it cannot be determined.
std::string hostname() {
  char buffer[HOST_NAME_MAX + 1] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return "localhost";
  return buffer;
}

std::string property(const char* name, const std::string& value) {
  return "<property" + attribute("name", name) + attribute("value", value) + "/>\n";
}

}  // namespace

// The file validates against both schemas of tests/cli/junit/ (the Jenkins xUnit plugin's
// junit-10.xsd and Ant's): <testsuites> without attributes (Ant allows none) around one
// <testsuite> with Ant's package and id; properties, the testcases, system-out and system-err
// in that order; a testcase has name, classname and time, and at most one failure or error
// (junit-10 has no testcase@file: the manifest is a property). An updated golden is said in
// the suite's system-out, as Ant allows no output inside a testcase.
std::string report_junit(const SuiteRun& run) {
  const std::string suite = run.manifest->path.stem().string();
  const std::string base = "relative to the folder of the manifest " + run.manifest->path.string();
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite" +
                  attribute("name", suite) + attribute("package", "rotviz") + attribute("id", "0") +
                  attribute("tests", std::to_string(run.results.size())) +
                  attribute("failures", std::to_string(run.count("fail"))) +
                  attribute("errors", std::to_string(run.count("error"))) +
                  attribute("skipped", "0") + attribute("time", seconds(run.seconds)) +
                  attribute("timestamp", timestamp(run.started)) +
                  attribute("hostname", hostname()) + ">\n<properties>\n" +
                  property("manifest", run.manifest->path.string()) + property("paths", base) +
                  property("report", run.report) +
                  property("renderer", run.renderer + ", " + run.version) + "</properties>\n";
  std::string out = "Paths are " + base + ".\n";
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    const FigureSpec& f = *run.figures[i];
    const FigureResult& r = run.results[i];
    const std::string why = explain(r, f, *run.manifest);
    x += "<testcase" + attribute("name", f.name) + attribute("classname", "rotviz." + suite) +
         attribute("time", seconds(r.seconds));
    const std::string status = status_word(r);
    if (status == "updated") {
      out += f.name + ": golden " + f.golden_label + " written (" + why + ")\n";
    }
    if (status == "pass" || status == "updated") {
      x += "/>\n";
      continue;
    }
    std::string body = "golden: " + f.golden_label + "\n";
    if (r.golden_image) body += "golden copy: " + run.from_base(report_image(f, "golden")) + "\n";
    if (r.width > 0) body += "result: " + run.from_base(report_image(f, "result")) + "\n";
    if (r.diff_image) {
      body += "difference x10: " + run.from_base(report_image(f, "diff")) + "\n";
    }
    if (r.diff.same_size && r.golden_image) {
      char stats[200];
      std::snprintf(stats, sizeof stats,
                    "largest channel difference: %d\npixels beyond %d levels: %zu "
                    "(%.6f%%)\nrms: %.6f\n",
                    r.diff.largest, f.tolerance.max_channel, r.diff.beyond, 100.0 * r.diff.fraction,
                    r.diff.rms);
      body += stats;
    }
    body += "(paths " + base + ")\n";
    const char* element = status == "error" ? "error" : "failure";
    x += std::string(">\n<") + element + attribute("type", to_string(r.verdict)) +
         attribute("message", why) + ">" + markup_escape(body) + "</" + element +
         ">\n</testcase>\n";
  }
  return x + "<system-out>" + markup_escape(out) + "</system-out>\n<system-err></system-err>\n" +
         "</testsuite>\n</testsuites>\n";
}

}  // namespace rotviz

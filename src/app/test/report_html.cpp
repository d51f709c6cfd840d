#include "app/test/report_html.hpp"

#include "output/markup_text.hpp"

#include <cstdio>
#include <cstring>

namespace rotviz {
namespace {

std::string img(const std::string& src, int w, int h, const std::string& alt) {
  return "<img src=\"" + markup_escape(src) + "\" width=\"" + std::to_string(w) + "\" height=\"" +
         std::to_string(h) + "\" alt=\"" + markup_escape(alt) + "\">";
}

std::string number(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

std::string details(const FigureSpec& f) {
  std::string d = "scene " + f.scene_label;
  for (const std::string& a : f.assignments) d += ", " + a;
  if (f.degrees) d += " (degrees)";
  if (f.frame) d += ", frame " + std::to_string(*f.frame);
  if (!f.frames.empty()) d += ", frames " + f.frames;
  d += ", " + std::to_string(f.size.width) + "x" + std::to_string(f.size.height);
  if (f.transparent) d += ", transparent";
  if (f.supersample > 1) d += ", supersample " + std::to_string(f.supersample);
  return d;
}

std::string row(const SuiteRun& run, std::size_t i) {
  const FigureSpec& f = *run.figures[i];
  const FigureResult& r = run.results[i];
  const std::string status = status_word(r);
  std::string h = "<tr class=\"" + status + "\" id=\"figure-" + f.name +
                  "\">\n<td class=\"status\">" + status + "</td>\n<td><b>" + markup_escape(f.name) +
                  "</b>";
  if (!f.description.empty()) h += "<br>" + markup_escape(f.description);
  h += "<div class=\"small\">" + markup_escape(details(f)) + "<br>golden " +
       markup_escape(f.golden_label) + "</div><p>" + markup_escape(explain(r, f, *run.manifest)) +
       "</p></td>\n";
  h += "<td>" +
       (r.golden_image
            ? img(report_image(f, "golden"), r.golden_width, r.golden_height, "golden of " + f.name)
            : std::string("<span class=\"none\">no golden</span>")) +
       "</td>\n";
  h += "<td>" +
       (r.width > 0 ? img(report_image(f, "result"), r.width, r.height, "result of " + f.name)
                    : std::string("<span class=\"none\">not rendered</span>")) +
       "</td>\n";
  h += "<td>" +
       (r.diff_image ? img(report_image(f, "diff"), r.width, r.height, "difference of " + f.name)
                     : std::string("<span class=\"none\">") +
                           (r.diff.identical ? "identical" : "none") + "</span>") +
       "</td>\n";
  h += "<td class=\"stats\">";
  if (r.diff.same_size && r.golden_image) {
    h += "RMS " + number("%.3f", r.diff.rms) + "<br>beyond tolerance " +
         number("%.4f", 100.0 * r.diff.fraction) + "% (" + std::to_string(r.diff.beyond) +
         " px)<br>largest " + std::to_string(r.diff.largest) + "<br>";
  }
  h += "<span class=\"small\">tolerance " + std::to_string(f.tolerance.max_channel) +
       " levels on at most " + number("%.4f", 100.0 * f.tolerance.max_fraction) +
       "% of pixels</span></td>\n</tr>\n";
  return h;
}

}  // namespace

std::string report_html(const SuiteRun& run) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>rotviz test: " +
      markup_escape(run.manifest->path.filename().string()) +
      "</title>\n<style>\n"
      "body { font-family: sans-serif; margin: 1.5em; color: #222; }\n"
      "table { border-collapse: collapse; } td, th { border: 1px solid #ccc; padding: .4em; "
      "vertical-align: top; text-align: left; }\n"
      "td p { max-width: 22em; } .small { font-size: 85%; color: #555; max-width: 22em; }\n"
      "img { max-width: 26vw; height: auto; background: #808080; display: block; }\n"
      ".status { font-weight: bold; text-transform: uppercase; }\n"
      "tr.pass .status { color: #1a7f37; } tr.fail .status, tr.error .status { color: #c62828; }\n"
      "tr.updated .status { color: #9a6700; } .none { color: #888; }\n"
      "#failures:target tr.pass { display: none; }\n"
      ".filter a { margin-right: 1em; }\n"
      "</style>\n</head>\n<body>\n<h1>rotviz test: " +
      markup_escape(run.manifest->path.string()) + "</h1>\n";
  const int total = static_cast<int>(run.results.size());
  h += "<p class=\"summary\">" + std::to_string(total) +
       " figures: " + std::to_string(run.count("pass")) + " passed, " +
       std::to_string(run.count("fail")) + " failed, " + std::to_string(run.count("error")) +
       " errors";
  if (run.count("updated") > 0)
    h += ", " + std::to_string(run.count("updated")) + " goldens updated";
  h += ". Renderer: " + markup_escape(run.renderer) + ", " + markup_escape(run.version) +
       ".</p>\n<div id=\"failures\">\n<p class=\"filter\"><a href=\"#failures\">Failures only</a>"
       "<a href=\"#\">All figures</a></p>\n"
       "<table>\n<tr><th>Status</th><th>Figure</th><th>Golden</th><th>Result</th>"
       "<th>Difference &times;10</th><th>Statistics</th></tr>\n";
  // Failures, errors and updated goldens first, then the passes; each in manifest order.
  for (int pass_rows = 0; pass_rows < 2; ++pass_rows) {
    for (std::size_t i = 0; i < run.results.size(); ++i) {
      const bool pass = std::strcmp(status_word(run.results[i]), "pass") == 0;
      if (pass == (pass_rows == 1)) h += row(run, i);
    }
  }
  return h + "</table>\n</div>\n</body>\n</html>\n";
}

}  // namespace rotviz

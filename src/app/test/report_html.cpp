#include "app/test/report_html.hpp"

#include "output/markup_text.hpp"

#include <cstdio>
#include <cstring>

namespace rotviz {
namespace {

// An image that is also the link to itself at full size.
std::string img(const std::string& src, int w, int h, const std::string& alt,
                const std::string& cls = "") {
  return "<a href=\"" + markup_escape(src) + "\"" + (cls.empty() ? "" : " class=\"" + cls + "\"") +
         " title=\"full size\"><img src=\"" + markup_escape(src) + "\" width=\"" +
         std::to_string(w) + "\" height=\"" + std::to_string(h) + "\" alt=\"" + markup_escape(alt) +
         "\"></a>";
}

std::string none(const std::string& what) {
  return "<span class=\"none\">" + what + "</span>";
}

// One image of a row, captioned.
std::string panel(const std::string& caption, const std::string& body) {
  return "<figure><figcaption>" + caption + "</figcaption>" + body + "</figure>\n";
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

// A figure's row: what it is and why it passed or failed, its images (golden, result with a
// flip to the golden on the same spot, the difference ×10; each a link to full size) and the
// statistics. A grid, not a table: at a phone's width the images stack under the text.
std::string row(const SuiteRun& run, std::size_t i) {
  const FigureSpec& f = *run.figures[i];
  const FigureResult& r = run.results[i];
  const std::string status = status_word(r);
  const std::string id = "figure-" + f.name;
  std::string h = "<section class=\"row " + status + "\" id=\"" + id +
                  "\">\n<div class=\"about\"><span class=\"status\">" + status + "</span> <b>" +
                  markup_escape(f.name) + "</b>";
  if (!f.description.empty()) h += "<br>" + markup_escape(f.description);
  h += "<div class=\"small\">" + markup_escape(details(f)) + "<br>golden " +
       markup_escape(f.golden_label) + "</div><p>" + markup_escape(explain(r, f, *run.manifest)) +
       "</p></div>\n<div class=\"images\">\n";
  const std::string golden =
      r.golden_image
          ? img(report_image(f, "golden"), r.golden_width, r.golden_height, "golden of " + f.name,
                "golden")
          : none(r.verdict == Verdict::unreadable_golden ? "corrupt golden" : "no golden");
  h += panel("Golden", golden);
  if (r.width > 0) {
    const std::string result =
        img(report_image(f, "result"), r.width, r.height, "result of " + f.name, "result");
    // The flip: a checkbox (no script) that shows the golden in the result's place.
    const std::string flip = r.golden_image && r.diff.same_size
                                 ? "<div class=\"flip\"><input type=\"checkbox\" id=\"flip-" +
                                       f.name + "\"><label for=\"flip-" + f.name +
                                       "\">flip to golden</label><div class=\"stack\">" + result +
                                       golden + "</div></div>"
                                 : result;
    h += panel("Result", flip);
  } else {
    h += panel("Result", none("not rendered"));
  }
  h += panel("Difference &times;10", r.diff_image ? img(report_image(f, "diff"), r.width, r.height,
                                                        "difference of " + f.name, "diff")
                                                  : none(r.diff.identical ? "identical" : "none"));
  h += "</div>\n<div class=\"stats\">";
  if (r.diff.same_size && r.golden_image) {
    h += "RMS " + number("%.3f", r.diff.rms) + "<br>beyond tolerance " +
         number("%.4f", 100.0 * r.diff.fraction) + "% (" + std::to_string(r.diff.beyond) +
         " px)<br>largest " + std::to_string(r.diff.largest) + "<br>";
  }
  h += "<span class=\"small\">tolerance " + std::to_string(f.tolerance.max_channel) +
       " levels on at most " + number("%.4f", 100.0 * f.tolerance.max_fraction) +
       "% of pixels</span></div>\n</section>\n";
  return h;
}

}  // namespace

std::string report_html(const SuiteRun& run) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>rotviz test: " +
      markup_escape(run.manifest->path.filename().string()) +
      "</title>\n<style>\n"
      "* { box-sizing: border-box; }\n"
      "body { font-family: sans-serif; margin: 1.5em; color: #222; }\n"
      "h1 { font-size: 1.4em; overflow-wrap: anywhere; }\n"
      ".row { display: grid; grid-template-columns: minmax(14em, 20em) minmax(0, 1fr) 11em; "
      "gap: 1em; border-top: 1px solid #ccc; padding: .8em 0; }\n"
      ".about p { overflow-wrap: anywhere; } .small { font-size: 85%; color: #555; "
      "overflow-wrap: anywhere; }\n"
      ".images { display: flex; gap: .6em; min-width: 0; }\n"
      "figure { margin: 0; flex: 1 1 0; min-width: 0; } figcaption { font-size: 85%; color: #555; "
      "}\n"
      "img { max-width: 100%; height: auto; background: #808080; display: block; }\n"
      ".images a { display: block; max-width: 100%; }\n"
      ".flip { display: grid; grid-template-columns: auto minmax(0, 1fr); align-items: center; }\n"
      ".flip > .stack { grid-column: 1 / -1; grid-row: 1; }\n"
      ".stack { display: grid; grid-template-columns: minmax(0, 1fr); }\n"
      ".stack > a { grid-area: 1 / 1; }\n"
      ".stack > a.golden { visibility: hidden; }\n"
      "input:checked ~ .stack > a.golden { visibility: visible; }\n"
      "input:checked ~ .stack > a.result { visibility: hidden; }\n"
      "label { font-size: 85%; cursor: pointer; }\n"
      ".status { font-weight: bold; text-transform: uppercase; }\n"
      ".pass .status { color: #1a7f37; } .fail .status, .error .status { color: #c62828; }\n"
      ".updated .status { color: #9a6700; } .none { color: #888; }\n"
      "#failures:target .row.pass { display: none; }\n"
      ".filter a { margin-right: 1em; }\n"
      "@media (max-width: 800px) { body { margin: .6em; } "
      ".row { grid-template-columns: minmax(0, 1fr); } "
      ".images { flex-direction: column; } .images > figure { flex: none; width: 100%; } }\n"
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
       ".</p>\n<p class=\"small\" id=\"paths\">Paths are relative to the folder of the manifest " +
       markup_escape(run.manifest->path.string()) +
       " (this report: " + markup_escape(run.from_base("index.html")) +
       "); the images link to their files beside this page.</p>\n<div id=\"failures\">\n<p "
       "class=\"filter\"><a href=\"#failures\">Failures only</a>"
       "<a href=\"#\">All figures</a></p>\n";
  // Failures, errors and updated goldens first, then the passes; each in manifest order.
  for (int pass_rows = 0; pass_rows < 2; ++pass_rows) {
    for (std::size_t i = 0; i < run.results.size(); ++i) {
      const bool pass = std::strcmp(status_word(run.results[i]), "pass") == 0;
      if (pass == (pass_rows == 1)) h += row(run, i);
    }
  }
  return h + "</div>\n</body>\n</html>\n";
}

}  // namespace rotviz

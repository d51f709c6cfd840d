#include "app/test/report_summary.hpp"

#include <nlohmann/json.hpp>

namespace rotviz {

std::string report_summary(const SuiteRun& run) {
  using nlohmann::json;
  json figures = json::array();
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    const FigureSpec& f = *run.figures[i];
    const FigureResult& r = run.results[i];
    json images = json::object();
    if (r.golden_image) images["golden"] = report_image(f, "golden");
    if (r.width > 0) images["result"] = report_image(f, "result");
    if (r.diff_image) images["diff"] = report_image(f, "diff");
    json j = {
        {"name", f.name},
        {"status", status_word(r)},
        {"verdict", to_string(r.verdict)},
        {"explanation", explain(r, f, *run.manifest)},
        {"golden", f.golden_label},
        {"scene", f.scene_label},
        {"size", {r.width, r.height}},
        {"tolerance",
         {{"max_channel", f.tolerance.max_channel}, {"max_fraction", f.tolerance.max_fraction}}},
        {"images", images},
        {"seconds", r.seconds}};
    if (r.diff.same_size && r.golden_image) {
      j["largest"] = r.diff.largest;
      j["beyond"] = r.diff.beyond;
      j["fraction"] = r.diff.fraction;
      j["rms"] = r.diff.rms;
    }
    figures.push_back(std::move(j));
  }
  const json summary = {{"manifest", run.manifest->path.string()},
                        {"report", run.report},
                        {"renderer", run.renderer},
                        {"gl_version", run.version},
                        {"figures_total", run.results.size()},
                        {"passed", run.count("pass")},
                        {"failed", run.count("fail")},
                        {"errors", run.count("error")},
                        {"updated", run.count("updated")},
                        {"seconds", run.seconds},
                        {"figures", figures}};
  return summary.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace rotviz

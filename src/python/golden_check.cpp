#include "python/golden_check.hpp"

#include "figure/figure.hpp"
#include "figure/output_directory.hpp"
#include "output/atomic_file.hpp"
#include "output/output_error.hpp"
#include "output/png.hpp"
#include "python/diff_statistics.hpp"
#include "scene/user_text.hpp"
#include "suite/golden_comparison.hpp"
#include "suite/report_html.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace py = pybind11;

namespace rotviz::python {
namespace {

namespace fs = std::filesystem;

// The run of a pytest session as a suite: its hints name the plugin's switch.
Manifest session_manifest(const std::string& root) {
  Manifest m;
  m.path = root;
  m.dir = root;
  m.update_command = "pytest --rotviz-update";
  return m;
}

// One check of rotviz_golden: what it compared (a row of the report) and how it came out.
struct GoldenCheck {
  FigureSpec spec;
  FigureResult result;
  std::string root;  // the session's rootdir, the base of the hints
};

// The figure a check was given, as the report describes it; an array is "(array)".
void describe_figure(const py::object& figure, FigureSpec& spec) {
  if (figure.is_none()) {
    spec.scene_label = "(array)";
    return;
  }
  const Figure& f = figure.cast<const Figure&>();
  spec.scene_label = f.source.origin.empty() ? f.scene.name : f.source.origin;
  spec.assignments = f.source.assignments;
  spec.degrees = f.source.degrees;
  spec.frame = figure_frame(f, "frame");
  spec.transparent = f.transparent;
  spec.supersample = f.supersample;
}

// The golden file for reading, -1 when there is none; OutputError when it cannot be opened.
int open_golden(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 && errno != ENOENT)
    throw OutputError("cannot open '" + path + "': " + std::strerror(errno));
  return fd;
}

GoldenCheck check_golden(
    const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& a,
    const std::string& name, const std::string& golden, const std::string& golden_label,
    const std::string& figures_dir, bool update, int max_channel, double max_fraction,
    const py::object& figure, const std::string& description, const std::string& root) {
  GoldenCheck check;
  FigureSpec& spec = check.spec;
  try {
    spec.name = check_figure_name(name, "rotviz_golden.check: the name");
  } catch (const ManifestError& e) {
    throw py::value_error(e.what());
  }
  if (max_channel < 0 || max_channel > 255)
    throw py::value_error("rotviz_golden.check: max_channel must be 0 to 255 levels");
  if (!(max_fraction >= 0 && max_fraction <= 1))
    throw py::value_error("rotviz_golden.check: max_fraction must be a fraction in [0, 1]");
  if (a.ndim() != 3 || a.shape(2) != 4 || a.shape(0) < 1 || a.shape(1) < 1)
    throw py::value_error("rotviz_golden.check: the image must be an H×W×4 uint8 array (RGBA)");
  spec.description = description;
  spec.golden_label = golden_label;
  spec.tolerance = {max_channel, max_fraction};
  describe_figure(figure, spec);
  check.root = root;
  Image actual(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  std::memcpy(actual.rgba.data(), a.data(), actual.rgba.size());
  spec.size = {actual.width, actual.height};

  py::gil_scoped_release unlocked;
  prepare_directory(figures_dir);
  check.result = compare_with_golden(
      actual, spec, [&] { return open_golden(golden); }, Directory::open(figures_dir));
  if (update && !passed(check.result.verdict)) {
    prepare_directory(fs::path(golden).parent_path());
    save_png(golden, actual);  // atomically: a temporary file renamed over the golden
    check.result.updated = true;
  }
  return check;
}

// The run's index.html in `results` (its images already in results/figures/), written
// atomically; returns its path.
std::string golden_report(const std::string& results, const std::string& title,
                          const std::vector<const GoldenCheck*>& checks,
                          const std::string& renderer, const std::string& version, double seconds) {
  const Manifest m = session_manifest(checks.empty() ? results : checks.front()->root);
  SuiteRun run;
  run.manifest = &m;
  for (const GoldenCheck* c : checks) {
    run.figures.push_back(&c->spec);
    run.results.push_back(c->result);
  }
  run.renderer = renderer;
  run.version = version;
  run.seconds = seconds;
  run.title = title;
  const std::string html = report_html(run);
  py::gil_scoped_release unlocked;
  prepare_directory(results);
  const std::string path = (fs::path(results) / "index.html").string();
  write_atomically(path, [&](std::FILE* f) {
    if (std::fwrite(html.data(), 1, html.size(), f) != html.size())
      throw OutputError("cannot write '" + path + "'");
  });
  return path;
}

}  // namespace

void bind_golden_check(py::module_& m) {
  py::class_<GoldenCheck>(m, "_GoldenCheck")
      .def_property_readonly("name", [](const GoldenCheck& c) { return c.spec.name; })
      .def_property_readonly("status", [](const GoldenCheck& c) { return status_word(c.result); })
      .def_property_readonly("verdict",
                             [](const GoldenCheck& c) { return to_string(c.result.verdict); })
      .def_property_readonly("passed",
                             [](const GoldenCheck& c) { return passed(c.result.verdict); })
      .def_property_readonly("updated", [](const GoldenCheck& c) { return c.result.updated; })
      .def_property_readonly("golden", [](const GoldenCheck& c) { return c.spec.golden_label; })
      .def_property_readonly("statistics",
                             [](const GoldenCheck& c) { return diff_statistics(c.result.diff); })
      // Why it passed or failed, in the words of `rotviz test`'s line and report.
      .def_property_readonly(
          "explanation",
          [](const GoldenCheck& c) {
            return scene::printable_text(explain(c.result, c.spec, session_manifest(c.root)));
          })
      // The report's images that exist, by kind, relative to the results folder.
      .def_property_readonly("images", [](const GoldenCheck& c) {
        py::dict d;
        d["result"] = report_image(c.spec, "result");
        if (c.result.golden_image) d["golden"] = report_image(c.spec, "golden");
        if (c.result.diff_image) d["diff"] = report_image(c.spec, "diff");
        return d;
      });
  m.def("_check_golden", &check_golden, py::arg("image"), py::arg("name"), py::arg("golden"),
        py::arg("golden_label"), py::arg("figures_dir"), py::arg("update"), py::arg("max_channel"),
        py::arg("max_fraction"), py::arg("figure"), py::arg("description"), py::arg("root"));
  // User text (paths, names) as the command line prints it: control characters escaped.
  m.def("_printable", [](const std::string& text) { return scene::printable_text(text); });
  m.def("_golden_report", &golden_report, py::arg("results"), py::arg("title"), py::arg("checks"),
        py::arg("renderer"), py::arg("version"), py::arg("seconds"));
}

}  // namespace rotviz::python

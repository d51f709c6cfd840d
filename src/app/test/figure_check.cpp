#include "app/test/figure_check.hpp"

#include "app/test/figure_render.hpp"
#include "output/atomic_file.hpp"
#include "output/output_error.hpp"
#include "output/png.hpp"
#include "render/render_error.hpp"
#include "scene/scene_error.hpp"

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <memory>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

std::string read_all(int fd, const std::string& label) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(fdopen(fd, "rb"), &std::fclose);
  if (!in) {
    close(fd);
    throw OutputError("cannot read '" + label + "'");
  }
  std::string bytes;
  char buffer[65536];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, in.get())) > 0) bytes.append(buffer, n);
  if (std::ferror(in.get())) throw OutputError("cannot read '" + label + "'");
  return bytes;
}

void remove_stale(const Directory& dir, const std::string& name) {
  unlinkat(dir.fd(), name.c_str(), 0);
}

}  // namespace

FigureResult check_figure(const Manifest& manifest, const FigureSpec& figure, Renderer& renderer,
                          const Directory& figures, bool update, const scene::StopCheck& stop) {
  const auto start = std::chrono::steady_clock::now();
  const std::string golden_copy = report_image_name(figure, "golden");
  const std::string result_path = report_image_name(figure, "result");
  const std::string diff_path = report_image_name(figure, "diff");
  FigureResult r;
  Image actual;
  try {
    actual = render_figure(load_figure(manifest, figure), renderer, stop);
  } catch (const ManifestError& e) {
    r.message = e.what();
  } catch (const scene::SceneError& e) {
    r.message = e.what();
  } catch (const RenderError& e) {
    r.message = std::string("render error: ") + e.what();
  }
  for (const std::string& name : {golden_copy, result_path, diff_path}) remove_stale(figures, name);
  if (!r.message.empty()) {
    r.verdict = Verdict::error;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
  r.width = actual.width;
  r.height = actual.height;
  save_png(figures, result_path, actual);

  // The golden through the manifest's confinement: opened once, its bytes both decoded and
  // copied into the report (the same file, whatever changes on disk meanwhile).
  try {
    const int golden = manifest.files->open_file(figure.golden_label);
    if (golden < 0) {
      r.verdict = Verdict::missing_golden;
    } else {
      const std::string bytes = read_all(golden, figure.golden_label);
      const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(
          fmemopen(const_cast<char*>(bytes.data()), bytes.size(), "rb"), &std::fclose);
      if (!in) throw OutputError("cannot read '" + figure.golden_label + "'");
      const Image expected = read_png(in.get(), figure.golden_label).image;
      r.golden_width = expected.width;
      r.golden_height = expected.height;
      r.diff = compare(actual, expected, figure.tolerance);
      write_atomically(figures, golden_copy, [&](std::FILE* f) {
        if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) {
          throw OutputError("short write");
        }
      });
      r.golden_image = true;
      if (!r.diff.same_size) {
        r.verdict = Verdict::size_mismatch;
      } else {
        r.verdict = r.diff.identical ? Verdict::identical
                    : r.diff.pass    ? Verdict::within_tolerance
                                     : Verdict::beyond_tolerance;
        if (!r.diff.identical) {
          save_png(figures, diff_path, difference_x10(actual, expected));
          r.diff_image = true;
        }
      }
    }
  } catch (const OutputError& e) {
    r.verdict = Verdict::unreadable_golden;
    r.message = e.what();
  }
  if (update && !passed(r.verdict)) {
    const auto [dir, name] = manifest.files->parent_of(figure.golden_label, true);
    save_png(dir, name, actual);
    r.updated = true;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace rotviz

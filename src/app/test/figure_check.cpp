#include "app/test/figure_check.hpp"

#include "app/test/figure_render.hpp"
#include "output/atomic_file.hpp"
#include "output/output_error.hpp"
#include "output/png.hpp"
#include "render/render_error.hpp"
#include "scene/scene_error.hpp"

#include <chrono>
#include <fstream>
#include <iterator>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

void copy_file_atomically(const fs::path& from, const fs::path& to) {
  std::ifstream in(from, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw OutputError("cannot read '" + from.string() + "'");
  write_atomically(to.string(), [&](std::FILE* f) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) {
      throw OutputError("short write");
    }
  });
}

void remove_stale(const fs::path& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

}  // namespace

FigureResult check_figure(const Manifest& manifest, const FigureSpec& figure, Renderer& renderer,
                          const fs::path& report, bool update, const scene::StopCheck& stop) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path golden_copy = report / report_image(figure, "golden");
  const fs::path result_path = report / report_image(figure, "result");
  const fs::path diff_path = report / report_image(figure, "diff");
  FigureResult r;
  Image actual;
  try {
    actual = render_figure(figure, load_figure(manifest, figure), renderer, stop);
  } catch (const ManifestError& e) {
    r.message = e.what();
  } catch (const scene::SceneError& e) {
    r.message = e.what();
  } catch (const RenderError& e) {
    r.message = std::string("render error: ") + e.what();
  }
  for (const fs::path& p : {golden_copy, result_path, diff_path}) remove_stale(p);
  if (!r.message.empty()) {
    r.verdict = Verdict::error;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
  r.width = actual.width;
  r.height = actual.height;
  save_png(result_path.string(), actual);

  std::error_code ec;
  if (!fs::exists(figure.golden, ec)) {
    r.verdict = Verdict::missing_golden;
  } else {
    try {
      const Image expected = load_png(figure.golden.string()).image;
      r.golden_width = expected.width;
      r.golden_height = expected.height;
      r.diff = compare(actual, expected, figure.tolerance);
      copy_file_atomically(figure.golden, golden_copy);
      r.golden_image = true;
      if (!r.diff.same_size) {
        r.verdict = Verdict::size_mismatch;
      } else {
        r.verdict = r.diff.identical ? Verdict::identical
                    : r.diff.pass    ? Verdict::within_tolerance
                                     : Verdict::beyond_tolerance;
        if (!r.diff.identical) {
          save_png(diff_path.string(), difference_x10(actual, expected));
          r.diff_image = true;
        }
      }
    } catch (const OutputError& e) {
      r.verdict = Verdict::unreadable_golden;
      r.message = e.what();
    }
  }
  if (update && !passed(r.verdict)) {
    fs::create_directories(figure.golden.parent_path(), ec);
    save_png(figure.golden.string(), actual);
    r.updated = true;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace rotviz

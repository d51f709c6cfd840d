#include "suite/golden_comparison.hpp"

#include "output/atomic_file.hpp"
#include "output/output_error.hpp"
#include "output/png.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>

namespace rotviz {
namespace {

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

}  // namespace

void remove_report_images(const Directory& figures, const FigureSpec& figure) {
  for (const char* kind : {"golden", "result", "diff"})
    unlinkat(figures.fd(), report_image_name(figure, kind).c_str(), 0);
}

FigureResult compare_with_golden(const Image& actual, const FigureSpec& figure,
                                 const std::function<int()>& open_golden,
                                 const Directory& figures) {
  remove_report_images(figures, figure);
  FigureResult r;
  r.width = actual.width;
  r.height = actual.height;
  save_png(figures, report_image_name(figure, "result"), actual);

  // The golden opened once, its bytes both decoded and copied into the report (the same file,
  // whatever changes on disk meanwhile).
  try {
    const int golden = open_golden();
    if (golden < 0) {
      r.verdict = Verdict::missing_golden;
      return r;
    }
    const std::string bytes = read_all(golden, figure.golden_label);
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(
        fmemopen(const_cast<char*>(bytes.data()), bytes.size(), "rb"), &std::fclose);
    if (!in) throw OutputError("cannot read '" + figure.golden_label + "'");
    const Image expected = read_png(in.get(), figure.golden_label).image;
    r.golden_width = expected.width;
    r.golden_height = expected.height;
    r.diff = compare(actual, expected, figure.tolerance);
    write_atomically(figures, report_image_name(figure, "golden"), [&](std::FILE* f) {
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
        save_png(figures, report_image_name(figure, "diff"), difference_x10(actual, expected));
        r.diff_image = true;
      }
    }
  } catch (const OutputError& e) {
    r.verdict = Verdict::unreadable_golden;
    r.message = e.what();
  }
  return r;
}

}  // namespace rotviz

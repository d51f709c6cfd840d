#include "output/pdf_writer.hpp"

#include "output/atomic_file.hpp"
#include "output/cairo_library.hpp"
#include "output/font_face.hpp"
#include "output/output_error.hpp"
#include "output/text_lines.hpp"

#include <cerrno>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <mutex>
#include <optional>

namespace rotviz {
namespace {

cairo_status_t write_to_file(void* closure, const unsigned char* data, unsigned int length) {
  return std::fwrite(data, 1, length, static_cast<std::FILE*>(closure)) == length
             ? CAIRO_STATUS_SUCCESS
             : CAIRO_STATUS_WRITE_ERROR;
}

// The document's creation date: SOURCE_DATE_EPOCH (seconds since 1970, UTC) when it is set, as
// reproducible builds define it (https://reproducible-builds.org/specs/source-date-epoch/);
// otherwise none, so that the same figure is the same bytes on every run (cairo 1.16 writes the
// current time unless told otherwise, and ignores SOURCE_DATE_EPOCH itself). A malformed value
// is an error, as the specification asks.
std::optional<std::string> creation_date() {
  const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
  if (epoch == nullptr) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long seconds = std::strtoll(epoch, &end, 10);
  std::tm utc{};
  const auto t = static_cast<std::time_t>(seconds);
  if (*epoch < '0' || *epoch > '9' || *end != '\0' || errno == ERANGE || seconds > 253402300799 ||
      gmtime_r(&t, &utc) == nullptr) {
    throw OutputError(
        "SOURCE_DATE_EPOCH must be a whole number of seconds since 1970-01-01 "
        "(0 to 253402300799), not '" +
        std::string(epoch).substr(0, 32) + "'");
  }
  char iso[32];
  std::strftime(iso, sizeof iso, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string(iso);
}

void set_color(const CairoLibrary& cairo, cairo_t* cr, const scene::Color& c) {
  cairo.set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

void add_path(const CairoLibrary& cairo, cairo_t* cr, const Polyline2& p, bool closed) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    (i == 0 ? cairo.move_to : cairo.line_to)(cr, p[i].x(), p[i].y());
  }
  if (closed && !p.empty()) cairo.close_path(cr);
}

void draw_fill(const CairoLibrary& cairo, cairo_t* cr, const Fill& f);

void draw_shape(const CairoLibrary& cairo, cairo_t* cr, const Shape& shape) {
  cairo.set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (const auto* s = std::get_if<Stroke>(&shape)) {
    add_path(cairo, cr, s->points, false);
    set_color(cairo, cr, s->color);
    cairo.set_line_width(cr, s->width);
    cairo.set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    if (s->dash > 0) {
      const double pattern[2] = {s->dash, s->gap};
      cairo.set_dash(cr, pattern, 2, 0);
    }
    cairo.stroke(cr);
    cairo.set_dash(cr, nullptr, 0, 0);
    return;
  }
  const Fill& f = std::get<Fill>(shape);
  cairo.set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  if (!f.clip.empty()) {  // painted inside the clip's union only, restored after the outline
    cairo.save(cr);
    for (const Polyline2& c : f.clip) add_path(cairo, cr, c, true);
    cairo.clip(cr);
  }
  draw_fill(cairo, cr, f);
  if (!f.clip.empty()) cairo.restore(cr);
}

void draw_fill(const CairoLibrary& cairo, cairo_t* cr, const Fill& f) {
  for (const Polyline2& c : f.contours) add_path(cairo, cr, c, true);
  if (f.gradient) {
    const Gradient& g = *f.gradient;
    cairo_pattern_t* pattern = cairo.pattern_create_radial(g.focus.x(), g.focus.y(), 0,
                                                           g.center.x(), g.center.y(), g.radius);
    for (const auto& [offset, c] : g.stops) {
      cairo.pattern_add_color_stop_rgba(pattern, offset, c.r, c.g, c.b, c.a);
    }
    cairo.set_source(cr, pattern);
    cairo.pattern_destroy(pattern);  // the context holds its own reference
  } else {
    set_color(cairo, cr, f.color);
  }
  cairo.fill(cr);
  if (f.outline.empty()) return;
  for (const Polyline2& c : f.outline) add_path(cairo, cr, c, f.outline_closed);
  set_color(cairo, cr, f.outline_color);
  cairo.set_line_width(cr, f.outline_width);
  cairo.set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo.stroke(cr);
}

void rounded_rect(const CairoLibrary& cairo, cairo_t* cr, const Box& b, double r) {
  const double x0 = b.min.x(), y0 = b.min.y(), x1 = b.max().x(), y1 = b.max().y();
  cairo.new_sub_path(cr);
  cairo.arc(cr, x1 - r, y0 + r, r, -M_PI / 2, 0);
  cairo.arc(cr, x1 - r, y1 - r, r, 0, M_PI / 2);
  cairo.arc(cr, x0 + r, y1 - r, r, M_PI / 2, M_PI);
  cairo.arc(cr, x0 + r, y0 + r, r, M_PI, 3 * M_PI / 2);
  cairo.close_path(cr);
}

struct FontFaceDeleter {
  void operator()(cairo_font_face_t* f) const { cairo_library().font_face_destroy(f); }
};

// The FreeType faces and their cairo font faces, made once for the process. cairo keeps its
// font caches for the process and keys them by the FT_Face's address, beyond
// cairo_font_face_destroy: faces freed after one PDF and made again for the next could come back
// at an address a cached face of another font had, and cairo then drew that font's glyphs (a
// label's halo outlined in DejaVu Serif Italic instead of Sans, in the second figure of a
// `rotviz gallery` run, depending on where malloc put the faces). Faces that live as long as
// cairo's caches cannot be mistaken. The mutex serialises writers (an FT_Face is not safe to
// share between threads).
struct PdfFonts {
  std::mutex mutex;
  FontFaces faces;
  std::unique_ptr<cairo_font_face_t, FontFaceDeleter> cairo_faces[kFontRoles];

  cairo_font_face_t* face(const CairoLibrary& cairo, FontRole role) {
    auto& f = cairo_faces[static_cast<int>(role)];
    if (!f) f.reset(cairo.ft_font_face_create_for_ft_face(faces.face(role), 0));
    return f.get();
  }
};

PdfFonts& pdf_fonts() {
  static PdfFonts fonts;  // throws OutputError (a font file unreadable) until it succeeds
  return fonts;
}

}  // namespace

void write_pdf(const std::string& path, const DisplayList& list, double dpi, bool with_text) {
  const CairoLibrary& cairo = cairo_library();  // before the file: no output without cairo
  const std::optional<std::string> date = creation_date();  // before the file too
  PdfFonts& fonts = pdf_fonts();
  const std::lock_guard<std::mutex> lock(fonts.mutex);
  write_atomically(path, [&](std::FILE* file) {
    const double to_pt = 72.0 / dpi;
    cairo_surface_t* surface = cairo.pdf_surface_create_for_stream(
        write_to_file, file, list.width * to_pt, list.height * to_pt);
    cairo.pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "rotviz");
    // nullptr: no /CreationDate at all.
    cairo.pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE,
                                   date ? date->c_str() : nullptr);
    cairo_t* cr = cairo.create(surface);
    cairo.scale(cr, to_pt, to_pt);
    for (const DisplayItem& item : list.items) draw_shape(cairo, cr, item.shape);
    for (const TextPanel& p : list.text.panels) {
      rounded_rect(cairo, cr, p.box, p.corner);
      set_color(cairo, cr, p.fill);
      cairo.fill_preserve(cr);
      set_color(cairo, cr, p.edge);
      cairo.set_line_width(cr, p.line_width);
      cairo.stroke(cr);
    }
    if (with_text) {
      for (const TextPiece& t : list.text.pieces) {
        cairo.set_font_face(cr, fonts.face(cairo, t.role));
        cairo.set_font_size(cr, t.font_pixels * fonts.faces.em_per_height(t.role));
        const std::vector<std::string> lines = text_lines(t.text);  // line by line, as the PNG
        for (std::size_t k = 0; k < lines.size(); ++k) {
          const double baseline =
              t.top_left.y() + t.ascent + static_cast<double>(k) * t.font_pixels;
          cairo.move_to(cr, t.top_left.x(), baseline);
          if (t.halo) {  // the PNG's white halo, as the outline of the glyphs under them
            cairo.text_path(cr, lines[k].c_str());
            cairo.set_source_rgba(cr, 1, 1, 1, 0.92 * t.color.a);
            cairo.set_line_width(cr, 2 * t.halo_radius);
            cairo.set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
            cairo.stroke(cr);
            cairo.move_to(cr, t.top_left.x(), baseline);
          }
          set_color(cairo, cr, t.color);
          cairo.show_text(cr, lines[k].c_str());
        }
      }
    }
    cairo.show_page(cr);
    const cairo_status_t status = cairo.status(cr);
    cairo.destroy(cr);
    cairo.surface_finish(surface);
    const cairo_status_t surface_status = cairo.surface_status(surface);
    cairo.surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS || surface_status != CAIRO_STATUS_SUCCESS) {
      throw OutputError(
          path + ": cairo: " +
          cairo.status_to_string(status != CAIRO_STATUS_SUCCESS ? status : surface_status));
    }
  });
}

}  // namespace rotviz

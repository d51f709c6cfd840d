#pragma once
// libcairo, opened when the first PDF is written (output/pdf_writer.cpp, its only user) instead
// of linked: linked, it cost every command (convert, list, a PNG render, ...) its start-up (the
// dynamic loader mapping cairo and the pixman, fontconfig, X11 and xcb libraries it links). The
// types and constants are <cairo.h>'s, <cairo-pdf.h>'s and <cairo-ft.h>'s, from libcairo2-dev;
// Debian's libcairo.so.2 holds the PDF surface and the FreeType font faces itself.
#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo.h>

namespace rotviz {

// Every cairo function the PDF writer calls, as X(name without its cairo_ prefix). A call that
// is not here is a link error (cairo is not linked), so the table cannot miss one.
#define ROTVIZ_CAIRO_FUNCTIONS(X)    \
  X(arc)                             \
  X(clip)                            \
  X(close_path)                      \
  X(create)                          \
  X(destroy)                         \
  X(fill)                            \
  X(fill_preserve)                   \
  X(font_face_destroy)               \
  X(ft_font_face_create_for_ft_face) \
  X(line_to)                         \
  X(move_to)                         \
  X(new_sub_path)                    \
  X(pattern_add_color_stop_rgba)     \
  X(pattern_create_radial)           \
  X(pattern_destroy)                 \
  X(pdf_surface_create_for_stream)   \
  X(pdf_surface_set_metadata)        \
  X(restore)                         \
  X(save)                            \
  X(scale)                           \
  X(set_dash)                        \
  X(set_fill_rule)                   \
  X(set_font_face)                   \
  X(set_font_size)                   \
  X(set_line_cap)                    \
  X(set_line_join)                   \
  X(set_line_width)                  \
  X(set_source)                      \
  X(set_source_rgba)                 \
  X(show_page)                       \
  X(show_text)                       \
  X(status)                          \
  X(status_to_string)                \
  X(stroke)                          \
  X(surface_destroy)                 \
  X(surface_finish)                  \
  X(surface_status)                  \
  X(text_path)

/// The cairo entry points, typed by cairo's own declarations: `cairo.move_to` is cairo_move_to.
struct CairoLibrary {
#define ROTVIZ_CAIRO_MEMBER(name) decltype(&::cairo_##name) name = nullptr;
  ROTVIZ_CAIRO_FUNCTIONS(ROTVIZ_CAIRO_MEMBER)
#undef ROTVIZ_CAIRO_MEMBER
};

/// The process-wide table, filled from libcairo.so.2 at the first call. Throws OutputError, one
/// line naming the library and its Debian package, when the library does not load or lacks a
/// function.
const CairoLibrary& cairo_library();

}  // namespace rotviz

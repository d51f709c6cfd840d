// A stand-in libcairo.so.2 for cli_test.py's pdf_library_errors: every function that rotviz
// resolves (src/output/cairo_library.hpp) but cairo_pdf_surface_set_metadata and
// cairo_show_text. rotviz must refuse it before the first PDF, naming those two, before it
// calls anything here (so no function takes arguments or does any work).
extern "C" {
void cairo_arc() {}
void cairo_clip() {}
void cairo_close_path() {}
void cairo_create() {}
void cairo_destroy() {}
void cairo_fill() {}
void cairo_fill_preserve() {}
void cairo_font_face_destroy() {}
void cairo_ft_font_face_create_for_ft_face() {}
void cairo_line_to() {}
void cairo_move_to() {}
void cairo_new_sub_path() {}
void cairo_pattern_add_color_stop_rgba() {}
void cairo_pattern_create_radial() {}
void cairo_pattern_destroy() {}
void cairo_pdf_surface_create_for_stream() {}
void cairo_restore() {}
void cairo_save() {}
void cairo_scale() {}
void cairo_set_dash() {}
void cairo_set_fill_rule() {}
void cairo_set_font_face() {}
void cairo_set_font_size() {}
void cairo_set_line_cap() {}
void cairo_set_line_join() {}
void cairo_set_line_width() {}
void cairo_set_source() {}
void cairo_set_source_rgba() {}
void cairo_show_page() {}
void cairo_status() {}
void cairo_status_to_string() {}
void cairo_stroke() {}
void cairo_surface_destroy() {}
void cairo_surface_finish() {}
void cairo_surface_status() {}
void cairo_text_path() {}
}

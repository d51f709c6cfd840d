#pragma once
// A display list as a one-page PDF through cairo (opened at the first PDF:
// output/cairo_library.hpp): paths for the strokes and fills, the text as text in embedded
// DejaVu fonts (pdftotext extracts it), a page of width × height pixels at `dpi`.
#include "vector/display_list.hpp"

#include <string>

namespace rotviz {

/// Writes `list` to `path` atomically; without its text when `with_text` is false (the PDF
/// under a LaTeX overlay). Throws OutputError (also when libcairo cannot be loaded).
void write_pdf(const std::string& path, const DisplayList& list, double dpi, bool with_text);

}  // namespace rotviz

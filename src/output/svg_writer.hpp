#pragma once
// A display list as an SVG file: paths for the strokes and fills, <text> for the text (an
// editor such as Inkscape can change it), a page of width × height pixels at `dpi`.
#include "vector/display_list.hpp"

#include <string>

namespace rotviz {

/// The SVG document of `list`.
std::string svg_document(const DisplayList& list, double dpi);

/// Writes svg_document() to `path` atomically. Throws OutputError.
void write_svg(const std::string& path, const DisplayList& list, double dpi);

}  // namespace rotviz

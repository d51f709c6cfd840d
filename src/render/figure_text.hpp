#pragma once
// The figure's text as placed on the image, in pixels (x right, y down from the top-left
// corner): what the text overlay draws into the PNG and what vector figures write as text, so
// both put every word in the same place. Plain data, no GL.
#include "render/font_atlas.hpp"
#include "render/label_layout.hpp"
#include "render/text_markup.hpp"
#include "scene/color.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rotviz {

/// What a run of text is part of.
enum class TextKind { title, caption, readout, warning, table_header, table_cell, label };

/// One run of text in one font: drawn with the top of its line box at `top_left` (the baseline
/// `ascent` pixels lower), `font_pixels` high from the font's ascender to its descender.
struct TextPiece {
  TextKind kind = TextKind::caption;
  FontRole role = FontRole::caption;
  double font_pixels = 0;
  double ascent = 0;
  Eigen::Vector2d top_left = Eigen::Vector2d::Zero();
  std::string text;    // UTF-8, no markup
  scene::Color color;  // alpha included
  bool halo = false;   // a white halo of `halo_radius` pixels behind it (labels)
  double halo_radius = 0;
  int label = -1;  // for TextKind::label: index into FigureText::labels
};

/// A rounded panel behind the readout or the table.
struct TextPanel {
  Box box;
  double corner = 0;      // radius of the rounded corners
  double line_width = 1;  // of the edge
  scene::Color fill, edge;
};

/// A whole label: its markup and the box its pieces fill (for formats that set it as one unit).
struct PlacedLabel {
  std::string markup;
  Box box;
  double baseline = 0;  // y of the main line's baseline
  double font_pixels = 0;
  scene::Color color;
};

/// Panels are drawn first, then the pieces in order.
struct FigureText {
  std::vector<TextPanel> panels;
  std::vector<TextPiece> pieces;
  std::vector<PlacedLabel> labels;
};

}  // namespace rotviz

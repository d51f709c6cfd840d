#pragma once
// The text of a display list as a LaTeX picture over its text-less PDF, in the convention
// Inkscape made common (fig.pdf + fig.pdf_tex, included with \input{fig.pdf_tex}; \svgwidth
// sets the width): labels become math in the document's fonts, the rest text. The layout is
// made for the width the figure has in the document (latex_type_scale), and every size in the
// overlay is a fraction of that width, so at another \svgwidth the text scales with the figure
// and still fits.
#include "vector/display_list.hpp"

#include <string>

namespace rotviz {

/// The caption's size in the document when the figure is set at the width it was made for (a
/// 10 pt document's \small); the other text keeps the PNG's proportions to it (labels 1.41×,
/// title 1.22×, readout 0.78×).
inline constexpr double kLatexCaptionPoints = 9.0;

/// The width the figure will have in the document: what the layout is made for, and the
/// overlay's width unless \svgwidth is set.
struct LatexWidth {
  double points = 0;  // in TeX points (1 in = 72.27 pt), \linewidth taken as 345 pt
  std::string tex;    // as the overlay writes it: "12cm", "0.5\linewidth"
};

/// \linewidth as the layout assumes it: that of a 10 pt article, 345 pt (12.1 cm). A figure
/// set \linewidth wide in another document keeps its layout, with the text scaled by the
/// ratio of the two widths.
inline constexpr double kLatexLinewidthPoints = 345.0;

/// --latex-width's default: the document's whole \linewidth.
inline constexpr const char* kLatexDefaultWidth = "\\linewidth";

/// A width: a positive number and a unit, cm, mm, in, pt, bp or \linewidth ("12cm", "345pt",
/// "0.5\linewidth"). Throws std::invalid_argument naming `option` and what is allowed.
LatexWidth latex_width(const std::string& text, const std::string& option);

/// RenderOptions::type_scale for a `width` × `height` figure set `points` wide in the document:
/// the caption comes out at kLatexCaptionPoints. Throws std::invalid_argument (naming `option`)
/// when the text would be less than a quarter or more than 8 times the PNG's.
double latex_type_scale(int width, int height, double points, const std::string& option);

/// Whether the text of a `width` × `height` figure fits its page: the title's and caption's
/// lines (centred, so a negative left edge is a line wider than the page), the readout's and
/// table's panels and the labels inside it and clear of each other. At a type scale too large
/// for the figure the layout pushes them off the page or onto each other.
bool latex_text_fits(const FigureText& text, int width, int height);

/// Label markup as LaTeX math: x' → $x'$, R_0 → $R_0$, ^{A}R_{B} → ${}^{A}R_{B}$, Greek letters
/// → their commands (φ → \varphi, θ → \theta, ...), ° → ^\circ, super- and subscript characters
/// (ᵀ ₁ ᴬ) → scripts, a combining circumflex → \hat of the symbol before it. One line: a line
/// break becomes a space (latex_overlay sets each line of a label apart).
std::string latex_math(const std::string& markup);

/// Text outside math mode with TeX's special characters escaped, | < > ~ ^ \ as their text
/// commands, super- and subscript characters through \textsuperscript and \textsubscript.
std::string latex_text(const std::string& text);

/// The .pdf_tex file over `pdf_name` (the PDF's file name, as \includegraphics finds it), for a
/// figure `width` wide in the document (unless \svgwidth says otherwise).
std::string latex_overlay(const DisplayList& list, const std::string& pdf_name,
                          const LatexWidth& width);

/// Writes latex_overlay() to `path` atomically. Throws OutputError.
void write_latex_overlay(const std::string& path, const DisplayList& list,
                         const std::string& pdf_name, const LatexWidth& width);

}  // namespace rotviz

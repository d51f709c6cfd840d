#pragma once
// The text of a display list as a LaTeX picture over its text-less PDF, in the convention
// Inkscape made common (fig.pdf + fig.pdf_tex, included with \input{fig.pdf_tex}; \svgwidth
// sets the width): labels become math in the document's fonts, the rest text.
#include "vector/display_list.hpp"

#include <string>

namespace rotviz {

/// Label markup as LaTeX math: x' → $x'$, R_0 → $R_0$, ^{A}R_{B} → ${}^{A}R_{B}$, Greek letters
/// → their commands (φ → \varphi, θ → \theta, ...), ° → ^\circ.
std::string latex_math(const std::string& markup);

/// Text outside math mode with TeX's special characters escaped.
std::string latex_text(const std::string& text);

/// The .pdf_tex file over `pdf_name` (the PDF's file name, as \includegraphics finds it).
std::string latex_overlay(const DisplayList& list, const std::string& pdf_name, double dpi);

/// Writes latex_overlay() to `path` atomically. Throws OutputError.
void write_latex_overlay(const std::string& path, const DisplayList& list,
                         const std::string& pdf_name, double dpi);

}  // namespace rotviz

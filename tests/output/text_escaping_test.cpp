// The escaping functions of issue 31, items 8-10: terminal text (scene::printable_text), XML
// (markup_escape) and LaTeX (latex_text, latex_math), each against every character class it
// must handle.
#include "output/latex_overlay.hpp"
#include "output/markup_text.hpp"
#include "scene/user_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rotviz {
namespace {

// Every code point of [lo, hi] as UTF-8 (no surrogates).
std::string utf8(unsigned cp) {
  std::string s;
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xC0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (cp >> 18));
    s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return s;
}

TEST(PrintableText, EscapesC0C1DelAndBidiControls) {
  EXPECT_EQ(scene::printable_text("a\x1b]0;t\x07"
                                  "b"),
            "a\\x1b]0;t\\x07b");
  EXPECT_EQ(scene::printable_text("\x7f\r\n"), "\\x7f\\x0d\\x0a");
  for (unsigned cp = 0x80; cp <= 0x9F; ++cp) {
    char want[8];
    std::snprintf(want, sizeof want, "\\u%04x", cp);
    EXPECT_EQ(scene::printable_text(utf8(cp)), want) << cp;
  }
  for (unsigned cp : {0x2028u, 0x2029u, 0x202Au, 0x202Eu, 0x2066u, 0x2069u}) {
    EXPECT_EQ(scene::printable_text(utf8(cp)).substr(0, 2), "\\u") << cp;
  }
  // Kept: printable text beyond ASCII; and the result is idempotent.
  EXPECT_EQ(scene::printable_text("θ = 90° é \u00a0"), "θ = 90° é \u00a0");
  const std::string once = scene::printable_text("x\xc2\x9b\x1b[2K\xff");
  EXPECT_EQ(scene::printable_text(once), once);
}

// XML 1.0's Char production: #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] |
// [#x10000-#x10FFFF]; and rotviz drops the discouraged controls and non-characters too.
TEST(MarkupEscape, EmitsOnlyWhatXmlAllows) {
  EXPECT_EQ(markup_escape("a\xef\xbf\xbe"
                          "b\xef\xbf\xbf"
                          "c"),
            "a\xef\xbf\xbd"
            "b\xef\xbf\xbd"
            "c");
  EXPECT_EQ(markup_escape(utf8(0xFDD0) + utf8(0x1FFFE) + utf8(0x10FFFF)),
            "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(markup_escape("x\x7f\x01" + utf8(0x85) + utf8(0x9F) + "y"), "xy");
  EXPECT_EQ(markup_escape("<&>\"'\t\n"), "&lt;&amp;&gt;&quot;&#39;\t\n");
  for (unsigned cp = 0; cp < 0x30000; ++cp) {
    if (cp >= 0xD800 && cp < 0xE000) continue;
    const std::string out = markup_escape(utf8(cp));
    for (std::size_t i = 0; i < out.size();) {
      const std::size_t n = scene::utf8_char_length(out, i);
      ASSERT_GT(n, 0u);
      const unsigned c = scene::utf8_code_point(out, i, n);
      const bool allowed = c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
                           (c >= 0xE000 && c <= 0xFFFD) || c >= 0x10000;
      EXPECT_TRUE(allowed) << "U+" << std::hex << cp << " gave U+" << c;
      i += n;
    }
  }
}

// Every character becomes printable ASCII that is no line break, or a command: no control,
// no raw byte beyond ASCII, no blank line (issue 31, item 10; the CLI test compiles them).
TEST(LatexOverlay, EveryCharacterIsMappedToPrintableAscii) {
  for (unsigned cp = 0; cp < 0x800; ++cp) {
    for (const std::string& out : {latex_text(utf8(cp)), latex_math(utf8(cp))}) {
      for (char c : out) {
        EXPECT_TRUE(c >= 0x20 && c < 0x7F) << "U+" << std::hex << cp << ": " << out;
      }
    }
  }
  EXPECT_EQ(latex_text("a\n\nb"), "a  b");
  EXPECT_EQ(latex_text("x\x7f\x01y"), "xy");
  EXPECT_EQ(latex_math("\\^"), "$\\mbox{\\textasciicircum}$");  // not \^, which math refuses
  EXPECT_EQ(latex_math("a\n\nb"), "$a\\ b$");  // one space of math between two symbols
  EXPECT_EQ(latex_text("~<"), "\\textasciitilde{}\\textless{}");
}

// Issue 30, item 4: every character of the presets' text has a LaTeX spelling; TeX's specials
// stay escaped, so \input and \write18 in a label are text.
TEST(LatexOverlay, EveryCharacterOfThePresetsIsMapped) {
  // The characters beyond ASCII in assets/scenes/*.json (titles, captions, labels, readouts).
  const std::string preset_chars = "φθ°ψ′−ω″₂₁₃πσγβαᴬ±–Δ\u0302‴ᶜᵀᴮû³²λ—·≤…×";
  for (std::size_t i = 0; i < preset_chars.size();) {
    const std::size_t n = scene::utf8_char_length(preset_chars, i);
    const std::string c = "x" + preset_chars.substr(i, n);
    EXPECT_EQ(latex_text(c).find('?'), std::string::npos) << c << ": " << latex_text(c);
    EXPECT_EQ(latex_math(c).find('?'), std::string::npos) << c << ": " << latex_math(c);
    i += n;
  }
  EXPECT_EQ(latex_text("|<>~^"),
            "\\textbar{}\\textless{}\\textgreater{}\\textasciitilde{}\\textasciicircum{}");
  EXPECT_EQ(latex_math("|q| < 1"), "$\\vert q\\vert<1$");
  EXPECT_EQ(latex_text("% & _ # $ \\ { }"), "\\% \\& \\_ \\# \\$ \\textbackslash{} \\{ \\}");
  EXPECT_EQ(latex_text("\\input{x}\\write18"),
            "\\textbackslash{}input\\{x\\}\\textbackslash{}write18");
  EXPECT_EQ(latex_math("\\\\input\\{x\\}"), "$\\backslash\\mathrm{input}\\{x\\}$");
  EXPECT_EQ(latex_text("Tait–Bryan … —"), "Tait--Bryan \\dots{} ---");
  EXPECT_EQ(latex_text("é"), "\\'{e}");
}

TEST(LatexOverlay, ScriptCharactersBecomeScriptsOfTheirNucleus) {
  EXPECT_EQ(latex_math("uuᵀ"), "$uu^{T}$");
  EXPECT_EQ(latex_math("R₁R₂"), "$R_{1}R_{2}$");
  EXPECT_EQ(latex_math("ᴬR_D = ᴬR_B ᴮR_C"), "${}^{A}R_{D}={}^{A}R_{B}\\ {}^{B}R_{C}$");
  // A nucleus takes one superscript: a second one starts an empty nucleus of its own.
  EXPECT_EQ(latex_math("x²ᵀ"), "$x^{2}{}^{T}$");
  EXPECT_EQ(latex_math("x_1₂"), "$x_{1}{}_{2}$");
  EXPECT_EQ(latex_math("x^2′"), "$x^{2}{}'$");
  EXPECT_EQ(latex_math("x′²"), "$x'^{2}$");  // LaTeX joins a prime and the ^ after it
  EXPECT_EQ(latex_math("90°"), "$90^{\\circ}$");
  EXPECT_EQ(latex_math("ω̂ t"), "$\\hat{\\omega}\\ t$");
  EXPECT_EQ(latex_text("exp(ω̂ t)"), "exp(\\ensuremath{\\hat{\\omega}} t)");
  EXPECT_EQ(latex_text("uuᵀ a′₁"),
            "uu\\textsuperscript{T} a\\ensuremath{^{\\prime}}\\textsubscript{1}");
  // Function names upright, spaced by TeX; a space between two symbols stays one.
  EXPECT_EQ(latex_math("p cos φ"), "$p\\cos\\varphi$");
  EXPECT_EQ(latex_math("û p sin φ"), "$\\hat{u}\\ p\\sin\\varphi$");
  EXPECT_EQ(latex_math("Rot(z, θ)"), "$\\mathrm{Rot}(z,\\theta)$");
  EXPECT_EQ(latex_math("cosine"), "$\\mathrm{cosine}$");             // a name only as a whole word
  EXPECT_EQ(latex_math("pitch φ"), "$\\mathrm{pitch}\\ \\varphi$");  // a word upright
  EXPECT_EQ(latex_math("uu Rp x1"), "$uu\\ Rp\\ x1$");               // short runs are symbols
}

TEST(LatexWidth, ParsesTexLengthsAndRefusesTheRest) {
  EXPECT_NEAR(latex_width("12cm", "--w").points, 12 * 72.27 / 2.54, 1e-9);
  EXPECT_EQ(latex_width("12cm", "--w").tex, "12cm");
  EXPECT_NEAR(latex_width("0.5\\linewidth", "--w").points, 0.5 * kLatexLinewidthPoints, 1e-9);
  EXPECT_EQ(latex_width("\\linewidth", "--w").tex, "\\linewidth");
  EXPECT_EQ(latex_width(".5in", "--w").tex, "0.5in");
  EXPECT_NEAR(latex_width("72bp", "--w").points, 72.27, 1e-9);
  for (const char* bad : {"12", "cm", "12 cm", "-1cm", "0cm", "1e3pt", "1..2cm", "12em", ""}) {
    EXPECT_THROW(latex_width(bad, "--w"), std::invalid_argument) << bad;
  }
  EXPECT_THROW(latex_type_scale(1280, 720, 10, "--w"), std::invalid_argument);  // 10 pt wide
  EXPECT_GT(latex_type_scale(1280, 720, 345, "--w"), 1.0);  // text larger than the PNG's
}

DisplayList page_of(int width, int height) {
  DisplayList list;
  list.width = width;
  list.height = height;
  return list;
}

PlacedLabel label_of(const std::string& markup, const Box& box, double baseline) {
  PlacedLabel l;
  l.markup = markup;
  l.box = box;
  l.baseline = baseline;
  l.font_pixels = 30;
  return l;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

// A label's lines are set one under the other, a font size apart, at the layout's baselines;
// a blank line is skipped, never a paragraph break.
TEST(LatexOverlay, LabelLinesAreSetApart) {
  DisplayList list = page_of(1000, 500);
  list.text.labels.push_back(label_of("line1\nline2", {{100, 100}, {80, 60}}, 120));
  list.text.labels.push_back(label_of("a\n\nb", {{500, 100}, {40, 90}}, 120));
  const std::string tex = latex_overlay(list, "f.pdf", latex_width("12cm", "--w"));
  EXPECT_EQ(tex.find("\n\n"), std::string::npos);
  EXPECT_EQ(count(tex, "\\put("), 5u) << tex;  // the PDF and four lines
  // y from the bottom in units of the width: (500 − baseline − k · 30) / 1000.
  EXPECT_NE(tex.find("\\put(0.10000,0.38000)"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\put(0.10000,0.35000)"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\put(0.50000,0.38000)"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\put(0.50000,0.32000)"), std::string::npos) << tex;
  EXPECT_NE(tex.find("$\\mathrm{line1}$"), std::string::npos);
  EXPECT_NE(tex.find("$\\mathrm{line2}$"), std::string::npos);
}

// The white box behind a label only where the label's box meets the figure's ink.
TEST(LatexOverlay, HaloWhereALabelCrossesInk) {
  DisplayList list = page_of(1000, 500);
  list.text.labels.push_back(label_of("x", {{100, 100}, {40, 40}}, 130));
  EXPECT_EQ(latex_overlay(list, "f.pdf", latex_width("12cm", "--w")).find("\\colorbox{white}"),
            std::string::npos);
  Stroke s;
  s.points = {{0, 120}, {1000, 120}};
  s.width = 2;
  list.items.push_back({s});
  EXPECT_NE(latex_overlay(list, "f.pdf", latex_width("12cm", "--w")).find("\\colorbox{white}"),
            std::string::npos);
}

TextPiece piece_of(TextKind kind, FontRole role, const Eigen::Vector2d& at,
                   const std::string& text) {
  TextPiece t;
  t.kind = kind;
  t.role = role;
  t.font_pixels = 20;
  t.ascent = 16;
  t.top_left = at;
  t.text = text;
  return t;
}

// Title and caption centred on the figure (whatever the document's font makes of their
// width); the readout and the table one tabular each, the readout keeping its runs of spaces,
// the table centred in its panel.
TEST(LatexOverlay, CentredTitleAndTabularBlocks) {
  DisplayList list = page_of(1000, 500);
  list.text.pieces.push_back(piece_of(TextKind::title, FontRole::title, {420, 10}, "Title"));
  list.text.pieces.push_back(piece_of(TextKind::caption, FontRole::caption, {300, 470}, "Cap"));
  list.text.panels.push_back({{{10, 40}, {200, 80}}, 4, 1, {}, {}});
  list.text.pieces.push_back(piece_of(TextKind::readout, FontRole::mono, {20, 50}, "a  b"));
  list.text.pieces.push_back(piece_of(TextKind::readout, FontRole::mono, {20, 75}, "c"));
  list.text.panels.push_back({{{300, 300}, {400, 100}}, 4, 1, {}, {}});
  list.text.pieces.push_back(piece_of(TextKind::table_header, FontRole::title, {310, 310}, "h1"));
  list.text.pieces.push_back(piece_of(TextKind::table_header, FontRole::title, {500, 310}, "h2"));
  list.text.pieces.push_back(piece_of(TextKind::table_cell, FontRole::caption, {310, 338}, "c1"));
  list.text.pieces.push_back(piece_of(TextKind::table_cell, FontRole::caption, {500, 338}, "c2"));
  const std::string tex = latex_overlay(list, "f.pdf", latex_width("12cm", "--w"));
  EXPECT_NE(tex.find("\\put(0.50000,0.47400){\\makebox(0,0)[b]"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\put(0.50000,0.01400){\\makebox(0,0)[b]"), std::string::npos) << tex;
  EXPECT_EQ(count(tex, "\\begin{tabular}[t]{@{}l@{}}"), 1u) << tex;  // the readout
  // The table, its columns 1.5 em of the PNG's font apart.
  EXPECT_EQ(count(tex, "\\begin{tabular}[t]{@{}l@{\\hspace{0.03000\\unitlength}}l@{}}"), 1u) << tex;
  EXPECT_NE(tex.find("a\\ \\ b"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\put(0.50000,0.17400){\\makebox(0,0)[b]"), std::string::npos) << tex;
  EXPECT_EQ(count(tex, "\\put("), 5u) << tex;  // the PDF, title, caption, readout, table
  // Scaled text: every size is a fraction of \unitlength, and \svgwidth scales the picture.
  EXPECT_NE(tex.find("\\resizebox{\\rotvizwidth}{!}"), std::string::npos);
}

TEST(LatexOverlay, TextFitsOnlyInsideThePageAndApart) {
  FigureText text;
  text.panels.push_back({{{10, 10}, {100, 50}}, 4, 1, {}, {}});
  text.panels.push_back({{{10, 70}, {100, 50}}, 4, 1, {}, {}});
  EXPECT_TRUE(latex_text_fits(text, 200, 200));
  EXPECT_FALSE(latex_text_fits(text, 200, 100));  // the second panel leaves the page
  text.panels[1].box.min.y() = 40;
  EXPECT_FALSE(latex_text_fits(text, 200, 200));  // the panels overlap
  text.panels.pop_back();
  text.pieces.push_back(piece_of(TextKind::title, FontRole::title, {-5, 0}, "too wide"));
  EXPECT_FALSE(latex_text_fits(text, 200, 200));
}

}  // namespace
}  // namespace rotviz

#include "output/latex_overlay.hpp"

#include "output/atomic_file.hpp"
#include "output/output_error.hpp"
#include "render/text_markup.hpp"
#include "scene/user_text.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <map>

namespace rotviz {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5f", v);
  return buf;
}

// UTF-8 characters of label text that math mode spells as commands.
const std::map<std::string, std::string>& math_symbols() {
  static const std::map<std::string, std::string> symbols = {
      {"α", "\\alpha"},      {"β", "\\beta"},  {"γ", "\\gamma"},   {"δ", "\\delta"},
      {"ε", "\\varepsilon"}, {"ζ", "\\zeta"},  {"η", "\\eta"},     {"θ", "\\theta"},
      {"ι", "\\iota"},       {"κ", "\\kappa"}, {"λ", "\\lambda"},  {"μ", "\\mu"},
      {"ν", "\\nu"},         {"ξ", "\\xi"},    {"π", "\\pi"},      {"ρ", "\\rho"},
      {"σ", "\\sigma"},      {"τ", "\\tau"},   {"υ", "\\upsilon"}, {"φ", "\\varphi"},
      {"ϕ", "\\phi"},        {"χ", "\\chi"},   {"ψ", "\\psi"},     {"ω", "\\omega"},
      {"Γ", "\\Gamma"},      {"Δ", "\\Delta"}, {"Θ", "\\Theta"},   {"Λ", "\\Lambda"},
      {"Π", "\\Pi"},         {"Σ", "\\Sigma"}, {"Φ", "\\Phi"},     {"Ψ", "\\Psi"},
      {"Ω", "\\Omega"},      {"°", "^\\circ"}, {"±", "\\pm"},      {"×", "\\times"},
      {"·", "\\cdot"},       {"−", "-"},       {"′", "'"},         {"→", "\\to"},
      {"″", "''"},           {"‴", "'''"},     {"²", "^2"},        {"³", "^3"},
      {"¹", "^1"},           {"û", "\\hat u"}, {"\u0302", ""},     {"∞", "\\infty"},
      {"∈", "\\in"},         {"≤", "\\le"},    {"≥", "\\ge"},      {"≈", "\\approx"},
  };
  return symbols;
}

// Every character the writer emits is mapped here (issue 31): what pdflatex reads must
// compile in any document that loads graphicx and color, whatever the scene's text holds.
// ASCII letters, digits and the punctuation that means itself in both modes pass; TeX's
// specials become commands; whitespace controls (newline, carriage return, tab, form feed: a
// blank line would end the paragraph inside \makebox) become a space; every other control
// character (C0, DEL: TeX's "invalid character") is dropped; beyond ASCII, a math symbol
// becomes its command, an ill-formed byte or any other character "?" (pdflatex cannot set it
// without the document's own packages).
bool plain_ascii(unsigned char c) {
  return std::isalnum(c) || (c != 0 && std::strchr(" !\"'()*+,-./:;=?@[]`", c) != nullptr);
}

bool whitespace_control(unsigned char c) {
  return c == '\n' || c == '\r' || c == '\t' || c == '\f';
}

// The character at text[i], its length (1 for an ill-formed byte), and whether it is valid UTF-8.
std::size_t char_length(const std::string& text, std::size_t i) {
  return std::max<std::size_t>(1, scene::utf8_char_length(text, i));
}

std::string math_of(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = char_length(text, i);
    const std::string c = text.substr(i, n);
    const auto b = static_cast<unsigned char>(text[i]);
    i += n;
    const auto it = math_symbols().find(c);
    if (it != math_symbols().end()) {
      out += it->second;
      if (it->second[0] == '\\' && i < text.size() &&
          std::isalpha(static_cast<unsigned char>(text[i])))
        out += ' ';
    } else if (n > 1 || b >= 0x80) {
      out += "?";
    } else if (b == ' ' || whitespace_control(b)) {
      out += "\\ ";
    } else if (plain_ascii(b) || b == '<' || b == '>' || b == '|') {
      out += c;
    } else if (c == "{" || c == "}" || c == "_" || c == "%" || c == "#" || c == "&" || c == "$") {
      out += "\\" + c;
    } else if (c == "\\") {
      out += "\\backslash ";
    } else if (c == "^") {  // the markup's \^: a caret, not a superscript (\^ is text-only)
      out += "\\mbox{\\textasciicircum}";
    } else if (c == "~") {
      out += "\\mbox{\\textasciitilde}";
    }  // else a control character: dropped
  }
  return out;
}
}  // namespace

std::string latex_math(const std::string& markup) {
  std::string out = "$";
  bool first = true;
  for (const TextRun& run : parse_markup(markup)) {
    switch (run.script) {
      case Script::normal:
        out += math_of(run.text);
        break;
      case Script::sub:
        out += (first ? "{}_{" : "_{") + math_of(run.text) + "}";
        break;
      case Script::super:
        out += (first ? "{}^{" : "^{") + math_of(run.text) + "}";
        break;
      case Script::prime:
        out += math_of(run.text);
        break;
    }
    first = false;
  }
  return out + "$";
}

std::string latex_text(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = char_length(text, i);
    if (n > 1 || c >= 0x80) {  // beyond ASCII: a math symbol, or a character pdflatex cannot set
      const auto it = math_symbols().find(text.substr(i, n));
      out += it != math_symbols().end() ? "\\ensuremath{" + it->second + "}" : "?";
      i += n;
      continue;
    }
    ++i;
    if (plain_ascii(c)) {
      out += static_cast<char>(c);
    } else if (whitespace_control(c)) {
      out += ' ';
    } else if (c == '\\') {
      out += "\\textbackslash{}";
    } else if (c != 0 && std::strchr("{}_%#&$", c) != nullptr) {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '^') {
      out += "\\^{}";
    } else if (c == '~') {
      out += "\\~{}";
    } else if (c == '<' || c == '>' || c == '|') {  // OT1 text fonts have other glyphs there
      out += "\\ensuremath{";
      out += static_cast<char>(c);
      out += '}';
    }  // else a control character: dropped
  }
  return out;
}

std::string latex_overlay(const DisplayList& list, const std::string& pdf_name, double dpi) {
  const double w = list.width, h = list.height;
  auto color = [](const scene::Color& c) {
    return "\\color[rgb]{" + num(c.r) + "," + num(c.g) + "," + num(c.b) + "}";
  };
  // Positions in units of the figure's width from its bottom-left corner, as Inkscape writes.
  auto put = [&](const Eigen::Vector2d& at, const char* align, const std::string& body) {
    return "    \\put(" + num(at.x() / w) + "," + num((h - at.y()) / w) + "){" + "\\makebox(0,0)[" +
           align + "]{\\smash{" + body + "}}}%\n";
  };
  std::string out =
      "%% Created by rotviz: \\input this file; set \\svgwidth for another width.\n"
      "\\begingroup%\n"
      "  \\makeatletter%\n"
      "  \\providecommand\\color[2][]{\\errmessage{(rotviz) Color is used for the text in this "
      "figure, but the package 'color.sty' is not loaded}\\renewcommand\\color[2][]{}}%\n"
      "  \\ifx\\svgwidth\\undefined%\n"
      "    \\setlength{\\unitlength}{" +
      num(w * 72.0 / dpi) +
      "bp}%\n"
      "  \\else%\n"
      "    \\setlength{\\unitlength}{\\svgwidth}%\n"
      "  \\fi%\n"
      "  \\global\\let\\svgwidth\\undefined%\n"
      "  \\makeatother%\n"
      "  \\begin{picture}(1," +
      num(h / w) +
      ")%\n"
      "    \\put(0,0){\\includegraphics[width=\\unitlength,page=1]{" +
      pdf_name + "}}%\n";
  for (const TextPiece& t : list.text.pieces) {
    if (t.kind == TextKind::label) continue;  // set whole below
    const Eigen::Vector2d baseline(t.top_left.x(), t.top_left.y() + t.ascent);
    std::string body = latex_text(t.text);
    if (t.role == FontRole::mono || t.role == FontRole::mono_bold) body = "\\texttt{" + body + "}";
    if (t.role == FontRole::title || t.kind == TextKind::warning ||
        t.kind == TextKind::table_header) {
      body = "\\textbf{" + body + "}";
    }
    out += put(baseline, "lb", color(t.color) + body);
  }
  for (const PlacedLabel& l : list.text.labels) {
    out += put({l.box.min.x(), l.baseline}, "lb", color(l.color) + latex_math(l.markup));
  }
  return out + "  \\end{picture}%\n\\endgroup%\n";
}

void write_latex_overlay(const std::string& path, const DisplayList& list,
                         const std::string& pdf_name, double dpi) {
  // The PDF's name goes into \includegraphics verbatim: only characters every TeX reads as
  // themselves there.
  const bool plain = !pdf_name.empty() && std::all_of(pdf_name.begin(), pdf_name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
           c == '+';
  });
  if (!plain) {
    throw OutputError("cannot write '" + path + "': the PDF's name '" + pdf_name +
                      "' would not survive \\includegraphics; for --latex, name the PDF with "
                      "letters, digits and - _ . + only");
  }
  const std::string tex = latex_overlay(list, pdf_name, dpi);
  write_atomically(path, [&](std::FILE* f) { std::fwrite(tex.data(), 1, tex.size(), f); });
}

}  // namespace rotviz

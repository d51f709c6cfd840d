#include "output/latex_overlay.hpp"

#include "output/atomic_file.hpp"
#include "render/text_markup.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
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

std::size_t utf8_length(unsigned char c) {
  return c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
}

std::string math_of(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n =
        std::min(utf8_length(static_cast<unsigned char>(text[i])), text.size() - i);
    const std::string c = text.substr(i, n);
    i += n;
    const auto it = math_symbols().find(c);
    if (it != math_symbols().end()) {
      out += it->second;
      if (it->second[0] == '\\' && i < text.size() &&
          std::isalpha(static_cast<unsigned char>(text[i])))
        out += ' ';
    } else if (c == "{" || c == "}" || c == "_" || c == "^" || c == "%" || c == "#" || c == "&" ||
               c == "$") {
      out += "\\" + c;
    } else if (c == "\\") {
      out += "\\backslash ";
    } else if (c == " ") {
      out += "\\ ";
    } else if (n > 1) {
      out += "?";  // a character pdflatex cannot set without the document's own packages
    } else {
      out += c;
    }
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
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = std::min(utf8_length(c), text.size() - i);
    if (n > 1) {  // beyond ASCII: a math symbol, or a character pdflatex cannot set
      const auto it = math_symbols().find(text.substr(i, n));
      out += it != math_symbols().end() ? "\\ensuremath{" + it->second + "}" : "?";
      i += n;
      continue;
    }
    ++i;
    switch (c) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '{':
      case '}':
      case '_':
      case '%':
      case '#':
      case '&':
      case '$':
        out += '\\';
        out += static_cast<char>(c);
        break;
      case '^':
        out += "\\^{}";
        break;
      case '~':
        out += "\\~{}";
        break;
      default:
        out += static_cast<char>(c);
    }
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
  const std::string tex = latex_overlay(list, pdf_name, dpi);
  write_atomically(path, [&](std::FILE* f) { std::fwrite(tex.data(), 1, tex.size(), f); });
}

}  // namespace rotviz

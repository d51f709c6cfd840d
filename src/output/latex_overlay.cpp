#include "output/latex_overlay.hpp"

#include "output/atomic_file.hpp"
#include "output/font_face.hpp"
#include "output/output_error.hpp"
#include "output/text_lines.hpp"
#include "render/font_atlas.hpp"
#include "render/label_layout.hpp"
#include "render/text_markup.hpp"
#include "scene/user_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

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
      {"α", "\\alpha"},   {"β", "\\beta"},       {"γ", "\\gamma"},
      {"δ", "\\delta"},   {"ε", "\\varepsilon"}, {"ζ", "\\zeta"},
      {"η", "\\eta"},     {"θ", "\\theta"},      {"ι", "\\iota"},
      {"κ", "\\kappa"},   {"λ", "\\lambda"},     {"μ", "\\mu"},
      {"ν", "\\nu"},      {"ξ", "\\xi"},         {"π", "\\pi"},
      {"ρ", "\\rho"},     {"σ", "\\sigma"},      {"τ", "\\tau"},
      {"υ", "\\upsilon"}, {"φ", "\\varphi"},     {"ϕ", "\\phi"},
      {"χ", "\\chi"},     {"ψ", "\\psi"},        {"ω", "\\omega"},
      {"Γ", "\\Gamma"},   {"Δ", "\\Delta"},      {"Θ", "\\Theta"},
      {"Λ", "\\Lambda"},  {"Π", "\\Pi"},         {"Σ", "\\Sigma"},
      {"Φ", "\\Phi"},     {"Ψ", "\\Psi"},        {"Ω", "\\Omega"},
      {"±", "\\pm"},      {"×", "\\times"},      {"·", "\\cdot"},
      {"−", "-"},         {"→", "\\to"},         {"û", "\\hat{u}"},
      {"∞", "\\infty"},   {"∈", "\\in"},         {"≤", "\\le"},
      {"≥", "\\ge"},      {"≈", "\\approx"},     {"≠", "\\ne"},
      {"∘", "\\circ"},    {"⊤", "\\top"},        {"∥", "\\parallel"},
      {"∂", "\\partial"}, {"∇", "\\nabla"},      {"√", "\\surd"},
      {"∑", "\\sum"},     {"∫", "\\int"},        {"⊗", "\\otimes"},
      {"⟨", "\\langle"},  {"⟩", "\\rangle"},     {"←", "\\leftarrow"},
      {"↦", "\\mapsto"},  {"≡", "\\equiv"},      {"∼", "\\sim"},
  };
  return symbols;
}

// Super- and subscript characters (Unicode's modifier letters and the superscripts and
// subscripts block): the script ('^' or '_') and the ASCII character raised or lowered.
struct ScriptChar {
  char script;
  char base;
};
const std::map<std::string, ScriptChar>& script_chars() {
  static const std::map<std::string, ScriptChar> chars = {
      {"⁰", {'^', '0'}}, {"¹", {'^', '1'}}, {"²", {'^', '2'}}, {"³", {'^', '3'}}, {"⁴", {'^', '4'}},
      {"⁵", {'^', '5'}}, {"⁶", {'^', '6'}}, {"⁷", {'^', '7'}}, {"⁸", {'^', '8'}}, {"⁹", {'^', '9'}},
      {"⁺", {'^', '+'}}, {"⁻", {'^', '-'}}, {"⁼", {'^', '='}}, {"⁽", {'^', '('}}, {"⁾", {'^', ')'}},
      {"ⁱ", {'^', 'i'}}, {"ⁿ", {'^', 'n'}}, {"ᵃ", {'^', 'a'}}, {"ᵇ", {'^', 'b'}}, {"ᶜ", {'^', 'c'}},
      {"ᵈ", {'^', 'd'}}, {"ᵉ", {'^', 'e'}}, {"ᶠ", {'^', 'f'}}, {"ᵍ", {'^', 'g'}}, {"ʰ", {'^', 'h'}},
      {"ʲ", {'^', 'j'}}, {"ᵏ", {'^', 'k'}}, {"ˡ", {'^', 'l'}}, {"ᵐ", {'^', 'm'}}, {"ᵒ", {'^', 'o'}},
      {"ᵖ", {'^', 'p'}}, {"ʳ", {'^', 'r'}}, {"ˢ", {'^', 's'}}, {"ᵗ", {'^', 't'}}, {"ᵘ", {'^', 'u'}},
      {"ᵛ", {'^', 'v'}}, {"ʷ", {'^', 'w'}}, {"ˣ", {'^', 'x'}}, {"ʸ", {'^', 'y'}}, {"ᶻ", {'^', 'z'}},
      {"ᴬ", {'^', 'A'}}, {"ᴮ", {'^', 'B'}}, {"ᴰ", {'^', 'D'}}, {"ᴱ", {'^', 'E'}}, {"ᴳ", {'^', 'G'}},
      {"ᴴ", {'^', 'H'}}, {"ᴵ", {'^', 'I'}}, {"ᴶ", {'^', 'J'}}, {"ᴷ", {'^', 'K'}}, {"ᴸ", {'^', 'L'}},
      {"ᴹ", {'^', 'M'}}, {"ᴺ", {'^', 'N'}}, {"ᴼ", {'^', 'O'}}, {"ᴾ", {'^', 'P'}}, {"ᴿ", {'^', 'R'}},
      {"ᵀ", {'^', 'T'}}, {"ᵁ", {'^', 'U'}}, {"ⱽ", {'^', 'V'}}, {"ᵂ", {'^', 'W'}}, {"₀", {'_', '0'}},
      {"₁", {'_', '1'}}, {"₂", {'_', '2'}}, {"₃", {'_', '3'}}, {"₄", {'_', '4'}}, {"₅", {'_', '5'}},
      {"₆", {'_', '6'}}, {"₇", {'_', '7'}}, {"₈", {'_', '8'}}, {"₉", {'_', '9'}}, {"₊", {'_', '+'}},
      {"₋", {'_', '-'}}, {"₌", {'_', '='}}, {"₍", {'_', '('}}, {"₎", {'_', ')'}}, {"ₐ", {'_', 'a'}},
      {"ₑ", {'_', 'e'}}, {"ₒ", {'_', 'o'}}, {"ₓ", {'_', 'x'}}, {"ₕ", {'_', 'h'}}, {"ₖ", {'_', 'k'}},
      {"ₗ", {'_', 'l'}}, {"ₘ", {'_', 'm'}}, {"ₙ", {'_', 'n'}}, {"ₚ", {'_', 'p'}}, {"ₛ", {'_', 's'}},
      {"ₜ", {'_', 't'}}, {"ᵢ", {'_', 'i'}}, {"ⱼ", {'_', 'j'}}, {"ᵣ", {'_', 'r'}}, {"ᵤ", {'_', 'u'}},
      {"ᵥ", {'_', 'v'}},
  };
  return chars;
}

// Characters beyond ASCII that text mode spells with the commands of every LaTeX (the kernel's
// OT1 and its accents; no package): dashes, quotes, the ellipsis, Latin-1's letters.
const std::map<std::string, std::string>& text_symbols() {
  static const std::map<std::string, std::string> symbols = {
      {"–", "--"},
      {"—", "---"},
      {"…", "\\dots{}"},
      {"‘", "`"},
      {"’", "'"},
      {"“", "``"},
      {"”", "''"},
      {"\u00a0", "~"},
      {"§", "\\S{}"},
      {"¶", "\\P{}"},
      {"©", "\\copyright{}"},
      {"ß", "\\ss{}"},
      {"æ", "\\ae{}"},
      {"Æ", "\\AE{}"},
      {"ø", "\\o{}"},
      {"Ø", "\\O{}"},
      {"å", "\\aa{}"},
      {"Å", "\\AA{}"},
      {"œ", "\\oe{}"},
      {"Œ", "\\OE{}"},
      {"ł", "\\l{}"},
      {"Ł", "\\L{}"},
      {"ı", "\\i{}"},
      {"¿", "?`"},
      {"¡", "!`"},
      {"°", "\\ensuremath{^\\circ}"},
      {"′", "\\ensuremath{^{\\prime}}"},
      {"″", "\\ensuremath{^{\\prime\\prime}}"},
      {"‴", "\\ensuremath{^{\\prime\\prime\\prime}}"},
  };
  return symbols;
}

// Accented Latin letters: (letter, TeX accent command) for U+00C0–U+017F that have one.
std::string accented(unsigned cp) {
  struct Accent {
    unsigned cp;
    char base;
    const char* accent;
  };
  static const Accent accents[] = {
      {0xC0, 'A', "`"},  {0xC1, 'A', "'"},  {0xC2, 'A', "^"},  {0xC3, 'A', "~"},  {0xC4, 'A', "\""},
      {0xC7, 'C', "c"},  {0xC8, 'E', "`"},  {0xC9, 'E', "'"},  {0xCA, 'E', "^"},  {0xCB, 'E', "\""},
      {0xCC, 'I', "`"},  {0xCD, 'I', "'"},  {0xCE, 'I', "^"},  {0xCF, 'I', "\""}, {0xD1, 'N', "~"},
      {0xD2, 'O', "`"},  {0xD3, 'O', "'"},  {0xD4, 'O', "^"},  {0xD5, 'O', "~"},  {0xD6, 'O', "\""},
      {0xD9, 'U', "`"},  {0xDA, 'U', "'"},  {0xDB, 'U', "^"},  {0xDC, 'U', "\""}, {0xDD, 'Y', "'"},
      {0xE0, 'a', "`"},  {0xE1, 'a', "'"},  {0xE2, 'a', "^"},  {0xE3, 'a', "~"},  {0xE4, 'a', "\""},
      {0xE7, 'c', "c"},  {0xE8, 'e', "`"},  {0xE9, 'e', "'"},  {0xEA, 'e', "^"},  {0xEB, 'e', "\""},
      {0xEC, 'i', "`"},  {0xED, 'i', "'"},  {0xEE, 'i', "^"},  {0xEF, 'i', "\""}, {0xF1, 'n', "~"},
      {0xF2, 'o', "`"},  {0xF3, 'o', "'"},  {0xF4, 'o', "^"},  {0xF5, 'o', "~"},  {0xF6, 'o', "\""},
      {0xF9, 'u', "`"},  {0xFA, 'u', "'"},  {0xFB, 'u', "^"},  {0xFC, 'u', "\""}, {0xFD, 'y', "'"},
      {0xFF, 'y', "\""}, {0x107, 'c', "'"}, {0x10C, 'C', "v"}, {0x10D, 'c', "v"}, {0x11B, 'e', "v"},
      {0x144, 'n', "'"}, {0x148, 'n', "v"}, {0x151, 'o', "H"}, {0x158, 'R', "v"}, {0x159, 'r', "v"},
      {0x15A, 'S', "'"}, {0x15B, 's', "'"}, {0x160, 'S', "v"}, {0x161, 's', "v"}, {0x171, 'u', "H"},
      {0x17A, 'z', "'"}, {0x17C, 'z', "."}, {0x17D, 'Z', "v"}, {0x17E, 'z', "v"},
  };
  for (const Accent& a : accents) {
    if (a.cp == cp) {
      const std::string base = a.base == 'i' && a.accent[0] != 'c' ? "\\i" : std::string(1, a.base);
      return std::string("\\") + a.accent + "{" + base + "}";
    }
  }
  return "";
}

const char* const kCircumflex = "\u0302";  // combining: a hat over the character before it

// Every character the writer emits is mapped here (issues 30 and 31): what pdflatex reads must
// compile in any document that loads graphicx and color, whatever the scene's text holds.
// ASCII letters, digits and the punctuation that means itself in both modes pass; TeX's
// specials become commands; whitespace controls (newline, carriage return, tab, form feed: a
// blank line would end the paragraph inside \makebox) become a space; every other control
// character (C0, DEL: TeX's "invalid character") is dropped; beyond ASCII, a math symbol, a
// script character or a text symbol becomes its command, an ill-formed byte or any other
// character "?" (pdflatex cannot set it without the document's own packages).
bool plain_ascii(unsigned char c) {
  return std::isalnum(c) || (c != 0 && std::strchr(" !\"'()*+,-./:;=?@[]`", c) != nullptr);
}

bool whitespace_control(unsigned char c) {
  return c == '\n' || c == '\r' || c == '\t' || c == '\f';
}

// The length of the character at text[i] (1 for an ill-formed byte).
std::size_t char_length(const std::string& text, std::size_t i) {
  return std::max<std::size_t>(1, scene::utf8_char_length(text, i));
}

unsigned code_point(const std::string& c) {
  const std::size_t n = scene::utf8_char_length(c, 0);
  return n == 0 ? 0xFFFD : scene::utf8_code_point(c, 0, n);
}

// Appends `s` to `out`, with a space between a control word ending `out` and a letter.
void append(std::string& out, const std::string& s) {
  if (!s.empty() && std::isalpha(static_cast<unsigned char>(s[0]))) {
    std::size_t i = out.size();
    while (i > 0 && std::isalpha(static_cast<unsigned char>(out[i - 1]))) --i;
    if (i < out.size() && i > 0 && out[i - 1] == '\\') out += ' ';
  }
  out += s;
}

// One character of text mode ("" when it has no spelling there).
std::string text_char(const std::string& c, bool mono) {
  const auto b = static_cast<unsigned char>(c[0]);
  if (c.size() == 1 && b < 0x80) {
    if (b == ' ') return mono ? "\\ " : " ";  // a monospaced line keeps its runs of spaces
    if (plain_ascii(b)) return c;
    if (whitespace_control(b)) return mono ? "\\ " : " ";
    if (b == '\\') return "\\textbackslash{}";
    if (b != 0 && std::strchr("{}_%#&$", b) != nullptr) return "\\" + c;
    if (b == '^') return "\\textasciicircum{}";
    if (b == '~') return "\\textasciitilde{}";
    if (b == '<') return "\\textless{}";
    if (b == '>') return "\\textgreater{}";
    if (b == '|') return "\\textbar{}";
    return "";  // a control character: dropped
  }
  if (const auto t = text_symbols().find(c); t != text_symbols().end()) return t->second;
  if (const auto s = script_chars().find(c); s != script_chars().end()) {
    const std::string base =
        s->second.base == '-' ? "\\ensuremath{-}" : std::string(1, s->second.base);
    return (s->second.script == '^' ? "\\textsuperscript{" : "\\textsubscript{") + base + "}";
  }
  if (const auto m = math_symbols().find(c); m != math_symbols().end()) {
    return "\\ensuremath{" + m->second + "}";
  }
  if (std::string a = accented(code_point(c)); !a.empty()) return a;
  return "?";
}

// Words that math sets upright, as functions: \cos φ, not the italic product c·o·s.
const std::map<std::string, std::string>& operator_names() {
  static const std::map<std::string, std::string> names = {
      {"sin", "\\sin"},         {"cos", "\\cos"},         {"tan", "\\tan"},
      {"exp", "\\exp"},         {"log", "\\log"},         {"ln", "\\ln"},
      {"det", "\\det"},         {"max", "\\max"},         {"min", "\\min"},
      {"arcsin", "\\arcsin"},   {"arccos", "\\arccos"},   {"arctan", "\\arctan"},
      {"Rot", "\\mathrm{Rot}"}, {"tr", "\\mathrm{tr}"},   {"atan2", "\\mathrm{atan2}"},
      {"Log", "\\mathrm{Log}"}, {"Exp", "\\mathrm{Exp}"}, {"slerp", "\\mathrm{slerp}"},
  };
  return names;
}

// Math mode, a character at a time, keeping TeX's rule that a nucleus takes one superscript
// and one subscript: x²ᵀ is x^{2}{}^{T}, not the error x^{2}^{T}; a prime is a superscript
// that a following ^ joins (LaTeX's \pr@m@s), so x′² is x'^{2}. A space of the text is a
// space of math ("\ ") between two ordinary symbols (u p) and none beside a relation, a
// binary operator, punctuation or a function name, which TeX spaces itself.
class MathWriter {
 public:
  /// A run of text: its words of operator_names() as those, other words upright, the rest
  /// character by character.
  void run(const std::string& text) {
    for (std::size_t i = 0; i < text.size();) {
      auto letter = [&](std::size_t k) {
        return k < text.size() && std::isalpha(static_cast<unsigned char>(text[k]));
      };
      if (letter(i) && (i == 0 || !letter(i - 1))) {
        std::size_t end = i;
        while (letter(end) || (end > i && end < text.size() &&
                               std::isdigit(static_cast<unsigned char>(text[end]))))
          ++end;
        if (const auto op = operator_names().find(text.substr(i, end - i));
            op != operator_names().end()) {
          atom(op->second, Kind::op);
          i = end;
          continue;
        }
        // A word of three letters or more is a word (pitch, yaw, roll): upright, as text.
        // Shorter runs are products of symbols (uu, Rp).
        if (end - i >= 3) {
          atom("\\mathrm{" + text.substr(i, end - i) + "}", Kind::ord);
          i = end;
          continue;
        }
      }
      const std::size_t n = char_length(text, i);
      character(text.substr(i, n));
      i += n;
    }
  }
  /// A script of markup (x_{...}, ^{...}): `body` is already math.
  void script(char kind, const std::string& body) {
    const bool taken = kind == '^' ? sup_ : sub_;
    if (atom_ == std::string::npos || (taken && !(kind == '^' && prime_))) atom("{}", Kind::ord);
    out_ += kind;
    out_ += "{" + body + "}";
    (kind == '^' ? sup_ : sub_) = true;
    prime_ = false;
  }
  const std::string& str() const { return out_; }

 private:
  enum class Kind { ord, op, other };  // other: a relation, binary operator or punctuation

  void character(const std::string& c) {
    const auto b = static_cast<unsigned char>(c[0]);
    if (c == kCircumflex) {  // over the last atom; nothing to put a hat on: dropped
      if (atom_ != std::string::npos && !sup_ && !sub_) {
        out_ = out_.substr(0, atom_) + "\\hat{" + out_.substr(atom_) + "}";
      }
      return;
    }
    if (c == "′" || c == "'") return prime("'");
    if (c == "″") return prime("''");
    if (c == "‴") return prime("'''");
    if (c == "°") return script('^', "\\circ");
    if (const auto s = script_chars().find(c); s != script_chars().end()) {
      return script(s->second.script, std::string(1, s->second.base));
    }
    if (const auto m = math_symbols().find(c); m != math_symbols().end()) {
      static const char* const others[] = {
          "-",        "\\pm", "\\times", "\\cdot", "\\to",   "\\in",     "\\le",        "\\ge",
          "\\approx", "\\ne", "\\equiv", "\\sim",  "\\circ", "\\otimes", "\\leftarrow", "\\mapsto"};
      const bool other = std::any_of(std::begin(others), std::end(others),
                                     [&](const char* o) { return m->second == o; });
      return atom(m->second, other ? Kind::other : Kind::ord);
    }
    if (c.size() == 1 && b < 0x80) {
      if (b == ' ' || whitespace_control(b)) return space();
      if (b != 0 && std::strchr("=+-<>,;:!?", b) != nullptr) return atom(c, Kind::other);
      if (plain_ascii(b)) return atom(c, Kind::ord);
      if (b == '|') return atom("\\vert", Kind::ord);
      if (b != 0 && std::strchr("{}_%#&$", b) != nullptr) return atom("\\" + c, Kind::ord);
      if (b == '\\') return atom("\\backslash", Kind::ord);
      if (b == '^') return atom("\\mbox{\\textasciicircum}", Kind::ord);  // the markup's \^
      if (b == '~') return atom("\\mbox{\\textasciitilde}", Kind::ord);
      return;  // a control character: dropped
    }
    const std::string t = text_char(c, false);
    atom(t == "?" ? t : "\\mbox{" + t + "}", Kind::ord);
  }
  void atom(const std::string& s, Kind kind) {
    if (space_ && last_ == Kind::ord && kind == Kind::ord) out_ += "\\ ";
    space_ = false;
    last_ = kind;
    atom_ = out_.size();
    append(out_, s);
    if (out_.size() > atom_ && out_[atom_] == ' ') ++atom_;
    sup_ = sub_ = prime_ = false;
  }
  void space() {
    space_ = true;
    atom_ = std::string::npos;
    sup_ = sub_ = prime_ = false;
  }
  void prime(const std::string& p) {
    if (atom_ == std::string::npos || (sup_ && !prime_)) atom("{}", Kind::ord);
    out_ += p;
    sup_ = prime_ = true;
  }

  std::string out_;
  std::size_t atom_ = std::string::npos;  // where the last nucleus begins (npos: none)
  bool sup_ = false, sub_ = false, prime_ = false;
  bool space_ = false;       // a space of the text since the last atom
  Kind last_ = Kind::other;  // of the last atom
};

std::string math_of(const std::string& text) {
  MathWriter m;
  m.run(text);
  return m.str();
}

std::string text_of(const std::string& text, bool mono) {
  std::string out;
  std::size_t last = std::string::npos;  // where the last character's spelling begins
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = char_length(text, i);
    const std::string c = text.substr(i, n);
    i += n;
    if (c == kCircumflex) {
      if (last != std::string::npos) {
        const std::string prev = out.substr(last);
        const std::string inner =
            prev.rfind("\\ensuremath{", 0) == 0 ? prev.substr(12, prev.size() - 13) : prev;
        out = out.substr(0, last) + "\\ensuremath{\\hat{" + inner + "}}";
      }
      continue;
    }
    const std::string t = text_char(c, mono);
    append(out, t);
    last = t.empty() || t == " " || t == "\\ " ? std::string::npos : out.size() - t.size();
  }
  return out;
}

// Winding number of `p` about the closed polygon `contour` (non-zero: inside).
int winding(const Polyline2& contour, const Eigen::Vector2d& p) {
  int w = 0;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const Eigen::Vector2d& a = contour[i];
    const Eigen::Vector2d& b = contour[(i + 1) % contour.size()];
    const double side = (b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y());
    if (a.y() <= p.y() && b.y() > p.y() && side > 0) ++w;
    if (a.y() > p.y() && b.y() <= p.y() && side < 0) --w;
  }
  return w;
}

// Whether any ink of the figure (a stroke, a fill, its outline) meets `box`: where a label
// needs its halo.
bool crosses_ink(const DisplayList& list, const Box& box) {
  auto line_meets = [&box](const Polyline2& points, double radius, bool closed) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::size_t j = i + 1 < points.size() ? i + 1 : (closed ? 0 : i);
      if (Capsule{points[i], points[j], radius}.overlaps(box)) return true;
    }
    return false;
  };
  const Eigen::Vector2d centre = box.min + 0.5 * box.size;
  for (const DisplayItem& item : list.items) {
    if (const auto* s = std::get_if<Stroke>(&item.shape)) {
      if (line_meets(s->points, 0.5 * s->width, false)) return true;
    } else if (const auto* f = std::get_if<Fill>(&item.shape)) {
      for (const Polyline2& c : f->contours) {
        if (line_meets(c, 0.5 * f->outline_width, true) || winding(c, centre) != 0) return true;
      }
    }
  }
  for (const TextPanel& p : list.text.panels) {
    if (p.box.overlaps(box)) return true;
  }
  return false;
}

}  // namespace

LatexWidth latex_width(const std::string& text, const std::string& option) {
  const std::string allowed = option + " '" + scene::printable_text(text) +
                              "': a width is a positive number and a unit, cm, mm, in, pt, bp "
                              "or \\linewidth (12cm, 0.5\\linewidth)";
  static const std::pair<const char*, double> units[] = {
      {"cm", 72.27 / 2.54}, {"mm", 72.27 / 25.4}, {"in", 72.27},
      {"pt", 1.0},          {"bp", 72.27 / 72.0}, {"\\linewidth", kLatexLinewidthPoints}};
  std::size_t digits = 0;
  while (digits < text.size() &&
         (std::isdigit(static_cast<unsigned char>(text[digits])) || text[digits] == '.')) {
    ++digits;
  }
  const std::string number = text.substr(0, digits), unit = text.substr(digits);
  if (number.empty() && unit == "\\linewidth") return {kLatexLinewidthPoints, unit};
  if (number.empty() || number == "." || std::count(number.begin(), number.end(), '.') > 1) {
    throw std::invalid_argument(allowed);
  }
  const double value = std::strtod(number.c_str(), nullptr);
  for (const auto& [name, points] : units) {
    if (unit == name && value > 0 && std::isfinite(value)) {
      return {value * points, (number.front() == '.' ? "0" : "") + number + name};
    }
  }
  throw std::invalid_argument(allowed);
}

double latex_type_scale(int width, int height, double points, const std::string& option) {
  // The caption's em in pixels at the PNG's type, and at the type the document wants: 9 pt when
  // one pixel of the figure is points / width pt.
  FontFaces faces;
  const double caption =
      font_pixels(FontRole::caption, height) * faces.em_per_height(FontRole::caption);
  const double scale = kLatexCaptionPoints * width / points / caption;
  constexpr double kLow = 0.25, kHigh = 8.0;
  if (!(scale >= kLow && scale <= kHigh)) {
    // The widths at which the scale reaches its bounds, in cm (1 in = 2.54 cm = 72.27 pt).
    const double cm_at_1 = kLatexCaptionPoints * width / caption * 2.54 / 72.27;
    char message[256];
    std::snprintf(message, sizeof message,
                  ": a %dx%d figure %.1fcm wide would need its type at %.2f times the PNG's "
                  "(%.2f to %.0f allowed); give a width from %.1fcm to %.1fcm, or another --size",
                  width, height, points * 2.54 / 72.27, scale, kLow, kHigh, cm_at_1 / kHigh,
                  cm_at_1 / kLow);
    throw std::invalid_argument(option + message);
  }
  return scale;
}

bool latex_text_fits(const FigureText& text, int width, int height) {
  const Box page{{0, 0}, {width, height}};
  std::vector<Box> boxes;  // the title's and caption's lines, the panels
  for (const TextPiece& t : text.pieces) {
    if (t.kind != TextKind::title && t.kind != TextKind::caption) continue;
    const double lines = static_cast<double>(text_lines(t.text).size());
    boxes.push_back({t.top_left, {width - 2 * t.top_left.x(), lines * t.font_pixels}});
  }
  for (const TextPanel& p : text.panels) boxes.push_back(p.box);
  for (const PlacedLabel& l : text.labels) boxes.push_back(l.box);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!boxes[i].inside(page)) return false;
    for (std::size_t j = 0; j < i; ++j) {
      if (boxes[i].overlaps(boxes[j])) return false;
    }
  }
  return true;
}

std::string latex_math(const std::string& markup) {
  MathWriter m;
  for (const TextRun& run : parse_markup(markup)) {
    if (run.script == Script::sub || run.script == Script::super) {
      m.script(run.script == Script::sub ? '_' : '^', math_of(run.text));
    } else {
      m.run(run.text);
    }
  }
  return "$" + m.str() + "$";
}

std::string latex_text(const std::string& text) {
  return text_of(text, false);
}

std::string latex_overlay(const DisplayList& list, const std::string& pdf_name,
                          const LatexWidth& width) {
  const double w = list.width, h = list.height;
  FontFaces faces;
  auto color = [](const scene::Color& c) {
    return "\\color[rgb]{" + num(c.r) + "," + num(c.g) + "," + num(c.b) + "}";
  };
  // Every length in units of the figure's width (\unitlength), positions from its bottom-left
  // corner, as Inkscape writes them.
  auto length = [&](double pixels) { return num(pixels / w) + "\\unitlength"; };
  // The document's font at the em of the PNG's (whose sizes are ascender to descender).
  auto font = [&](FontRole role, double pixels, double skip) {
    return "\\fontsize{" + length(pixels * faces.em_per_height(role)) + "}{" + length(skip) +
           "}\\selectfont";
  };
  auto fit = [&](double pixels, const std::string& body) {
    return "\\rotvizfit{" + length(pixels) + "}{" + body + "}";
  };
  // The panel around the text at `at` (the readout's, the table's).
  auto panel_at = [&](const Eigen::Vector2d& at) {
    for (const TextPanel& p : list.text.panels) {
      if (at.x() >= p.box.min.x() && at.y() >= p.box.min.y() && at.x() <= p.box.max().x() &&
          at.y() <= p.box.max().y()) {
        return p.box;
      }
    }
    return Box{at, {w - at.x(), h - at.y()}};
  };
  auto put = [&](double x, double y, const char* align, const std::string& body) {
    return "    \\put(" + num(x / w) + "," + num((h - y) / w) + "){\\makebox(0,0)[" + align +
           "]{\\smash{" + body + "}}}%\n";
  };
  // What the document's reader sees of the type: the caption's (or a label's) size at that width.
  std::string type_note;
  for (const TextPiece& t : list.text.pieces) {
    if (t.kind != TextKind::caption && t.kind != TextKind::label) continue;
    char note[160];
    std::snprintf(
        note, sizeof note, "%%%% Its %s is %.1f pt at that width (%.1f pt wanted for a caption).\n",
        t.kind == TextKind::caption ? "caption" : "label text",
        t.font_pixels * faces.em_per_height(t.role) * width.points / w, kLatexCaptionPoints);
    type_note = note;
    if (t.kind == TextKind::caption) break;
  }
  std::string out =
      "%% Created by rotviz: \\input this file. Laid out for a figure " + width.tex +
      " wide (every size here a fraction of that);\n"
      "%% with \\svgwidth set to another width, the whole figure, text included, is scaled to "
      "it.\n" +
      type_note +
      "\\begingroup%\n"
      "  \\makeatletter%\n"
      "  \\providecommand\\color[2][]{\\errmessage{(rotviz) Color is used for the text in this "
      "figure, but the package 'color.sty' is not loaded}\\renewcommand\\color[2][]{}}%\n"
      "  \\providecommand\\colorbox[3][]{#3}%\n"
      // \rotvizfit{W}{TEXT}: TEXT, scaled down to W where the document's font sets it wider
      // than the PNG's font that the layout measured.
      "  \\ifx\\rotvizbox\\undefined\\newsavebox\\rotvizbox\\fi%\n"
      "  \\def\\rotvizfit#1#2{\\sbox\\rotvizbox{#2}\\ifdim\\wd\\rotvizbox>#1\\relax"
      "\\resizebox{#1}{!}{\\usebox\\rotvizbox}\\else\\usebox\\rotvizbox\\fi}%\n"
      // The text is set for the width the layout was made for and the picture scaled as a whole
      // (a text size of its own at each \svgwidth would be one the fonts may not have: LaTeX
      // would substitute the nearest, up to twice as large at 0.5\linewidth).
      "  \\setlength{\\unitlength}{" +
      width.tex +
      "}%\n"
      "  \\ifx\\rotvizwidth\\undefined\\newlength\\rotvizwidth\\fi%\n"
      "  \\ifx\\svgwidth\\undefined%\n"
      "    \\setlength{\\rotvizwidth}{\\unitlength}%\n"
      "  \\else%\n"
      "    \\setlength{\\rotvizwidth}{\\svgwidth}%\n"
      "  \\fi%\n"
      "  \\global\\let\\svgwidth\\undefined%\n"
      "  \\makeatother%\n"
      "  \\resizebox{\\rotvizwidth}{!}{%\n"
      "  \\begin{picture}(1," +
      num(h / w) +
      ")%\n"
      "    \\normalfont\\renewcommand\\arraystretch{1}%\n"
      "    \\put(0,0){\\includegraphics[width=\\unitlength,page=1]{" +
      pdf_name + "}}%\n";

  // Title and caption: each line centred on the figure, at the PNG's baselines.
  std::vector<const TextPiece*> readout, table;
  for (const TextPiece& t : list.text.pieces) {
    if (t.kind == TextKind::readout || t.kind == TextKind::warning) readout.push_back(&t);
    if (t.kind == TextKind::table_header || t.kind == TextKind::table_cell) table.push_back(&t);
    if (t.kind != TextKind::title && t.kind != TextKind::caption) continue;
    const std::vector<std::string> lines = text_lines(t.text);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (lines[k].empty()) continue;
      std::string text = color(t.color);
      if (t.kind == TextKind::title) text += "\\bfseries ";
      append(text, latex_text(lines[k]));
      out += put(0.5 * w, t.top_left.y() + t.ascent + static_cast<double>(k) * t.font_pixels, "b",
                 font(t.role, t.font_pixels, 1.2 * t.font_pixels) +
                     fit(w - 2 * std::max(0.0, t.top_left.x()), text));
    }
  }

  // The readout: one left-aligned column of monospaced lines, the first baseline and the line
  // pitch the PNG's, scaled down as a whole to the panel should the document's font set it wider.
  if (!readout.empty()) {
    const TextPiece& first = *readout.front();
    const double pitch = readout.size() > 1 ? readout[1]->top_left.y() - first.top_left.y()
                                            : std::round(1.25 * first.font_pixels);
    const Box panel = panel_at(first.top_left);
    const double inner = panel.size.x() - 2 * (first.top_left.x() - panel.min.x());
    std::string rows = "\\begin{tabular}[t]{@{}l@{}}";
    for (std::size_t i = 0; i < readout.size(); ++i) {
      if (i > 0) rows += "\\\\";
      rows += color(readout[i]->color);
      if (readout[i]->kind == TextKind::warning) rows += "\\bfseries ";
      append(rows, text_of(readout[i]->text, true));
    }
    out += put(first.top_left.x(), first.top_left.y() + first.ascent, "lb",
               font(first.role, first.font_pixels, pitch) + "\\ttfamily" +
                   fit(inner, rows + "\\end{tabular}"));
  }

  // The table: the header's cells make the columns, a row a line, the PNG's gap (1.5 em of its
  // font, text_overlay.cpp) between columns; centred in its panel at the PNG's first baseline,
  // scaled down as a whole to the panel should the document's font set it wider.
  std::size_t columns = 0;
  while (columns < table.size() && table[columns]->kind == TextKind::table_header) ++columns;
  if (columns > 0) {
    const TextPiece& first = *table.front();
    const double pitch = table.size() > columns ? table[columns]->top_left.y() - first.top_left.y()
                                                : std::round(1.4 * first.font_pixels);
    const Box panel = panel_at(first.top_left);
    const double pad = first.top_left.x() - panel.min.x();
    const std::string gap = "@{\\hspace{" + length(std::round(1.5 * first.font_pixels)) + "}}";
    std::string rows = "\\begin{tabular}[t]{@{}l";
    for (std::size_t c = 1; c < columns; ++c) rows += gap + "l";
    rows += "@{}}";
    for (std::size_t i = 0; i < table.size(); ++i) {
      const std::size_t c = i % columns;
      if (i > 0) rows += c == 0 ? "\\\\" : "&";
      rows += color(table[i]->color);
      if (table[i]->kind == TextKind::table_header) rows += "\\bfseries ";
      append(rows, latex_text(table[i]->text));
    }
    out += put(panel.min.x() + 0.5 * panel.size.x(), first.top_left.y() + first.ascent, "b",
               font(FontRole::caption, first.font_pixels, pitch) +
                   fit(panel.size.x() - 2 * pad, rows + "\\end{tabular}"));
  }

  // Labels: each line of a label at its baseline in the PNG (lines a font size apart), on a
  // white box (the PNG's halo) where the label's box meets the figure's ink.
  for (const PlacedLabel& l : list.text.labels) {
    const double r = std::max(1.0, std::round(l.font_pixels / 16.0));
    const Box grown{l.box.min.array() - r, l.box.size.array() + 2 * r};
    const bool halo = crosses_ink(list, grown);
    const std::vector<std::string> lines = text_lines(l.markup);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (parse_markup(lines[k]).empty()) continue;
      std::string body = fit(l.box.size.x(), color(l.color) + latex_math(lines[k]));
      if (halo) body = "\\setlength{\\fboxsep}{" + length(r) + "}\\colorbox{white}{" + body + "}";
      out +=
          put(l.box.min.x() - (halo ? r : 0.0), l.baseline + static_cast<double>(k) * l.font_pixels,
              "lb", font(FontRole::label, l.font_pixels, 1.2 * l.font_pixels) + body);
    }
  }
  return out + "  \\end{picture}}%\n\\endgroup%\n";
}

void write_latex_overlay(const std::string& path, const DisplayList& list,
                         const std::string& pdf_name, const LatexWidth& width) {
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
  const std::string tex = latex_overlay(list, pdf_name, width);
  write_atomically(path, [&](std::FILE* f) { std::fwrite(tex.data(), 1, tex.size(), f); });
}

}  // namespace rotviz

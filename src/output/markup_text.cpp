#include "output/markup_text.hpp"

#include "scene/user_text.hpp"

namespace rotviz {

namespace {

// Unicode's non-characters (Unicode 15, section 23.7): U+FDD0..FDEF and the last two code points
// of every plane (U+FFFE, U+FFFF, U+1FFFE, ...). XML 1.0 forbids U+FFFE and U+FFFF (its Char
// production, section 2.2) and discourages the others; xmllint and librsvg reject the first two.
bool noncharacter(unsigned cp) {
  return (cp >= 0xFDD0 && cp <= 0xFDEF) || (cp & 0xFFFE) == 0xFFFE;
}

}  // namespace

std::string markup_escape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = scene::utf8_char_length(text, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      ++i;
      continue;
    }
    if (n > 1) {
      const unsigned cp = scene::utf8_code_point(text, i, n);
      if (noncharacter(cp)) {
        out += "\xEF\xBF\xBD";  // U+FFFD
      } else if (cp > 0x9F) {   // C1 controls (U+0080..009F) dropped, as C0 ones are
        out.append(text, i, n);
      }
      i += n;
      continue;
    }
    const char c = text[i++];
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        if ((c >= 0x20 && c != 0x7F) || c == '\t' || c == '\n' || c == '\r') out += c;
    }
  }
  return out;
}

}  // namespace rotviz

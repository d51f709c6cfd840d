#include "scene/user_text.hpp"

#include <cassert>

namespace rotviz::scene {

std::size_t utf8_char_length(std::string_view text, std::size_t pos) {
  assert(pos < text.size() && "utf8_char_length: pos beyond the text");
  const auto c = static_cast<unsigned char>(text[pos]);
  if (c < 0x80) return 1;
  std::size_t len;
  unsigned cp;
  if ((c & 0xE0) == 0xC0) {
    len = 2;
    cp = c & 0x1Fu;
  } else if ((c & 0xF0) == 0xE0) {
    len = 3;
    cp = c & 0x0Fu;
  } else if ((c & 0xF8) == 0xF0) {
    len = 4;
    cp = c & 0x07u;
  } else {
    return 0;  // a continuation byte, or 0xF8..0xFF
  }
  if (text.size() - pos < len) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    const auto d = static_cast<unsigned char>(text[pos + k]);
    if ((d & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (d & 0x3Fu);
  }
  // Overlong forms, surrogates and code points beyond U+10FFFF are invalid (RFC 3629 section 3).
  if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
      (cp >= 0xD800 && cp < 0xE000) || cp > 0x10FFFF)
    return 0;
  return len;
}

std::size_t first_invalid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    if (static_cast<unsigned char>(text[i]) < 0x80) {  // the common case: ASCII
      ++i;
      continue;
    }
    const std::size_t len = utf8_char_length(text, i);
    if (len == 0) return i;
    i += len;
  }
  return std::string_view::npos;
}

unsigned utf8_code_point(std::string_view text, std::size_t pos, std::size_t len) {
  assert(len >= 1 && len <= 4 && pos + len <= text.size() && "utf8_code_point: not a character");
  static constexpr unsigned kLeadMask[] = {0, 0x7F, 0x1F, 0x0F, 0x07};
  unsigned cp = static_cast<unsigned char>(text[pos]) & kLeadMask[len];
  for (std::size_t k = 1; k < len; ++k) {
    cp = (cp << 6) | (static_cast<unsigned char>(text[pos + k]) & 0x3Fu);
  }
  return cp;
}

bool valid_utf8(std::string_view text) {
  return first_invalid_utf8(text) == std::string_view::npos;
}

namespace {

void append_hex_byte(std::string& out, unsigned char b) {
  static const char* digits = "0123456789abcdef";
  out += "\\x";
  out += digits[b >> 4];
  out += digits[b & 15];
}

// Characters a terminal acts on rather than shows (beyond C0 and DEL, which are bytes): the C1
// controls U+0080..009F (CSI U+009B and OSC U+009D start sequences like ESC [ and ESC ]), the
// line and paragraph separators U+2028/2029 (a line break to some viewers), and the bidirectional
// embeddings, overrides and isolates U+202A..202E, U+2066..2069 (they reorder what follows:
// "Trojan Source", CVE-2021-42574).
bool acts_on_terminal(unsigned cp) {
  return (cp >= 0x80 && cp <= 0x9F) || cp == 0x2028 || cp == 0x2029 ||
         (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069);
}

void append_code_point(std::string& out, unsigned cp) {
  static const char* digits = "0123456789abcdef";
  out += "\\u";
  for (int shift = 12; shift >= 0; shift -= 4) out += digits[(cp >> shift) & 15];
}

}  // namespace

std::string printable_text(std::string_view text, std::size_t max_chars) {
  std::string out;
  out.reserve(text.size());
  std::size_t chars = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (chars == max_chars) {
      out += "…";
      break;
    }
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t len = utf8_char_length(text, i);
    if (len == 0 || c < 0x20 || c == 0x7F) {
      append_hex_byte(out, c);
      ++i;
    } else if (len > 1 && acts_on_terminal(utf8_code_point(text, i, len))) {
      append_code_point(out, utf8_code_point(text, i, len));
      i += len;
    } else {
      out.append(text, i, len);
      i += len;
    }
    ++chars;
  }
  return out;
}

std::string printable_char_at(std::string_view text, std::size_t pos) {
  const std::size_t len = utf8_char_length(text, pos);
  return printable_text(text.substr(pos, len == 0 ? 1 : len));
}

}  // namespace rotviz::scene

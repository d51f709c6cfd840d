#pragma once
// Label markup, the little of TeX that figure labels need:
//   x_1  x_{ab}   subscripts (one character, or a braced group)
//   R^T  ^{A}R    superscripts
//   x'   x''      primes (U+2032), so "x'" reads x′
//   \_ \^ \' \\ \{ \}   the characters themselves
// Everything else is UTF-8 text drawn as it is (Greek, ±, °, û, ...).
#include <string>
#include <string_view>
#include <vector>

namespace rotviz {

/// A prime is a run of its own: an italic letter leans into it, so it is drawn a little apart.
enum class Script { normal, sub, super, prime };

struct TextRun {
  std::string text;  // UTF-8
  Script script = Script::normal;
};

/// The runs of `markup`, adjacent runs of one script merged. Never throws: an unclosed brace
/// runs to the end, a trailing `_` or `^` is dropped.
std::vector<TextRun> parse_markup(std::string_view markup);

/// The runs' text with the markup removed (for glyph sets and messages).
std::string plain_text(const std::vector<TextRun>& runs);

}  // namespace rotviz

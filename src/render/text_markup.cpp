#include "render/text_markup.hpp"

namespace rotviz {
namespace {

// Length in bytes of the UTF-8 sequence starting with byte `c` (1 for a stray continuation byte,
// so malformed text still advances).
std::size_t utf8_length(unsigned char c) {
  if (c >= 0xF0) return 4;
  if (c >= 0xE0) return 3;
  if (c >= 0xC0) return 2;
  return 1;
}

void append(std::vector<TextRun>& runs, Script script, std::string_view text) {
  if (text.empty()) return;
  if (runs.empty() || runs.back().script != script) runs.push_back({std::string(), script});
  runs.back().text += text;
}

}  // namespace

std::vector<TextRun> parse_markup(std::string_view s) {
  std::vector<TextRun> runs;
  std::size_t i = 0;
  // One character (a UTF-8 sequence, or an escaped character) starting at i.
  auto character = [&](std::string_view& out) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      out = s.substr(i + 1, 1);
      i += 2;
      return;
    }
    const std::size_t n = std::min(utf8_length(static_cast<unsigned char>(s[i])), s.size() - i);
    out = s.substr(i, n);
    i += n;
  };
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\'') {
      append(runs, Script::prime, "\u2032");
      ++i;
    } else if (c == '_' || c == '^') {
      const Script script = c == '_' ? Script::sub : Script::super;
      ++i;
      if (i >= s.size()) break;
      if (s[i] == '{') {
        const std::size_t close = s.find('}', i);
        const std::size_t end = close == std::string_view::npos ? s.size() : close;
        // A group may hold primes ("x_{i'}"); they are drawn at the group's size.
        for (const TextRun& r : parse_markup(s.substr(i + 1, end - i - 1))) {
          append(runs, script, r.text);
        }
        i = close == std::string_view::npos ? s.size() : close + 1;
      } else {
        std::string_view one;
        character(one);
        append(runs, script, one);
      }
    } else {
      std::string_view one;
      character(one);
      append(runs, Script::normal, one);
    }
  }
  return runs;
}

std::string plain_text(const std::vector<TextRun>& runs) {
  std::string out;
  for (const TextRun& r : runs) out += r.text;
  return out;
}

}  // namespace rotviz

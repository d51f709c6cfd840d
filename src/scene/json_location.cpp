#include "scene/json_location.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdlib>
#include <string_view>
#include <utility>

namespace rotviz::scene {
namespace {

class Scanner {
 public:
  explicit Scanner(const std::string& text) : t_(text) {}

  std::size_t at() const { return i_; }
  bool done() const { return i_ >= t_.size(); }
  char peek() const { return done() ? '\0' : t_[i_]; }
  bool eat(char c) {
    skip_space();
    if (peek() != c) return false;
    ++i_;
    return true;
  }
  void skip_space() {
    while (!done() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  // A string's raw text between its quotes (escapes left as written).
  std::string_view string() {
    skip_space();
    if (peek() != '"') return {};
    const std::size_t begin = ++i_;
    while (!done() && t_[i_] != '"') i_ += t_[i_] == '\\' ? 2 : 1;
    const std::size_t end = std::min(i_, t_.size());
    ++i_;
    return std::string_view(t_).substr(begin, end - begin);
  }
  // Past one value of any kind.
  void skip_value() {
    skip_space();
    if (peek() == '"') {
      string();
      return;
    }
    int depth = 0;
    while (!done()) {
      const char c = t_[i_];
      if (c == '"') {
        string();
        continue;
      }
      if (c == '{' || c == '[') ++depth;
      if (c == '}' || c == ']') {
        if (depth == 0) return;
        --depth;
      }
      if (c == ',' && depth == 0) return;
      ++i_;
      if (depth == 0 && (c == '}' || c == ']')) return;
    }
  }
  // Into the member `key` of the object here; false when there is none.
  bool member(std::string_view key) {
    if (!eat('{')) return false;
    for (;;) {
      skip_space();
      if (peek() != '"') return false;
      const std::string_view k = string();
      if (!eat(':')) return false;
      skip_space();
      if (k == key) return true;
      skip_value();
      if (!eat(',')) return false;
    }
  }
  // Into the element `index` of the array here; false when there is none.
  bool element(std::size_t index) {
    if (!eat('[')) return false;
    for (std::size_t k = 0;; ++k) {
      skip_space();
      if (peek() == ']' || done()) return false;
      if (k == index) return true;
      skip_value();
      if (!eat(',')) return false;
    }
  }

 private:
  const std::string& t_;
  std::size_t i_ = 0;
};

// The byte where the value at `path` begins in `text`, or npos.
std::size_t value_offset(const std::string& text, const std::string& path) {
  Scanner s(text);
  for (std::size_t p = 0; p < path.size();) {
    if (path[p] == '.') {
      const std::size_t end = path.find_first_of(".[", p + 1);
      const std::string key = path.substr(p + 1, end == std::string::npos ? end : end - p - 1);
      if (key.empty() || !s.member(key)) return std::string::npos;
      p = end == std::string::npos ? path.size() : end;
    } else if (path[p] == '[') {
      const std::size_t end = path.find(']', p);
      if (end == std::string::npos || end == p + 1) return std::string::npos;
      std::size_t index = 0;
      for (std::size_t k = p + 1; k < end; ++k) {
        if (!std::isdigit(static_cast<unsigned char>(path[k])) || index > 1000000) {
          return std::string::npos;
        }
        index = index * 10 + static_cast<std::size_t>(path[k] - '0');
      }
      if (!s.element(index)) return std::string::npos;
      p = end + 1;
    } else {
      return std::string::npos;
    }
  }
  s.skip_space();
  return s.at();
}

std::pair<int, int> line_and_column(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t k = 0; k < offset && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;  // bytes, as the parser's own "malformed JSON at line L, column C" counts them
    }
  }
  return {line, column};
}

std::string line_column(const std::string& text, std::size_t offset) {
  const auto [line, column] = line_and_column(text, offset);
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Inside the value at `offset`, the byte of the token an "expression 'E', column C: …" message
// names: E's first occurrence on the value's line (a string, or a component of [x, y, z]),
// plus C - 1 (C one past E's end, as "expected a number" after "1 +", is E's closing quote);
// `offset` itself when the message names no column or E is not found as written
// (escapes in the JSON string).
std::size_t token_offset(const std::string& text, std::size_t offset, const std::string& message) {
  const std::string opening = "expression '";
  const std::size_t e = message.find(opening);
  if (e == std::string::npos) return offset;
  const std::size_t close = message.find("', column ", e + opening.size());
  if (close == std::string::npos) return offset;
  const std::string expression = message.substr(e + opening.size(), close - e - opening.size());
  const std::size_t column = std::strtoul(message.c_str() + close + 10, nullptr, 10);
  const std::size_t line_end = std::min(text.find('\n', offset), text.size());
  const std::size_t found = text.find(expression, offset);
  if (expression.empty() || column == 0 || found == std::string::npos ||
      found + expression.size() > line_end || column > expression.size() + 1) {
    return offset;
  }
  return found + column - 1;
}

}  // namespace

std::string json_location(const std::string& text, const std::string& path) {
  const std::size_t offset = value_offset(text, path);
  return offset == std::string::npos ? "" : line_column(text, offset);
}

std::optional<JsonPlace> place_of(const std::string& message, const std::string& origin,
                                  const std::string& text) {
  if (message.compare(0, origin.size(), origin) != 0) return std::nullopt;
  const std::size_t colon = message.find(": ", origin.size());
  if (colon == std::string::npos) return std::nullopt;
  std::string path = message.substr(origin.size(), colon - origin.size());
  if (!path.empty() && path[0] != '.' && path[0] != '[') return std::nullopt;
  // "PATH: unknown key 'K' ...": the place is K's value.
  const std::string unknown = ": unknown key '";
  if (message.compare(colon, unknown.size(), unknown) == 0) {
    const std::size_t end = message.find('\'', colon + unknown.size());
    if (end != std::string::npos) {
      path += "." + message.substr(colon + unknown.size(), end - colon - unknown.size());
    }
  }
  if (path.empty()) return std::nullopt;
  const std::size_t offset = value_offset(text, path);
  if (offset == std::string::npos) return std::nullopt;
  const auto [line, column] = line_and_column(text, token_offset(text, offset, message));
  return JsonPlace{path, line, column, colon};
}

std::string with_location(const std::string& message, const std::string& origin,
                          const std::string& text) {
  const std::optional<JsonPlace> place = place_of(message, origin, text);
  if (!place) return message;
  return message.substr(0, place->path_end) + " (line " + std::to_string(place->line) +
         ", column " + std::to_string(place->column) + ")" + message.substr(place->path_end);
}

}  // namespace rotviz::scene

#pragma once
// The property of issue 18, checked by the fuzz targets: a message or an output line is valid
// UTF-8, and a JSON Lines line is one RFC 8259 JSON text. The validator is written here from the
// RFC's grammar, independently of the readers under test (convert_json's reader also takes NaN
// and Infinity; nlohmann refuses 1e999, which is valid JSON).
#include "scene/user_text.hpp"

#include <cstddef>
#include <string_view>

namespace rotviz::fuzz {

class StrictJson {
 public:
  /// Whether `text` is exactly one JSON value (RFC 8259 section 2), whitespace around it allowed.
  static bool accepts(std::string_view text) {
    if (!scene::valid_utf8(text)) return false;
    StrictJson p(text);
    p.ws();
    if (!p.value(0)) return false;
    p.ws();
    return p.i_ == p.s_.size();
  }

 private:
  explicit StrictJson(std::string_view s) : s_(s) {}

  bool at(char c) const { return i_ < s_.size() && s_[i_] == c; }
  bool digit() const { return i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9'; }
  void ws() {
    while (at(' ') || at('\t') || at('\n') || at('\r')) ++i_;
  }
  bool literal(std::string_view lit) {
    if (s_.substr(i_, lit.size()) != lit) return false;
    i_ += lit.size();
    return true;
  }

  bool value(int depth) {
    if (depth > 64 || i_ >= s_.size()) return false;
    if (at('{')) return object(depth);
    if (at('[')) return array(depth);
    if (at('"')) return string();
    if (at('-') || digit()) return number();
    return literal("true") || literal("false") || literal("null");
  }
  bool object(int depth) {
    ++i_;
    ws();
    if (at('}')) return ++i_, true;
    for (;;) {
      ws();
      if (!at('"') || !string()) return false;
      ws();
      if (!at(':')) return false;
      ++i_;
      ws();
      if (!value(depth + 1)) return false;
      ws();
      if (at('}')) return ++i_, true;
      if (!at(',')) return false;
      ++i_;
    }
  }
  bool array(int depth) {
    ++i_;
    ws();
    if (at(']')) return ++i_, true;
    for (;;) {
      ws();
      if (!value(depth + 1)) return false;
      ws();
      if (at(']')) return ++i_, true;
      if (!at(',')) return false;
      ++i_;
    }
  }
  bool string() {
    ++i_;
    while (i_ < s_.size()) {
      const auto c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') return ++i_, true;
      if (c < 0x20) return false;
      if (c != '\\') {
        ++i_;
        continue;
      }
      ++i_;
      if (i_ >= s_.size()) return false;
      const char e = s_[i_++];
      if (e == 'u') {
        for (int k = 0; k < 4; ++k, ++i_) {
          if (i_ >= s_.size()) return false;
          const char h = s_[i_];
          if (!((h >= '0' && h <= '9') || (h >= 'a' && h <= 'f') || (h >= 'A' && h <= 'F')))
            return false;
        }
      } else if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) {
        return false;
      }
    }
    return false;
  }
  bool number() {
    if (at('-')) ++i_;
    if (!digit()) return false;
    if (at('0')) {
      ++i_;
    } else {
      while (digit()) ++i_;
    }
    if (at('.')) {
      ++i_;
      if (!digit()) return false;
      while (digit()) ++i_;
    }
    if (at('e') || at('E')) {
      ++i_;
      if (at('+') || at('-')) ++i_;
      if (!digit()) return false;
      while (digit()) ++i_;
    }
    return true;
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

/// Whether a one-line message is printable: valid UTF-8 with no control character (issue 18).
inline bool printable_message(std::string_view message) {
  if (!scene::valid_utf8(message)) return false;
  for (const char c : message)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) return false;
  return true;
}

}  // namespace rotviz::fuzz

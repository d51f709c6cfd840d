#include "app/convert/convert_json.hpp"

#include "scene/user_text.hpp"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace rotviz::convert {

namespace {

constexpr int kMaxDepth = 32;  // deeper nesting is malformed input, not a stack overflow

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  JsonValue parse_document() {
    skip_ws();
    JsonValue v = parse_value(0);
    skip_ws();
    if (pos_ != s_.size()) fail("unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw JsonError("malformed JSON at column " + std::to_string(pos_ + 1) + ": " + what);
  }

  void skip_ws() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
      ++pos_;
  }

  bool consume_literal(std::string_view lit) {
    if (s_.substr(pos_, lit.size()) != lit) return false;
    pos_ += lit.size();
    return true;
  }

  JsonValue parse_value(int depth) {
    if (depth > kMaxDepth) fail("nesting deeper than " + std::to_string(kMaxDepth));
    if (pos_ >= s_.size()) fail("expected a value, got the end of the line");
    const size_t start = pos_;
    JsonValue v;
    const char c = s_[pos_];
    if (c == '{') {
      parse_object(v, depth);
    } else if (c == '[') {
      parse_array(v, depth);
    } else if (c == '"') {
      v.type = JsonValue::Type::String;
      v.string = parse_string();
    } else if (consume_literal("true")) {
      v.type = JsonValue::Type::Bool;
      v.boolean = true;
    } else if (consume_literal("false")) {
      v.type = JsonValue::Type::Bool;
    } else if (consume_literal("null")) {
      v.type = JsonValue::Type::Null;
    } else if (consume_literal("NaN")) {
      v.type = JsonValue::Type::Number;
      v.number = std::numeric_limits<double>::quiet_NaN();
    } else if (consume_literal("Infinity")) {
      v.type = JsonValue::Type::Number;
      v.number = std::numeric_limits<double>::infinity();
    } else if (consume_literal("-Infinity")) {
      v.type = JsonValue::Type::Number;
      v.number = -std::numeric_limits<double>::infinity();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      v.type = JsonValue::Type::Number;
      v.number = parse_number();
    } else {
      fail("unexpected character '" + scene::printable_char_at(s_, pos_) + "'");
    }
    v.raw = s_.substr(start, pos_ - start);
    return v;
  }

  void parse_object(JsonValue& v, int depth) {
    v.type = JsonValue::Type::Object;
    ++pos_;  // '{'
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == '}') {
      ++pos_;
      return;
    }
    for (;;) {
      skip_ws();
      if (pos_ >= s_.size() || s_[pos_] != '"') fail("expected a string key");
      std::string key = parse_string();
      for (const auto& m : v.members)
        if (m.first == key)
          fail("duplicate key \"" + scene::printable_text(key, scene::kQuotedChars) + "\"");
      skip_ws();
      if (pos_ >= s_.size() || s_[pos_] != ':') fail("expected ':' after a key");
      ++pos_;
      skip_ws();
      JsonValue item = parse_value(depth + 1);
      v.members.emplace_back(std::move(key), std::move(item));
      skip_ws();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == '}') {
        ++pos_;
        return;
      }
      fail("expected ',' or '}' in an object");
    }
  }

  void parse_array(JsonValue& v, int depth) {
    v.type = JsonValue::Type::Array;
    ++pos_;  // '['
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == ']') {
      ++pos_;
      return;
    }
    v.items.reserve(4);  // a rotation's arrays hold 3 or 4 values: one allocation
    for (;;) {
      skip_ws();
      v.items.push_back(parse_value(depth + 1));
      skip_ws();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == ']') {
        ++pos_;
        return;
      }
      fail("expected ',' or ']' in an array");
    }
  }

  static int hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  unsigned parse_hex4() {
    if (pos_ + 4 > s_.size()) fail("truncated \\u escape");
    unsigned u = 0;
    for (int k = 0; k < 4; ++k) {
      const int h = hex(s_[pos_ + k]);
      if (h < 0) fail("bad \\u escape");
      u = u * 16 + unsigned(h);
    }
    pos_ += 4;
    return u;
  }

  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }

  std::string parse_string() {
    ++pos_;  // opening quote
    std::string out;
    for (;;) {
      if (pos_ >= s_.size()) fail("unterminated string");
      const char c = s_[pos_];
      if (c == '"') {
        ++pos_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        ++pos_;
        continue;
      }
      ++pos_;
      if (pos_ >= s_.size()) fail("unterminated escape");
      const char e = s_[pos_];
      const std::string escape = scene::printable_char_at(s_, pos_);
      ++pos_;
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned cp = parse_hex4();
          if (cp >= 0xD800 && cp < 0xDC00) {  // surrogate pair
            if (!consume_literal("\\u")) fail("unpaired surrogate in \\u escape");
            const unsigned lo = parse_hex4();
            if (lo < 0xDC00 || lo >= 0xE000) fail("unpaired surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xDC00 && cp < 0xE000) {
            fail("unpaired surrogate in \\u escape");
          }
          append_utf8(out, cp);
          break;
        }
        default:
          fail("bad escape '\\" + escape + "'");
      }
    }
  }

  double parse_number() {
    // RFC 8259: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    const size_t start = pos_;
    auto digit = [&] { return pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9'; };
    if (s_[pos_] == '-') ++pos_;
    if (!digit()) fail("expected a digit");
    if (s_[pos_] == '0') {
      ++pos_;
      if (digit()) fail("leading zero in a number");
    } else {
      while (digit()) ++pos_;
    }
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      if (!digit()) fail("expected a digit after '.'");
      while (digit()) ++pos_;
    }
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (!digit()) fail("expected a digit in the exponent");
      while (digit()) ++pos_;
    }
    const char* first = s_.data() + start;
    const char* last = s_.data() + pos_;
    double v = 0.0;
    const auto res = std::from_chars(first, last, v);
    if (res.ec == std::errc::result_out_of_range) {
      // Overflow to +-inf (reported later as "not finite"), underflow to 0 or a subnormal.
      const std::string copy(first, last);
      v = std::strtod(copy.c_str(), nullptr);
    } else if (res.ec != std::errc() || res.ptr != last) {
      fail("bad number");
    }
    return v;
  }

  std::string_view s_;
  size_t pos_ = 0;
};

}  // namespace

const JsonValue* JsonValue::find(std::string_view key) const {
  assert(type == Type::Object && "JsonValue::find: not an object");
  for (const auto& m : members)
    if (m.first == key) return &m.second;
  return nullptr;
}

JsonValue parse_json(std::string_view text) {
  return Parser(text).parse_document();
}

bool parse_quat_line(std::string_view line, double (&q)[4]) {
  const char* p = line.data();
  const char* const end = p + line.size();
  auto ws = [&] {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
  };
  auto token = [&](char c) {
    ws();
    if (p == end || *p != c) return false;
    ++p;
    return true;
  };
  auto digit = [&] { return p < end && *p >= '0' && *p <= '9'; };
  ws();
  if (end - p < 7 || std::string_view(p, 7) != "{\"quat\"") return false;
  p += 7;
  if (!token(':') || !token('[')) return false;
  for (int k = 0; k < 4; ++k) {
    if (k > 0 && !token(',')) return false;
    ws();
    // RFC 8259: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?, as Parser::parse_number.
    const char* first = p;
    if (p < end && *p == '-') ++p;
    if (!digit()) return false;
    if (*p == '0') {
      ++p;
      if (digit()) return false;
    } else {
      while (digit()) ++p;
    }
    if (p < end && *p == '.') {
      ++p;
      if (!digit()) return false;
      while (digit()) ++p;
    }
    if (p < end && (*p == 'e' || *p == 'E')) {
      ++p;
      if (p < end && (*p == '+' || *p == '-')) ++p;
      if (!digit()) return false;
      while (digit()) ++p;
    }
    const auto res = std::from_chars(first, p, q[k]);
    if (res.ec != std::errc() || res.ptr != p) return false;  // e.g. out of range: general path
  }
  if (!token(']') || !token('}')) return false;
  ws();
  return p == end;
}

std::string_view describe(JsonValue::Type t) {
  switch (t) {
    case JsonValue::Type::Null:
      return "null";
    case JsonValue::Type::Bool:
      return "a boolean";
    case JsonValue::Type::Number:
      return "a number";
    case JsonValue::Type::String:
      return "a string";
    case JsonValue::Type::Array:
      return "an array";
    case JsonValue::Type::Object:
      return "an object";
  }
  return "a value";
}

void append_number(std::string& out, double v) {
  assert(std::isfinite(v) && "append_number: JSON has no NaN or infinity");
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v + 0.0);  // + 0.0: no "-0"
  out.append(buf, res.ptr);
}

void append_string(std::string& out, std::string_view s) {
  static const char* digits = "0123456789abcdef";
  out += '"';
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      const size_t len = scene::utf8_char_length(s, i);
      if (len == 0) {  // not UTF-8: the byte as the text \xNN (issue 18), never the raw byte
        out += "\\\\x";
        out += digits[u >> 4];
        out += digits[u & 15];
      } else {
        out.append(s, i, len);
        i += len - 1;
      }
    } else if (c == '"') {
      out += "\\\"";
    } else if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7F) {
      out += "\\u00";
      out += digits[u >> 4];
      out += digits[u & 15];
    } else {  // printable ASCII
      out += c;
    }
  }
  out += '"';
}

}  // namespace rotviz::convert

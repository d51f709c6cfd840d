#include "scene/text_template.hpp"

#include "scene/scene_error.hpp"

#include <cmath>
#include <cstdio>

namespace rotviz::scene {

std::string format_number(double value, int decimals) {
  const int d = decimals < 0 ? 3 : decimals;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", d, value);
  std::string s = buffer;
  if (decimals < 0 && s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);
  return s;
}

TextTemplate TextTemplate::parse(const std::string& text, const std::string& where) {
  // Columns count characters: UTF-8 continuation bytes (10xxxxxx) start none.
  auto column = [&](std::size_t byte) {
    std::size_t n = 0;
    for (std::size_t k = 0; k <= byte && k < text.size(); ++k) {
      n += (static_cast<unsigned char>(text[k]) & 0xC0) != 0x80;
    }
    return std::to_string(n);
  };
  TextTemplate t;
  Piece piece;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
      piece.literal += c;
      ++i;
      continue;
    }
    if (c == '}') throw SceneError(where + ": unmatched '}' at column " + column(i));
    if (c != '{') {
      piece.literal += c;
      continue;
    }
    const std::size_t close = text.find('}', i);
    if (close == std::string::npos) {
      throw SceneError(where + ": '{' at column " + column(i) + " is never closed");
    }
    std::string field = text.substr(i + 1, close - i - 1);
    const std::size_t colon = field.rfind(':');
    if (colon != std::string::npos) {
      const std::string spec = field.substr(colon + 1);
      if (spec.size() != 3 || spec[0] != '.' || spec[1] < '0' || spec[1] > '6' || spec[2] != 'f') {
        throw SceneError(where + ": format '" + spec + "' in {" + field +
                         "}: expected .Nf with N in 0..6");
      }
      piece.decimals = spec[1] - '0';
      field.resize(colon);
    }
    try {
      piece.field = Expression::parse(field);
    } catch (const SceneError& e) {
      throw SceneError(where + ": in {" + field + "}: " + e.what());
    }
    piece.name = field;
    piece.has_field = true;
    t.pieces_.push_back(std::move(piece));
    piece = Piece{};
    i = close;
  }
  if (!piece.literal.empty()) t.pieces_.push_back(std::move(piece));
  return t;
}

std::string TextTemplate::format(const Variables& variables, const ParameterSet& params) const {
  std::string out;
  for (const Piece& p : pieces_) {
    out += p.literal;
    if (!p.has_field) continue;
    bool is_choice = false;
    for (const ParameterSpec& spec : params.specs()) {
      is_choice |= spec.type == ParameterType::choice && spec.name == p.name;
    }
    if (is_choice) {
      out += params.text(p.name);
    } else {
      out += format_number(p.field.scalar(variables), p.decimals);
    }
  }
  return out;
}

}  // namespace rotviz::scene

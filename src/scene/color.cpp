#include "scene/color.hpp"

#include "scene/scene_error.hpp"

#include <array>
#include <cstdlib>
#include <utility>

namespace rotviz::scene {
namespace {

float channel(long value) { return static_cast<float>(value & 0xff) / 255.0f; }

Color rgb(long hex, float alpha = 1.0f) {
  return {channel(hex >> 16), channel(hex >> 8), channel(hex), alpha};
}

bool is_hex(const std::string& s) {
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(s[i]))) return false;
  }
  return true;
}

// Saturated body axes, muted world axes (same hues, lighter and greyer), trails between.
constexpr std::array<std::pair<const char*, long>, 13> kPalette = {{
    {"x", 0xd62728},        {"y", 0x2ca02c},       {"z", 0x1f5fd6},
    {"x-muted", 0xe3a3a3},  {"y-muted", 0xa6cfa6}, {"z-muted", 0xa3b7e0},
    {"trail-x", 0xef8a8a},  {"trail-y", 0x8cca8c}, {"trail-z", 0x8aa8ef},
    {"axis", 0x3a3a3a},     {"warning", 0xff8c00}, {"neutral", 0x9a9a9a},
    {"point", 0x6a3d9a},
}};

}  // namespace

Color parse_color(const std::string& text) {
  for (const auto& [name, hex] : kPalette) {
    if (text == name) return rgb(hex);
  }
  if ((text.size() == 7 || text.size() == 9) && text[0] == '#' && is_hex(text)) {
    const long value = std::strtol(text.substr(1, 6).c_str(), nullptr, 16);
    const float alpha =
        text.size() == 9 ? channel(std::strtol(text.substr(7, 2).c_str(), nullptr, 16)) : 1.0f;
    return rgb(value, alpha);
  }
  std::string names;
  for (const auto& entry : kPalette) names += std::string(names.empty() ? "" : ", ") + entry.first;
  throw SceneError("unknown colour '" + text + "': use #rrggbb, #rrggbbaa or one of " + names);
}

std::vector<std::string> color_names() {
  std::vector<std::string> names;
  for (const auto& entry : kPalette) names.push_back(entry.first);
  return names;
}

Color ink(const Color& c) {
  return {0.7f * c.r, 0.7f * c.g, 0.7f * c.b, 1.0f};
}

}  // namespace rotviz::scene

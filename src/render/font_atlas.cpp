#include "render/font_atlas.hpp"

#include "render/gl_object.hpp"
#include "render/render_error.hpp"

#include <imgui_freetype.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

namespace rotviz {
namespace {

constexpr const char* kFontDir = "/usr/share/fonts/truetype/dejavu/";

struct FontFile {
  const char* file;
  const char* package;
};
// Indexed by FontRole.
constexpr FontFile kFontFiles[kFontRoles] = {
    {"DejaVuSerif-Italic.ttf", "fonts-dejavu-extra"},
    {"DejaVuSerif-Italic.ttf", "fonts-dejavu-extra"},
    {"DejaVuSans-Bold.ttf", "fonts-dejavu-core"},
    {"DejaVuSans.ttf", "fonts-dejavu-core"},
    {"DejaVuSansMono.ttf", "fonts-dejavu-core"},
    {"DejaVuSansMono-Bold.ttf", "fonts-dejavu-core"},
    {"DejaVuSans.ttf", "fonts-dejavu-core"},
};
constexpr float kFontFraction[kFontRoles] = {0.038f, 0.038f * 0.7f, 0.033f, 0.027f,
                                             0.021f, 0.021f,        0.024f};

// The code points of a UTF-8 text (ImGui's decoder: malformed bytes become U+FFFD).
void add_code_points(const std::string& text, std::set<ImWchar>& out) {
  const char* s = text.c_str();
  const char* end = s + text.size();
  while (s < end) {
    unsigned int c = 0;
    const int n = ImTextCharFromUtf8(&c, s, end);
    if (n <= 0) break;
    s += n;
    if (c > 0xFF && c <= IM_UNICODE_CODEPOINT_MAX) out.insert(static_cast<ImWchar>(c));
  }
}

}  // namespace

std::string font_file(FontRole role) {
  return std::string(kFontDir) + kFontFiles[static_cast<int>(role)].file;
}

float font_pixels(FontRole role, int height) {
  return std::max(9.0f,
                  std::round(kFontFraction[static_cast<int>(role)] * static_cast<float>(height)));
}

struct FontAtlas::Texture {
  GlTexture gl = make_texture();
};

FontAtlas::FontAtlas() : atlas_(std::make_unique<ImFontAtlas>()) {}
FontAtlas::~FontAtlas() = default;

void FontAtlas::prepare(int height, const std::vector<std::string>& texts) {
  std::set<ImWchar> wanted = glyphs_;
  for (const std::string& t : texts) add_code_points(t, wanted);
  wanted.insert(0x2212);  // the readout's minus sign
  wanted.insert(0x2032);  // primes from label markup
  if (height == height_ && wanted.size() == glyphs_.size() && texture_) return;
  glyphs_ = std::move(wanted);
  height_ = height;
  build();
}

void FontAtlas::build() {
  ImFontGlyphRangesBuilder ranges;
  ranges.AddRanges(atlas_->GetGlyphRangesDefault());  // Basic Latin and Latin-1
  for (ImWchar c : glyphs_) ranges.AddChar(c);
  ranges_.clear();
  ranges.BuildRanges(&ranges_);

  atlas_->Clear();
  atlas_->FontBuilderIO = ImGuiFreeType::GetBuilderForFreeType();
  atlas_->FontBuilderFlags = ImGuiFreeTypeBuilderFlags_LightHinting;
  atlas_->Flags |= ImFontAtlasFlags_NoMouseCursors;
  for (int role = 0; role < kFontRoles; ++role) {
    const std::string path = std::string(kFontDir) + kFontFiles[role].file;
    if (!std::filesystem::exists(path)) {
      throw RenderError("font " + path + " not found (install the Debian package " +
                        kFontFiles[role].package + ")");
    }
    ImFontConfig config;
    config.OversampleH = 1;  // FreeType hints at the exact size: one texel per pixel
    config.OversampleV = 1;
    config.PixelSnapH = true;
    fonts_[role] = atlas_->AddFontFromFileTTF(
        path.c_str(), font_pixels(static_cast<FontRole>(role), height_), &config, ranges_.Data);
    if (fonts_[role] == nullptr) throw RenderError("font " + path + " could not be read");
  }
  unsigned char* pixels = nullptr;
  int width = 0, rows = 0;
  atlas_->GetTexDataAsAlpha8(&pixels, &width, &rows);
  if (pixels == nullptr) throw RenderError("the font atlas could not be built");

  if (!texture_) texture_ = std::make_unique<Texture>();
  glBindTexture(GL_TEXTURE_2D, texture_->gl.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, rows, 0, GL_RED, GL_UNSIGNED_BYTE, pixels);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  atlas_->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_->gl.id())));
  atlas_->ClearTexData();  // the GL texture holds it now
}

}  // namespace rotviz

#pragma once
// The fonts of figure text, rasterised by FreeType into one Dear ImGui atlas at exactly the
// pixel sizes an image of a given height needs, so glyphs map one texel to one pixel and stay
// crisp at 720p and 4K alike. Only the glyphs the text uses are built (plus Latin-1).
// Fonts: DejaVu Serif Italic for labels (the look of TeX's math italic), DejaVu Sans for
// captions, its bold for titles, DejaVu Sans Mono for the readout (Debian fonts-dejavu-core and
// fonts-dejavu-extra, from their fixed system paths; nothing in a scene names a font file).
#include <imgui.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace rotviz {

enum class FontRole { label, label_script, title, caption, mono, mono_bold, ui };
inline constexpr int kFontRoles = 7;

/// Pixel sizes for an image `height` pixels high: fractions of the height (labels 3.8%,
/// their sub/superscripts 70% of that, title 3.3%, caption 2.7%, readout 2.1%, the viewer's
/// controls 2.4%), at least 9 px.
float font_pixels(FontRole role, int height);

/// The font file of `role` (a fixed system path: the one the atlas reads).
std::string font_file(FontRole role);

class FontAtlas {
 public:
  FontAtlas();
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  /// Makes the atlas hold every glyph of `texts` at the sizes for `height`, rebuilding and
  /// uploading it only when the height changes or a glyph is missing. Throws RenderError when a
  /// font file is missing (naming the Debian package).
  void prepare(int height, const std::vector<std::string>& texts);

  ImFont* font(FontRole role) const { return fonts_[static_cast<int>(role)]; }
  ImFontAtlas* atlas() { return atlas_.get(); }

 private:
  void build();

  std::unique_ptr<ImFontAtlas> atlas_;
  ImFont* fonts_[kFontRoles] = {};
  ImVector<ImWchar> ranges_;  // must outlive the build
  std::set<ImWchar> glyphs_;  // beyond Latin-1
  int height_ = 0;
  struct Texture;  // the atlas's GL texture (font_atlas.cpp); null until the first build
  std::unique_ptr<Texture> texture_;
};

}  // namespace rotviz

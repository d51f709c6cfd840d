#pragma once
// The FreeType face of a figure font: the file the PNG's text is drawn with, and the ratio that
// turns the PNG's font size (the height from ascender to descender, FreeType's "real
// dimension" request that the atlas makes) into the em size that SVG and PDF set.
#include "render/font_atlas.hpp"

#include <memory>

typedef struct FT_LibraryRec_* FT_Library;
typedef struct FT_FaceRec_* FT_Face;

namespace rotviz {

class FontFaces {
 public:
  /// Throws OutputError when a font file cannot be read.
  FontFaces();
  ~FontFaces();
  FontFaces(const FontFaces&) = delete;
  FontFaces& operator=(const FontFaces&) = delete;

  FT_Face face(FontRole role);
  /// em / (ascender − descender) of `role`'s font.
  double em_per_height(FontRole role);

 private:
  FT_Library library_ = nullptr;
  FT_Face faces_[kFontRoles] = {};
};

/// The CSS family, style and weight of `role`'s font (DejaVu Serif italic for labels, ...), and
/// the fallbacks after it for a reader without DejaVu (its ancestor Bitstream Vera, a common
/// face of the same kind, the generic family), for an SVG's font-family list.
struct CssFont {
  const char* family;
  const char* style;
  const char* weight;
  const char* fallbacks;
};
CssFont css_font(FontRole role);

}  // namespace rotviz

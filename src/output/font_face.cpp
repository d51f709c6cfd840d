#include "output/font_face.hpp"

#include "output/output_error.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

namespace rotviz {

FontFaces::FontFaces() {
  if (FT_Init_FreeType(&library_) != 0) throw OutputError("FreeType could not be initialised");
}

FontFaces::~FontFaces() {
  for (FT_Face f : faces_) {
    if (f) FT_Done_Face(f);
  }
  FT_Done_FreeType(library_);
}

FT_Face FontFaces::face(FontRole role) {
  FT_Face& f = faces_[static_cast<int>(role)];
  if (!f) {
    const std::string path = font_file(role);
    if (FT_New_Face(library_, path.c_str(), 0, &f) != 0) {
      f = nullptr;
      throw OutputError("font " + path + " could not be read");
    }
  }
  return f;
}

double FontFaces::em_per_height(FontRole role) {
  const FT_Face f = face(role);
  return static_cast<double>(f->units_per_EM) / static_cast<double>(f->ascender - f->descender);
}

CssFont css_font(FontRole role) {
  constexpr const char* kSans = "'Bitstream Vera Sans', Verdana, Arial, sans-serif";
  constexpr const char* kMono = "'Bitstream Vera Sans Mono', Menlo, Consolas, monospace";
  switch (role) {
    case FontRole::label:
    case FontRole::label_script:
      return {"DejaVu Serif", "italic", "normal",
              "'Bitstream Vera Serif', 'Times New Roman', serif"};
    case FontRole::title:
      return {"DejaVu Sans", "normal", "bold", kSans};
    case FontRole::mono:
      return {"DejaVu Sans Mono", "normal", "normal", kMono};
    case FontRole::mono_bold:
      return {"DejaVu Sans Mono", "normal", "bold", kMono};
    case FontRole::caption:
    case FontRole::ui:
      break;
  }
  return {"DejaVu Sans", "normal", "normal", kSans};
}

}  // namespace rotviz

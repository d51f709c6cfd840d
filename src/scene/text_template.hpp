#pragma once
// Text with values filled in per frame, for titles, captions and labels:
//   "θ = {theta / deg:.1f}°, {90 - abs(theta / deg):.1f}° from gimbal lock, {sequence}"
// A `{...}` holds an expression (evaluated with the frame's variables) with an optional
// `:.Nf` (N decimals, 0..6); without it a number is printed with up to 3 decimals, trailing
// zeros dropped, and −0 as 0. A `{name}` naming a choice parameter is that choice's text.
// `{{` and `}}` are literal braces.
#include "scene/expression.hpp"
#include "scene/parameter.hpp"

#include <string>
#include <vector>

namespace rotviz::scene {

class TextTemplate {
 public:
  TextTemplate() = default;
  /// Parses `text`; throws SceneError naming `where` for an unclosed brace, an empty or bad
  /// expression or a bad format.
  static TextTemplate parse(const std::string& text, const std::string& where);

  /// The text for one frame. Throws SceneError when an expression cannot be evaluated.
  std::string format(const Variables& variables, const ParameterSet& params) const;
  bool empty() const { return pieces_.empty(); }

 private:
  struct Piece {
    std::string literal;  // the text before the field (the whole text for a trailing piece)
    bool has_field = false;
    std::string name;     // the field's source text, for a choice parameter
    Expression field;
    int decimals = -1;    // -1: shortest of up to 3
  };
  std::vector<Piece> pieces_;
};

/// `value` with `decimals` decimals, or (decimals < 0) up to 3 with trailing zeros dropped;
/// never "-0".
std::string format_number(double value, int decimals);

}  // namespace rotviz::scene

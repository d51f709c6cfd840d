#pragma once
// What made a figure, recorded in its PNG as an iTXt chunk, so that
// `rotviz render --from-png FIG.png` renders the same pixels again.
#include "figure/figure.hpp"
#include "output/png.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rotviz {

/// The resolutions --dpi takes (pHYs holds whole pixels per metre).
inline constexpr double kMinDpi = 1;
inline constexpr double kMaxDpi = 100000;

/// The PNG text keyword of the record.
inline constexpr const char* kFigureRecordKeyword = "rotviz:scene";

/// The arguments of `rotviz render` for one figure, with the scene itself instead of its name.
struct FigureRecord {
  std::string scene;   // the scene's JSON text, self-contained (a preset's as it was then)
  std::string origin;  // where it came from: a preset's name, or the file (render_command.cpp)
  std::vector<std::string> assignments;  // --set name=value, in order
  bool degrees = false;
  std::optional<int> frame;  // one frame; or
  std::string strip;         // --strip F1,F2,...
  std::string size;          // WIDTHxHEIGHT
  bool transparent = false;
  int supersample = 1;
  double dpi = 0;
};

/// The record as one line of JSON: {"scene": {...}, "origin": …, "set": […], "degrees": …,
/// "frame": N or "strip": "…", "size": "WxH", "transparent": …, "supersample": K, "dpi": D}.
/// Precondition: `scene` is valid JSON (it was parsed as the scene).
std::string to_json(const FigureRecord& record);

/// The record of `figure` showing `frame` (nullopt: a sheet or strip, whose frames `strip` lists
/// when it is a strip).
FigureRecord figure_record(const Figure& figure, std::optional<int> frame,
                           const std::string& strip);
/// A figure's PNG metadata: the software, the scene's title, the resolution, and the record of
/// what made it unless too large for a PNG reader's text limit (figure_recordable).
PngWriteOptions figure_png_options(const Figure& figure, std::optional<int> frame,
                                   const std::string& strip);

/// Reads the record from a PNG file. Throws OutputError for an unreadable PNG or one without
/// the record, SceneError for a malformed record (naming the field).
FigureRecord read_figure_record(const std::string& png_path);
/// The record among the text chunks of the PNG `png_path` (read_figure_record after reading the
/// file; the fuzz target png_record feeds it). Throws as read_figure_record.
FigureRecord figure_record_of(const PngText& text, const std::string& png_path);

}  // namespace rotviz

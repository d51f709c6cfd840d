#include "figure/figure_record.hpp"

#include "figure/output_directory.hpp"
#include "output/downsample.hpp"
#include "output/output_error.hpp"
#include "output/png.hpp"
#include "scene/evaluate.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace rotviz {
namespace {

using nlohmann::json;

// j[key], which must satisfy `is` (e.g. &json::is_string); `what` names the expected type.
const json& field(const json& j, const char* key, const std::string& where,
                  bool (json::*is)() const noexcept, const char* what) {
  const json& v = scene::require(j, key, where);
  if (!(v.*is)()) {
    throw scene::SceneError(where + "." + key + ": expected " + what + ", got " + v.type_name());
  }
  return v;
}

// A whole number in [lo, hi].
int whole(const json& j, const char* key, const std::string& where, int lo, int hi) {
  const json& v = field(j, key, where, &json::is_number_integer, "a whole number");
  const long long n = v.get<long long>();
  if (n < lo || n > hi) {
    throw scene::SceneError(where + "." + key + ": " + std::to_string(n) + " is outside [" +
                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(n);
}

// The scene as a record holds it: its source, with each data track's log written in as its
// samples (scene::samples_block), so that the record replays without the log it was read from (a
// file beside the scene, --data, an array from Python) and draws the same pixels.
std::string recorded_scene(const scene::SceneDescription& d) {
  const auto& rotations = d.timeline.rotation_tracks;
  if (std::none_of(rotations.begin(), rotations.end(),
                   [](const scene::RotationTrack& r) { return r.data; }))
    return d.source;
  json j = json::parse(d.source);  // parsed before within the scene's limits
  for (json& t : j["timeline"]["tracks"]) {
    if (!t.contains("rotation") || !t.contains("data")) continue;
    for (const scene::RotationTrack& r : rotations) {
      if (r.data && r.name == t["rotation"]) t["data"] = scene::samples_block(*r.data);
    }
  }
  return j.dump();
}

// The record as PNG text, or empty when it is too large for a PNG reader's text limit.
std::string record_text(const FigureRecord& record) {
  std::string text = to_json(record);
  return text.size() + 64 > kMaxPngTextBytes ? std::string() : text;
}

}  // namespace

FigureRecord figure_record(const Figure& figure, std::optional<int> frame,
                           const std::string& strip) {
  return {recorded_scene(figure.scene),
          figure.source.origin,
          figure.source.assignments,
          figure.source.degrees,
          frame,
          strip,
          std::to_string(figure.size.width) + "x" + std::to_string(figure.size.height),
          figure.transparent,
          figure.supersample,
          figure.dpi};
}

PngWriteOptions figure_png_options(const Figure& figure, std::optional<int> frame,
                                   const std::string& strip) {
  PngWriteOptions png = still_png_options(figure.scene);
  png.dpi = figure.dpi;
  std::string text = record_text(figure_record(figure, frame, strip));
  if (!text.empty()) png.text.emplace_back(kFigureRecordKeyword, std::move(text));
  return png;
}

bool figure_recordable(const Figure& figure) {
  return !record_text(figure_record(figure, 0, "")).empty();
}

std::string to_json(const FigureRecord& r) {
  json j;
  j["scene"] = scene::parse_json_text(r.scene, r.origin);
  j["origin"] = r.origin;
  j["set"] = r.assignments;
  j["degrees"] = r.degrees;
  if (r.frame) {
    j["frame"] = *r.frame;
  } else {
    j["strip"] = r.strip;
  }
  j["size"] = r.size;
  j["transparent"] = r.transparent;
  j["supersample"] = r.supersample;
  j["dpi"] = r.dpi;
  return j.dump();
}

FigureRecord read_figure_record(const std::string& png_path) {
  return figure_record_of(load_png(png_path).text, png_path);
}

FigureRecord figure_record_of(const PngText& text, const std::string& png_path) {
  const std::string where = png_path + ": " + kFigureRecordKeyword;
  const auto it = std::find_if(text.begin(), text.end(),
                               [](const auto& t) { return t.first == kFigureRecordKeyword; });
  if (it == text.end()) {
    throw OutputError("'" + png_path + "' has no " + kFigureRecordKeyword +
                      " text chunk; only figures written by `rotviz render` (one frame or a "
                      "strip) carry the scene that made them");
  }
  // The record holds the scene one level down: the scene's own limit plus one.
  const json j = scene::parse_json_text(it->second, where, scene::kMaxJsonDepth + 1);
  scene::check_keys(j, where,
                    {"scene", "origin", "set", "degrees", "frame", "strip", "size", "transparent",
                     "supersample", "dpi"});
  FigureRecord r;
  r.scene = scene::require(j, "scene", where).dump();
  r.origin = field(j, "origin", where, &json::is_string, "a string").get<std::string>();
  const json& set = scene::require(j, "set", where);
  if (!set.is_array()) throw scene::SceneError(where + ".set: expected a list of name=value");
  for (const json& a : set) {
    if (!a.is_string()) throw scene::SceneError(where + ".set: expected a list of name=value");
    r.assignments.push_back(a.get<std::string>());
  }
  r.degrees = field(j, "degrees", where, &json::is_boolean, "true or false").get<bool>();
  if (j.contains("frame") == j.contains("strip")) {
    throw scene::SceneError(where + ": expected one of \"frame\" and \"strip\"");
  }
  if (j.contains("frame")) {
    r.frame = whole(j, "frame", where, 0, scene::kMaxFrames - 1);
  } else {
    r.strip = field(j, "strip", where, &json::is_string, "a string").get<std::string>();
  }
  r.size = field(j, "size", where, &json::is_string, "a string").get<std::string>();
  r.transparent = field(j, "transparent", where, &json::is_boolean, "true or false").get<bool>();
  r.supersample = whole(j, "supersample", where, 1, kMaxSupersample);
  r.dpi = field(j, "dpi", where, &json::is_number, "a number").get<double>();
  if (!(r.dpi >= kMinDpi && r.dpi <= kMaxDpi)) {
    throw scene::SceneError(where + ".dpi: expected a number in [1, 100000]");
  }
  return r;
}

}  // namespace rotviz

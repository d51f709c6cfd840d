#include "scene/saved_scene.hpp"

#include "scene/json_field.hpp"

#include <nlohmann/json.hpp>

namespace rotviz::scene {
namespace {

nlohmann::ordered_json to_json(const ParameterValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;  // angles in radians
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  const Eigen::Vector3d& x = std::get<Eigen::Vector3d>(v);
  return nlohmann::ordered_json::array({x.x(), x.y(), x.z()});
}

}  // namespace

std::string with_values(const std::string& source, const ParameterSet& params) {
  nlohmann::ordered_json j = parse_json_text<nlohmann::ordered_json>(source, "the scene");
  if (j.contains("parameters")) {
    for (auto& p : j["parameters"]) p["default"] = to_json(params.get(p["name"].get<std::string>()));
  }
  auto& camera = j["camera"];
  camera["projection"] = params.text("camera.projection");
  for (const char* key : {"azimuth", "elevation", "distance", "fov", "target"}) {
    camera[key] = to_json(params.get(std::string("camera.") + key));
  }
  j["labels"] = std::get<bool>(params.get("labels"));
  j["show_title"] = std::get<bool>(params.get("title"));
  if (j.contains("readout")) j["readout"]["show"] = std::get<bool>(params.get("readout"));
  return j.dump(2) + "\n";
}

}  // namespace rotviz::scene

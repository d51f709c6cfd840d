#include "scene/readout.hpp"

#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/text_template.hpp"
#include "so3/axis_angle.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"

#include <nlohmann/json.hpp>

namespace rotviz::scene {
namespace {

// A number with a typographic minus and room for one, so columns line up in a mono font.
std::string number(double v, int decimals) {
  const std::string s = format_number(v, decimals);
  return s[0] == '-' ? "\u2212" + s.substr(1) : " " + s;
}

std::string degrees(double radians) {
  std::string s = number(radians * 180.0 / so3::kPi, 1);
  if (s[0] == ' ') s.erase(0, 1);
  return s + "°";
}

// A tuple "(a, b, c)" of numbers with 3 decimals.
std::string tuple(std::initializer_list<double> values) {
  std::string out = "(";
  for (double v : values) {
    std::string s = number(v, 3);
    if (s[0] == ' ') s.erase(0, 1);
    out += (out.size() > 1 ? ", " : "") + s;
  }
  return out + ")";
}
std::string triple(const Eigen::Vector3d& v) { return tuple({v.x(), v.y(), v.z()}); }

std::string angle_triple(const Eigen::Vector3d& a) {
  return "(" + degrees(a.x()) + ", " + degrees(a.y()) + ", " + degrees(a.z()) + ")";
}

}  // namespace

const FieldTable& readout_fields() {
  static const FieldTable t{
      "readout",
      "a rotation drawn in all five coordinate systems (matrix, Euler angles, axis-angle, "
      "rotation vector, quaternion)",
      {Field("rotation", FieldKind::rotation, "the rotation shown").needed(),
       Field("sequence", FieldKind::sequence, "the Euler sequence shown").defaults("ZYZ"),
       Field("show", FieldKind::flag, "the default of the parameter `readout`").defaults("true"),
       Field("distance", FieldKind::flag,
             "a line with the middle angle's distance to its singular value")
           .defaults("false")}};
  return t;
}

ReadoutSpec parse_readout(const nlohmann::json& j, const std::string& where,
                          const RotationLookup& rotations) {
  readout_fields().check(j, where);
  ReadoutSpec r;
  r.rotation = RotationSpec::parse(require(j, "rotation", where), where + ".rotation", rotations);
  if (j.contains("sequence")) {
    if (!j["sequence"].is_string()) throw SceneError(where + ".sequence: expected a string");
    r.sequence = j["sequence"].get<std::string>();
    if (r.sequence.empty() || r.sequence[0] != '$') {
      try {
        so3::parse_sequence(r.sequence);
      } catch (const so3::InputError& e) {
        throw SceneError(where + ".sequence: " + e.what());
      }
    }
  }
  if (j.contains("show")) {
    if (!j["show"].is_boolean()) throw SceneError(where + ".show: expected true or false");
    r.show = j["show"].get<bool>();
  }
  if (j.contains("distance")) {
    if (!j["distance"].is_boolean()) throw SceneError(where + ".distance: expected true or false");
    r.distance = j["distance"].get<bool>();
  }
  return r;
}

Readout make_readout(const Eigen::Matrix3d& R, const so3::Sequence& seq, bool distance) {
  Readout out;
  out.lines.push_back("Rotation matrix R");
  for (int i = 0; i < 3; ++i) {
    out.lines.push_back("  [" + number(R(i, 0), 3) + " " + number(R(i, 1), 3) + " " +
                        number(R(i, 2), 3) + " ]");
  }
  const so3::EulerSolution e = so3::matrix_to_euler(R, seq);
  out.lines.push_back("Euler " + seq.name() + "  (φ, θ, ψ) = " + angle_triple(e.canonical));
  if (e.alternate) {
    out.lines.push_back("  other branch  " + angle_triple(*e.alternate));
  } else if (e.family) {
    const char* op = e.family->combination == so3::Combination::FirstPlusThird ? "+" : "−";
    out.lines.push_back(std::string("  any φ, ψ with φ ") + op + " ψ = " + degrees(e.family->value));
  }
  if (distance) out.lines.push_back("  θ from singular  " + degrees(e.distance_to_singularity));
  const so3::Quaternion q = so3::canonical(so3::from_matrix(R));
  const so3::AxisAngle aa = so3::to_axis_angle(q);
  if (aa.axis) {
    out.lines.push_back(std::string("Axis-angle  u = ") + (aa.alternate_axis ? "±" : "") +
                        triple(*aa.axis) + ", φ = " + degrees(aa.angle));
  } else {
    out.lines.push_back("Axis-angle  φ = 0°, any axis u");
  }
  out.lines.push_back("Rotation vector  φu = " + triple(so3::log(R)));
  out.lines.push_back("Quaternion  (w, x, y, z) = " + tuple({q.w, q.x, q.y, q.z}));
  if (e.singular) {
    out.warning = "Gimbal lock: θ is singular, only φ " +
                  std::string(e.family && e.family->combination == so3::Combination::FirstMinusThird
                                  ? "−"
                                  : "+") +
                  " ψ is determined";
  } else if (e.distance_to_singularity < kReadoutWarnWithin) {
    out.warning = "Near gimbal lock: θ is " + degrees(e.distance_to_singularity) +
                  " from its singular value";
  }
  return out;
}

}  // namespace rotviz::scene

#include "app/convert/convert_rotation.hpp"

#include "scene/user_text.hpp"
#include "so3/axis_angle.hpp"
#include "so3/exp_log.hpp"
#include "so3/so3.hpp"

#include <charconv>
#include <cmath>

namespace rotviz::convert {

using so3::InputError;
using so3::Matrix3;
using so3::Vector3;

namespace {

// How a JSON line (or --from matrix) asks for the nearest rotation of a matrix that is none.
constexpr std::string_view kProjectRemedy = "; add \"project\": true to use the nearest rotation";

std::string num(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  return std::string(buf, res.ptr);
}

// A number that must be finite; `what` names it in the message ("quat[2]").
double finite(const JsonValue& v, const std::string& what) {
  if (v.type != JsonValue::Type::Number)
    throw InputError(what + " must be a number, got " + std::string(describe(v.type)));
  if (std::isnan(v.number)) throw InputError(what + " is NaN; every value must be finite");
  if (std::isinf(v.number))
    throw InputError(what + " is infinite (" + std::string(v.raw) +
                     "); every value must be finite");
  return v.number;
}

// An array of exactly n finite numbers.
void numbers(const JsonValue& v, size_t n, const std::string& what, double* out) {
  if (v.type != JsonValue::Type::Array || v.items.size() != n) {
    std::string got = v.type == JsonValue::Type::Array
                          ? "an array of " + std::to_string(v.items.size())
                          : std::string(describe(v.type));
    throw InputError(what + " must be an array of " + std::to_string(n) + " numbers, got " + got);
  }
  for (size_t k = 0; k < n; ++k) {
    const JsonValue& item = v.items[k];
    // The name ("quat[2]") is built only for a message.
    out[k] = item.type == JsonValue::Type::Number && std::isfinite(item.number)
                 ? item.number
                 : finite(item, what + "[" + std::to_string(k) + "]");
  }
}

void only_keys(const JsonValue& obj, const std::string& what,
               std::initializer_list<std::string_view> keys) {
  for (const auto& m : obj.members) {
    bool ok = false;
    for (std::string_view k : keys) ok = ok || m.first == k;
    if (!ok) {
      std::string msg = "unknown key \"" + scene::printable_text(m.first, scene::kQuotedChars) +
                        "\" in " + what + "; expected";
      for (std::string_view k : keys) msg += " \"" + std::string(k) + "\"";
      throw InputError(msg);
    }
  }
}

void append_vec(std::string& out, const double* v, int n) {
  out += '[';
  for (int k = 0; k < n; ++k) {
    if (k) out += ',';
    append_number(out, v[k]);
  }
  out += ']';
}

void append_vec3(std::string& out, const Vector3& v) {
  append_vec(out, v.data(), 3);
}

Vector3 angles_out(const Vector3& a, const Options& opt) {
  return {from_radians(a[0], opt), from_radians(a[1], opt), from_radians(a[2], opt)};
}

Vector3 rotvec_out(const Rotation& rot, const Options& opt) {
  const Vector3 r = so3::to_rotvec(rot.q);
  if (!opt.degrees) return r;
  return so3::clamp_norm(angles_out(r, opt), 180.0);
}

}  // namespace

Request parse_kinds(std::string_view list) {
  try {
    return so3::parse_kinds(list);
  } catch (const InputError& e) {
    throw UsageError(std::string("--to: ") + e.what());
  }
}

Rotation rotation_from_line(const JsonValue& line, const Options& opt) {
  if (line.type != JsonValue::Type::Object)
    throw InputError("a line must be a JSON object, got " + std::string(describe(line.type)));
  only_keys(line, "the line", {"matrix", "quat", "rotvec", "axis_angle", "euler", "id", "project"});
  const JsonValue* found = nullptr;
  std::string found_key;
  for (const auto& m : line.members) {
    if (m.first == "id" || m.first == "project") continue;
    if (found)
      throw InputError("the line has both \"" + found_key + "\" and \"" + m.first +
                       "\"; give exactly one rotation");
    found = &m.second;
    found_key = m.first;
  }
  if (!found)
    throw InputError(
        "the line has no rotation; give one of \"matrix\", \"quat\", \"rotvec\", \"axis_angle\", "
        "\"euler\"");
  bool project = false;
  if (const JsonValue* p = line.find("project")) {
    if (p->type != JsonValue::Type::Bool)
      throw InputError("\"project\" must be true or false, got " + std::string(describe(p->type)));
    project = p->boolean;
  }
  const JsonValue& v = *found;
  if (found_key == "quat") {
    double c[4];
    numbers(v, 4, "quat", c);
    return rotation_from_quat(c);
  }
  if (found_key == "rotvec") {
    double c[3];
    numbers(v, 3, "rotvec", c);
    const Vector3 r(to_radians(c[0], opt), to_radians(c[1], opt), to_radians(c[2], opt));
    return so3::rotation_from_rotvec(r);
  }
  if (found_key == "matrix") {
    if (v.type != JsonValue::Type::Array || v.items.size() != 3)
      throw InputError(
          "matrix must be 3 rows of 3 numbers, [[r11,r12,r13],[r21,r22,r23],[r31,r32,r33]], got " +
          (v.type == JsonValue::Type::Array ? "an array of " + std::to_string(v.items.size())
                                            : std::string(describe(v.type))));
    Matrix3 M;
    for (int r = 0; r < 3; ++r) {
      double row[3];
      numbers(v.items[r], 3, "matrix[" + std::to_string(r) + "]", row);
      for (int c = 0; c < 3; ++c) M(r, c) = row[c];
    }
    return so3::rotation_from_matrix(M, project, kProjectRemedy);
  }
  if (found_key == "axis_angle") {
    if (v.type != JsonValue::Type::Object)
      throw InputError("axis_angle must be an object {\"axis\": [x,y,z], \"angle\": a}, got " +
                       std::string(describe(v.type)));
    only_keys(v, "axis_angle", {"axis", "angle"});
    const JsonValue* axis = v.find("axis");
    const JsonValue* angle = v.find("angle");
    if (!axis || !angle) throw InputError("axis_angle needs both \"axis\" and \"angle\"");
    double u[3];
    numbers(*axis, 3, "axis_angle.axis", u);
    const double a = to_radians(finite(*angle, "axis_angle.angle"), opt);
    return so3::rotation_from_axis_angle(Vector3(u[0], u[1], u[2]), a);
  }
  // euler
  if (v.type != JsonValue::Type::Object)
    throw InputError("euler must be an object {\"seq\": \"ZYZ\", \"angles\": [a,b,c]}, got " +
                     std::string(describe(v.type)));
  only_keys(v, "euler", {"seq", "angles"});
  const JsonValue* seq = v.find("seq");
  const JsonValue* angles = v.find("angles");
  if (!seq || !angles) throw InputError("euler needs both \"seq\" and \"angles\"");
  if (seq->type != JsonValue::Type::String)
    throw InputError("euler.seq must be a string such as \"ZYZ\", got " +
                     std::string(describe(seq->type)));
  const so3::Sequence s = so3::parse_sequence(seq->string);
  double a[3];
  numbers(*angles, 3, "euler.angles", a);
  return so3::rotation_from_euler(
      Vector3(to_radians(a[0], opt), to_radians(a[1], opt), to_radians(a[2], opt)), s);
}

Rotation rotation_from_quat(const double (&c)[4]) {
  return so3::rotation_from_quaternion({c[0], c[1], c[2], c[3]});
}

Rotation rotation_from_values(std::string_view from, const std::vector<double>& values,
                              const Options& opt) {
  auto need = [&](size_t n, const char* what) {
    if (values.size() != n)
      throw UsageError("--from " + std::string(from) + " takes " + std::to_string(n) + " values (" +
                       what + "), got " + std::to_string(values.size()));
  };
  for (size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      throw InputError("value " + std::to_string(k + 1) + " is " +
                       (std::isnan(values[k]) ? "NaN" : "infinite") +
                       "; every value must be finite");
  if (from == "matrix") {
    need(9, "r11 r12 r13 r21 r22 r23 r31 r32 r33");
    Matrix3 M;
    for (int k = 0; k < 9; ++k) M(k / 3, k % 3) = values[k];
    return so3::rotation_from_matrix(M, false, kProjectRemedy);
  }
  if (from == "quat") {
    need(4, "w x y z");
    return so3::rotation_from_quaternion({values[0], values[1], values[2], values[3]});
  }
  if (from == "rotvec") {
    need(3, "x y z");
    const Vector3 r(to_radians(values[0], opt), to_radians(values[1], opt),
                    to_radians(values[2], opt));
    return so3::rotation_from_rotvec(r);
  }
  if (from == "axis-angle") {
    need(4, "axis x y z, then the angle");
    return so3::rotation_from_axis_angle(Vector3(values[0], values[1], values[2]),
                                         to_radians(values[3], opt));
  }
  if (from.substr(0, 6) == "euler:") {
    so3::Sequence s;
    try {
      s = so3::parse_sequence(from.substr(6));
    } catch (const InputError& e) {
      throw UsageError(std::string("--from: ") + e.what());
    }
    need(3, "the three angles in the order of the letters");
    return so3::rotation_from_euler(
        Vector3(to_radians(values[0], opt), to_radians(values[1], opt), to_radians(values[2], opt)),
        s);
  }
  throw UsageError("--from: unknown kind \"" + std::string(from) + "\"; valid kinds are " +
                   std::string(so3::kValidKinds));
}

void append_json_members(std::string& out, const Rotation& rot, const Request& req,
                         const Options& opt) {
  bool first = true;
  auto key = [&](const char* k) {
    if (!first) out += ',';
    first = false;
    out += k;
  };
  for (Kind kind : req.kinds) {
    switch (kind) {
      case Kind::Matrix: {
        key("\"matrix\":[");
        for (int r = 0; r < 3; ++r) {
          if (r) out += ',';
          const double row[3] = {rot.R(r, 0), rot.R(r, 1), rot.R(r, 2)};
          append_vec(out, row, 3);
        }
        out += ']';
        break;
      }
      case Kind::Quat: {
        key("\"quat\":");
        const double c[4] = {rot.q.w, rot.q.x, rot.q.y, rot.q.z};
        append_vec(out, c, 4);
        break;
      }
      case Kind::Rotvec:
        key("\"rotvec\":");
        append_vec3(out, rotvec_out(rot, opt));
        break;
      case Kind::AxisAngle: {
        const so3::AxisAngle aa = so3::to_axis_angle(rot.q);
        key("\"axis_angle\":{\"axis\":");
        if (aa.axis)
          append_vec3(out, *aa.axis);
        else
          out += "null";
        out += ",\"angle\":";
        append_number(out, from_radians(aa.angle, opt));
        out += ",\"alternate_axis\":";
        if (aa.alternate_axis)
          append_vec3(out, *aa.alternate_axis);
        else
          out += "null";
        out += '}';
        break;
      }
      case Kind::Euler: {
        key("\"euler\":{");
        bool first_seq = true;
        for (const so3::Sequence& s : req.sequences) {
          const so3::EulerSolution sol = so3::matrix_to_euler(rot.R, s, opt.tolerance);
          if (!first_seq) out += ',';
          first_seq = false;
          append_string(out, s.name());
          out += ":{\"angles\":";
          append_vec3(out, angles_out(sol.canonical, opt));
          out += ",\"alternate\":";
          if (sol.alternate)
            append_vec3(out, angles_out(*sol.alternate, opt));
          else
            out += "null";
          out += sol.singular ? ",\"singular\":true" : ",\"singular\":false";
          out += ",\"family\":";
          if (sol.family) {
            out += "{\"combination\":";
            append_string(out, so3::name(sol.family->combination));
            out += ",\"value\":";
            append_number(out, from_radians(sol.family->value, opt));
            out += '}';
          } else {
            out += "null";
          }
          out += ",\"distance_to_singularity\":";
          append_number(out, from_radians(sol.distance_to_singularity, opt));
          out += '}';
        }
        out += '}';
        break;
      }
    }
  }
}

std::string format_for_person(const Rotation& rot, const Request& req, const Options& opt) {
  const std::string unit = opt.degrees ? " deg" : " rad";
  auto vec = [](const Vector3& v) {
    return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
  };
  std::string out;
  for (Kind kind : req.kinds) {
    switch (kind) {
      case Kind::Matrix:
        out += "matrix       " + vec(rot.R.row(0).transpose()) + "\n";
        out += "             " + vec(rot.R.row(1).transpose()) + "\n";
        out += "             " + vec(rot.R.row(2).transpose()) + "\n";
        break;
      case Kind::Quat:
        out += "quat         [w, x, y, z] = [" + num(rot.q.w) + ", " + num(rot.q.x) + ", " +
               num(rot.q.y) + ", " + num(rot.q.z) + "]  (-q is the same rotation)\n";
        break;
      case Kind::Rotvec: {
        const Vector3 r = rotvec_out(rot, opt);
        out += "rotvec       " + vec(r) + unit + "  (|r| = " + num(r.norm()) + unit + ")\n";
        break;
      }
      case Kind::AxisAngle: {
        const so3::AxisAngle aa = so3::to_axis_angle(rot.q);
        out += "axis-angle   angle " + num(from_radians(aa.angle, opt)) + unit;
        if (!aa.axis)
          out += ", no unique axis at angle 0\n";
        else
          out += ", axis " + vec(*aa.axis) +
                 (aa.alternate_axis ? " or " + vec(*aa.alternate_axis) + " (angle pi)" : "") + "\n";
        break;
      }
      case Kind::Euler:
        for (const so3::Sequence& s : req.sequences) {
          const so3::EulerSolution sol = so3::matrix_to_euler(rot.R, s, opt.tolerance);
          const std::string label = "euler:" + s.name();
          out += label + std::string(13 - label.size(), ' ') + vec(angles_out(sol.canonical, opt)) +
                 unit;
          if (sol.alternate)
            out += ", alternate " + vec(angles_out(*sol.alternate, opt)) + "\n";
          else
            out += "\n";
          out += "             distance to singularity " +
                 num(from_radians(sol.distance_to_singularity, opt)) + unit;
          if (sol.singular) {
            out += ": SINGULAR (gimbal lock), only " +
                   std::string(so3::name(sol.family->combination)) + " = " +
                   num(from_radians(sol.family->value, opt)) + unit +
                   " is fixed; third angle set to 0";
          }
          out += "\n";
        }
        break;
    }
  }
  return out;
}

}  // namespace rotviz::convert

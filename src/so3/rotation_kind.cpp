#include "so3/rotation_kind.hpp"

#include "so3/axis_angle.hpp"
#include "so3/error.hpp"

#include <algorithm>
#include <charconv>
#include <string>

namespace rotviz::so3 {

namespace {

// The shortest text that reads back as v.
std::string number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  return std::string(buf, res.ptr);
}

Rotation from_unit(const Quaternion& q) {
  const Quaternion c = canonical(q);
  return {c, to_matrix(c)};
}

}  // namespace

KindList parse_kinds(std::string_view list) {
  KindList out;
  auto add = [&out](Kind k) {
    if (std::find(out.kinds.begin(), out.kinds.end(), k) == out.kinds.end()) out.kinds.push_back(k);
  };
  size_t start = 0;
  for (;;) {
    const size_t comma = list.find(',', start);
    const std::string_view item = list.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (item == "matrix") {
      add(Kind::Matrix);
    } else if (item == "quat") {
      add(Kind::Quat);
    } else if (item == "rotvec") {
      add(Kind::Rotvec);
    } else if (item == "axis-angle") {
      add(Kind::AxisAngle);
    } else if (item.substr(0, 6) == "euler:") {
      const Sequence s = parse_sequence(item.substr(6));
      add(Kind::Euler);
      if (std::find(out.sequences.begin(), out.sequences.end(), s) == out.sequences.end())
        out.sequences.push_back(s);
    } else if (item == "euler") {
      throw InputError("\"euler\" needs a sequence, e.g. euler:ZYZ or euler:xyz");
    } else {
      throw InputError("unknown kind \"" + std::string(item) + "\"; valid kinds are " +
                       std::string(kValidKinds));
    }
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

Rotation rotation_from_quaternion(const Quaternion& q) {
  return from_unit(normalize(q));
}

Rotation rotation_from_matrix(const Matrix3& M, bool project_to_nearest, std::string_view remedy) {
  if (project_to_nearest) {
    if (M.isZero(0.0)) throw InputError("matrix is zero; it has no nearest rotation");
    const Matrix3 R = project(M);
    return {from_matrix(R), R};
  }
  const RotationCheck c = check(M);
  if (!c.is_rotation)
    throw InputError("matrix is not a rotation: ||R^T R - I||_F = " +
                     number(c.orthogonality_error) + ", det = " + number(c.determinant) +
                     " (needs ||R^T R - I||_F <= 1e-06 and det > 0" + std::string(remedy) + ")");
  const Matrix3 R = orthonormalize(M);
  return {from_matrix(R), R};
}

Rotation rotation_from_rotvec(const Vector3& r) {
  return from_unit(from_rotvec_input(r));
}

Rotation rotation_from_axis_angle(const Vector3& axis, double angle) {
  return from_unit(from_axis_angle_input(axis, angle));
}

Rotation rotation_from_euler(const Vector3& angles, const Sequence& seq) {
  const Matrix3 R = euler_to_matrix(angles, seq);
  return {from_matrix(R), R};
}

}  // namespace rotviz::so3

#pragma once
// The five kinds a rotation is written in (lecture, "Representations of SO(3)"): a matrix, a unit
// quaternion, a rotation vector, an axis and an angle, the Euler angles of a sequence. One rotation
// read from any kind becomes the pair every output is computed from (a canonical quaternion and its
// matrix); `rotviz convert` and the Python module's `convert` both go through these functions, so
// they give the same numbers.
#include "so3/euler.hpp"
#include "so3/quaternion.hpp"

#include <string_view>
#include <vector>

namespace rotviz::so3 {

enum class Kind { Matrix, Quat, Rotvec, AxisAngle, Euler };

/// A list of kinds such as "matrix,quat,euler:ZYZ,euler:xyz": the kinds in the order given
/// (duplicates dropped) and, for Kind::Euler, the sequences in the order given.
struct KindList {
  std::vector<Kind> kinds;
  std::vector<Sequence> sequences;
};

/// The valid kinds, for messages.
inline constexpr std::string_view kValidKinds =
    "matrix, quat, rotvec, axis-angle, euler:SEQ (e.g. euler:ZYZ, euler:xyz)";

/// Parse a comma-separated list of kinds. Throws InputError naming the bad item and the valid kinds
/// (or the 24 valid sequences).
KindList parse_kinds(std::string_view list);

/// A rotation in the two forms every output is computed from: a unit quaternion with w >= 0 and
/// its orthonormal matrix.
struct Rotation {
  Quaternion q;
  Matrix3 R;
};

/// From a quaternion of any non-zero finite norm (normalized, sign made canonical). Throws
/// InputError for norm 0. Precondition: finite components.
Rotation rotation_from_quaternion(const Quaternion& q);

/// From a matrix. With project = false it must be a rotation within so3::check's tolerance
/// (||M^T M - I||_F <= 1e-6, det > 0; then orthonormalized), else InputError saying so and ending
/// with `remedy` (the caller's way to ask for the nearest rotation, e.g. "; add \"project\": true
/// to use the nearest rotation"); with project = true the nearest rotation (so3::project),
/// InputError for the zero matrix.
Rotation rotation_from_matrix(const Matrix3& M, bool project, std::string_view remedy);

/// From a rotation vector of any finite length (|r| > pi wraps); InputError as
/// from_rotvec_input.
Rotation rotation_from_rotvec(const Vector3& r);

/// From an axis (any non-zero length) and an angle (any finite value); InputError as
/// from_axis_angle_input.
Rotation rotation_from_axis_angle(const Vector3& axis, double angle);

/// From Euler angles (radians, in the order of the letters) of a sequence.
Rotation rotation_from_euler(const Vector3& angles, const Sequence& seq);

}  // namespace rotviz::so3

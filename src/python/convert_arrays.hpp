#pragma once
// Conversions of many rotations at once, between flat arrays of doubles (the Python module's
// `rotviz.convert` on NumPy arrays). Each row goes through the same so3 functions as one line of
// `rotviz convert` (so3/rotation_kind.hpp), so the numbers are the same; no Python here.
#include "so3/rotation_kind.hpp"

#include <cstddef>
#include <string_view>
#include <vector>

namespace rotviz::python {

/// One kind with its Euler sequence (for so3::Kind::Euler).
struct ArrayKind {
  so3::Kind kind = so3::Kind::Quat;
  so3::Sequence sequence;
};

/// "matrix", "quat", "rotvec", "axis-angle" or "euler:SEQ". Throws so3::InputError (the valid
/// kinds) for anything else or for a list.
ArrayKind parse_array_kind(std::string_view name);

/// Doubles a row of `kind` holds: matrix 9 (row-major), quat 4, rotvec 3, axis-angle 4 (the axis,
/// then the angle), euler 3 (the angles in the order of the letters).
std::size_t row_width(const ArrayKind& kind);

/// How a conversion reads and writes.
struct ArrayOptions {
  /// Quaternions read and written as [w, x, y, z] (rotviz, the lecture) or, when false, as
  /// [x, y, z, w] (scipy).
  bool read_scalar_first = true;
  bool write_scalar_first = true;
  /// A matrix that is no rotation becomes the nearest one (else it is an error).
  bool project = false;
};

/// Converts `rows` rotations from `in` (rows × row_width(from) doubles) into each kind of `to`,
/// writing `out[k]` (rows × row_width(to[k]) doubles). Outputs, as `rotviz convert` writes them:
/// the canonical quaternion (w >= 0), its matrix, the rotation vector (|r| <= pi), the axis-angle
/// (angle in [0, pi]; at angle 0 the axis is [0, 0, 0]), the canonical Euler angles. Throws
/// so3::InputError "rotation I: ..." for the first row that is no rotation (NaN, a zero
/// quaternion, a matrix that is no rotation); rows before it are written, later ones not.
/// Precondition: to.size() == out.size(), each buffer of the stated size.
void convert_rows(const double* in, std::size_t rows, const ArrayKind& from,
                  const std::vector<ArrayKind>& to, const std::vector<double*>& out,
                  const ArrayOptions& options);

}  // namespace rotviz::python

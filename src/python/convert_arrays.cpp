#include "python/convert_arrays.hpp"

#include "so3/axis_angle.hpp"
#include "so3/error.hpp"

#include <cmath>
#include <string>

namespace rotviz::python {

namespace {

using so3::Kind;
using so3::Matrix3;
using so3::Rotation;
using so3::Vector3;

// How `rotviz.convert` asks for the nearest rotation of a matrix that is none.
constexpr std::string_view kProjectRemedy = "; pass project=True to use the nearest rotation";

void check_finite(const double* v, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(v[k]))
      throw so3::InputError(std::string("value ") + std::to_string(k) + " is " +
                            (std::isnan(v[k]) ? "NaN" : "infinite") +
                            "; every value must be finite");
}

Rotation read_row(const double* v, const ArrayKind& from, const ArrayOptions& o) {
  check_finite(v, row_width(from));
  switch (from.kind) {
    case Kind::Matrix: {
      Matrix3 M;
      for (int k = 0; k < 9; ++k) M(k / 3, k % 3) = v[k];
      return so3::rotation_from_matrix(M, o.project, kProjectRemedy);
    }
    case Kind::Quat:
      return o.read_scalar_first ? so3::rotation_from_quaternion({v[0], v[1], v[2], v[3]})
                                 : so3::rotation_from_quaternion({v[3], v[0], v[1], v[2]});
    case Kind::Rotvec:
      return so3::rotation_from_rotvec({v[0], v[1], v[2]});
    case Kind::AxisAngle:
      return so3::rotation_from_axis_angle({v[0], v[1], v[2]}, v[3]);
    case Kind::Euler:
      return so3::rotation_from_euler({v[0], v[1], v[2]}, from.sequence);
  }
  return {};
}

void write_row(const Rotation& rot, const ArrayKind& to, const ArrayOptions& o, double* v) {
  switch (to.kind) {
    case Kind::Matrix:
      for (int k = 0; k < 9; ++k) v[k] = rot.R(k / 3, k % 3);
      return;
    case Kind::Quat: {
      const so3::Quaternion& q = rot.q;
      const double wxyz[4] = {q.w, q.x, q.y, q.z}, xyzw[4] = {q.x, q.y, q.z, q.w};
      const double* c = o.write_scalar_first ? wxyz : xyzw;
      for (int k = 0; k < 4; ++k) v[k] = c[k];
      return;
    }
    case Kind::Rotvec: {
      const Vector3 r = so3::to_rotvec(rot.q);
      for (int k = 0; k < 3; ++k) v[k] = r[k];
      return;
    }
    case Kind::AxisAngle: {
      const so3::AxisAngle aa = so3::to_axis_angle(rot.q);
      const Vector3 u = aa.axis.value_or(Vector3::Zero());
      for (int k = 0; k < 3; ++k) v[k] = u[k];
      v[3] = aa.angle;
      return;
    }
    case Kind::Euler: {
      const Vector3 a = so3::matrix_to_euler(rot.R, to.sequence).canonical;
      for (int k = 0; k < 3; ++k) v[k] = a[k];
      return;
    }
  }
}

}  // namespace

ArrayKind parse_array_kind(std::string_view name) {
  const so3::KindList list = so3::parse_kinds(name);
  if (list.kinds.size() != 1 || list.sequences.size() > 1 || name.find(',') != name.npos)
    throw so3::InputError("\"" + std::string(name) +
                          "\" is a list; give one kind: " + std::string(so3::kValidKinds));
  ArrayKind k{list.kinds.front(), {}};
  if (!list.sequences.empty()) k.sequence = list.sequences.front();
  return k;
}

std::size_t row_width(const ArrayKind& kind) {
  switch (kind.kind) {
    case Kind::Matrix:
      return 9;
    case Kind::Quat:
      return 4;
    case Kind::Rotvec:
      return 3;
    case Kind::AxisAngle:
      return 4;
    case Kind::Euler:
      return 3;
  }
  return 0;
}

void convert_rows(const double* in, std::size_t rows, const ArrayKind& from,
                  const std::vector<ArrayKind>& to, const std::vector<double*>& out,
                  const ArrayOptions& options) {
  const std::size_t width = row_width(from);
  std::vector<std::size_t> widths;
  for (const ArrayKind& k : to) widths.push_back(row_width(k));
  for (std::size_t i = 0; i < rows; ++i) {
    Rotation rot;
    try {
      rot = read_row(in + i * width, from, options);
    } catch (const so3::InputError& e) {
      throw so3::InputError("rotation " + std::to_string(i) + ": " + e.what());
    }
    for (std::size_t k = 0; k < to.size(); ++k)
      write_row(rot, to[k], options, out[k] + i * widths[k]);
  }
}

}  // namespace rotviz::python

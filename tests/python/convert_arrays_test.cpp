// The Python module's array conversions without Python: each row as so3 converts it, errors naming
// the row, quaternion orders.
#include "python/convert_arrays.hpp"

#include "so3/error.hpp"
#include "so3/quaternion.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace rotviz::python {
namespace {

std::vector<double> random_quats(std::size_t n) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  std::vector<double> q(4 * n);
  for (double& c : q) c = normal(rng);
  return q;
}

TEST(PythonArrays, EachRowIsConvertedAsSo3ConvertsIt) {
  const std::size_t n = 100;
  const std::vector<double> q = random_quats(n);
  const ArrayKind zyz = parse_array_kind("euler:ZYZ");
  std::vector<double> angles(3 * n), matrices(9 * n);
  convert_rows(q.data(), n, parse_array_kind("quat"), {zyz, parse_array_kind("matrix")},
               {angles.data(), matrices.data()}, {});
  for (std::size_t i = 0; i < n; ++i) {
    const so3::Rotation r =
        so3::rotation_from_quaternion({q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]});
    const so3::Vector3 a = so3::matrix_to_euler(r.R, zyz.sequence).canonical;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(angles[3 * i + k], a[k]);
    for (int k = 0; k < 9; ++k) EXPECT_EQ(matrices[9 * i + k], r.R(k / 3, k % 3));
  }
}

TEST(PythonArrays, QuaternionOrderIsReadAndWrittenAsAsked) {
  const double wxyz[4] = {0.5, 0.5, -0.5, 0.5};
  const double xyzw[4] = {0.5, -0.5, 0.5, 0.5};
  const ArrayKind quat = parse_array_kind("quat");
  double out[4];
  convert_rows(xyzw, 1, quat, {quat}, {out}, {/*read_scalar_first=*/false, true, false});
  for (int k = 0; k < 4; ++k) EXPECT_EQ(out[k], wxyz[k]);
  convert_rows(wxyz, 1, quat, {quat}, {out}, {true, /*write_scalar_first=*/false, false});
  for (int k = 0; k < 4; ++k) EXPECT_EQ(out[k], xyzw[k]);
}

TEST(PythonArrays, TheFirstBadRowIsNamed) {
  std::vector<double> q = random_quats(4);
  q[8] = q[9] = q[10] = q[11] = 0.0;  // row 2: norm 0
  std::vector<double> out(9 * 4, -7.0);
  try {
    convert_rows(q.data(), 4, parse_array_kind("quat"), {parse_array_kind("matrix")}, {out.data()},
                 {});
    FAIL() << "a zero quaternion was converted";
  } catch (const so3::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("rotation 2: quaternion [0, 0, 0, 0] has norm 0", 0), 0u)
        << e.what();
  }
  EXPECT_NE(out[9], -7.0);      // row 1 was written
  EXPECT_EQ(out[9 * 3], -7.0);  // row 3 was not
}

TEST(PythonArrays, KindsAreOneAtATime) {
  EXPECT_THROW(parse_array_kind("quat,matrix"), so3::InputError);
  EXPECT_THROW(parse_array_kind("euler"), so3::InputError);
  EXPECT_THROW(parse_array_kind("euler:ZZY"), so3::InputError);
  EXPECT_EQ(row_width(parse_array_kind("axis-angle")), 4u);
  EXPECT_EQ(row_width(parse_array_kind("matrix")), 9u);
}

}  // namespace
}  // namespace rotviz::python

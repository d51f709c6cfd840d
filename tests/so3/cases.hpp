#pragma once
// Test inputs shared by the so3 tests, in manif's layout: every property runs over identity,
// tiny, random and near-pi rotations, plus the adversarial sets of issue 3 item 7.
#include "so3/so3.hpp"

#include <random>
#include <string>
#include <vector>

namespace rotviz::so3::testing {

struct NamedRotvec {
  std::string label;
  Vector3 rotvec;  // u * phi
};

/// Angles 0, 1e-15 ... 1e-6 (each decade), and the named thresholds of the library +- a bit.
std::vector<double> small_angles();
/// pi - 1e-15 ... pi - 1e-6 (each decade), and pi exactly.
std::vector<double> near_pi_angles();
/// A few unit axes: coordinate axes (both signs), diagonals, and random ones.
std::vector<Vector3> test_axes(std::mt19937_64& rng, int n_random);
/// Rotation vectors over identity, tiny, random, near-pi and pi, with labels for failures.
std::vector<NamedRotvec> rotvec_cases(std::mt19937_64& rng, int n_random);
/// Axis-aligned rotations by multiples of 90 degrees (the 24 rotations of the cube, plus the
/// 90-degree multiples about each axis), as matrices with exact 0/+-1 entries.
std::vector<Matrix3> cube_rotations();

/// ||R^T R - I||_F of a produced matrix.
double orthonormality_error(const Matrix3& R);

}  // namespace rotviz::so3::testing

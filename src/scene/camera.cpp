#include "scene/camera.hpp"

#include <Eigen/Geometry>

#include <cassert>
#include <cmath>

namespace rotviz::scene {

Eigen::Vector3d Camera::eye() const {
  const double ce = std::cos(elevation);
  return target +
         distance * Eigen::Vector3d(ce * std::cos(azimuth), ce * std::sin(azimuth),
                                    std::sin(elevation));
}

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d back = (e - target).normalized();  // camera +z
  // Right = up × back with world z up; at |elevation| → π/2 fall back to the azimuth direction.
  Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(back);
  if (right.norm() < 1e-9) right = Eigen::Vector3d(-std::sin(azimuth), std::cos(azimuth), 0.0);
  right.normalize();
  const Eigen::Vector3d up = back.cross(right);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = right.transpose();
  v.block<1, 3>(1, 0) = up.transpose();
  v.block<1, 3>(2, 0) = back.transpose();
  v.block<3, 1>(0, 3) = -v.block<3, 3>(0, 0) * e;
  return v;
}

Eigen::Matrix4d Camera::projection_matrix(double aspect) const {
  assert(aspect > 0 && "aspect ratio must be positive");
  // Depth range: the scene lives within a few units of the target.
  const double near_plane = std::max(1e-3, distance * 0.05);
  const double far_plane = distance * 4.0 + 10.0;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double half_h = std::tan(fov_y / 2);
  if (projection == Projection::perspective) {
    p(0, 0) = 1.0 / (aspect * half_h);
    p(1, 1) = 1.0 / half_h;
    p(2, 2) = -(far_plane + near_plane) / (far_plane - near_plane);
    p(2, 3) = -2.0 * far_plane * near_plane / (far_plane - near_plane);
    p(3, 2) = -1.0;
  } else {
    const double h = distance * half_h;
    p(0, 0) = 1.0 / (aspect * h);
    p(1, 1) = 1.0 / h;
    p(2, 2) = -2.0 / (far_plane - near_plane);
    p(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
    p(3, 3) = 1.0;
  }
  return p;
}

}  // namespace rotviz::scene

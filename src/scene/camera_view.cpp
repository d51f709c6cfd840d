#include "scene/camera_view.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace rotviz::scene {

CameraView::CameraView(const Camera& camera, int width, int height,
                       const Eigen::Vector2d& lens_shift)
    : view_(camera.view()),
      projection_(camera.projection_matrix(static_cast<double>(width) / height)),
      perspective_(camera.projection == Projection::perspective),
      eye_(camera.eye()),
      back_(view_.block<1, 3>(2, 0).transpose()),
      width_(width),
      height_(height) {
  assert(width >= 1 && height >= 1 && "a camera view needs an image of at least one pixel");
  if (perspective_) {
    projection_(0, 2) -= lens_shift.x();
    projection_(1, 2) -= lens_shift.y();
  } else {
    projection_(0, 3) += lens_shift.x();
    projection_(1, 3) += lens_shift.y();
  }
  view_projection_ = projection_ * view_;
  inverse_view_projection_ = view_projection_.inverse();
}

void CameraView::ray(const Eigen::Vector2d& at, Eigen::Vector3d& near, Eigen::Vector3d& far) const {
  const double x = 2 * at.x() / width_ - 1, y = 1 - 2 * at.y() / height_;
  near = (inverse_view_projection_ * Eigen::Vector4d(x, y, -1, 1)).hnormalized();
  far = (inverse_view_projection_ * Eigen::Vector4d(x, y, 1, 1)).hnormalized();
}

bool CameraView::ndc(const Eigen::Vector3d& p, Eigen::Vector3d& out) const {
  const Eigen::Vector4d c = view_projection_ * p.homogeneous();
  if (!c.allFinite() || c.w() <= 1e-9) return false;  // not a number, or at or behind the eye
  out = Eigen::Vector3d(c.x() / c.w(), c.y() / c.w(), c.z() / c.w());
  return true;
}

bool CameraView::project(const Eigen::Vector3d& p, Eigen::Vector2d& at) const {
  Eigen::Vector3d n;
  if (!ndc(p, n)) return false;
  at = Eigen::Vector2d((n.x() * 0.5 + 0.5) * width_, (0.5 - n.y() * 0.5) * height_);
  return true;
}

double CameraView::depth_distance(float d) const {
  if (d >= 1.0f) return std::numeric_limits<double>::infinity();
  const double z = 2.0 * d - 1.0;
  return perspective_ ? projection_(2, 3) / (z + projection_(2, 2))
                      : -(z - projection_(2, 3)) / projection_(2, 2);
}

double CameraView::pixels_per_unit(double dist) const {
  return 0.5 * height_ * projection_(1, 1) / (perspective_ ? std::max(dist, 1e-9) : 1.0);
}

double CameraView::pixel_radius(const Eigen::Vector3d& center, double radius) const {
  const double w = perspective_ ? std::max(distance(center) - radius, 1e-6) : 1.0;
  return radius * 0.5 * height_ * projection_(1, 1) / w;
}

Eigen::Vector3d CameraView::towards_viewer(const Eigen::Vector3d& p) const {
  return perspective_ ? Eigen::Vector3d((eye_ - p).normalized()) : back_;
}

bool CameraView::sphere_hides(const Eigen::Vector3d& center, double radius,
                              const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = towards_viewer(p);
  const Eigen::Vector3d m = p - center;
  const double b = d.dot(m);
  const double c0 = m.squaredNorm() - radius * radius;
  const double disc = b * b - c0;
  if (disc <= 0) return false;
  const double reach = perspective_ ? (eye_ - p).norm() : std::numeric_limits<double>::infinity();
  return -b + std::sqrt(disc) > 1e-6 * radius && -b - std::sqrt(disc) < reach;
}

}  // namespace rotviz::scene

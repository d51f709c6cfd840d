#pragma once
// The camera's geometry on an image of width × height pixels, in one place for every back end:
// where a world point lands (the raster renderer's bounds, the text overlay's anchors, the label
// layout's capsules, the vector back end's display list), how far it lies along the view axis,
// the distance of a window depth, and whether a sphere hides a point from the viewer. No GL.
#include "scene/camera.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rotviz::scene {

class CameraView {
 public:
  /// `camera` on a width × height image, the projection moved by `lens_shift` in normalised
  /// device coordinates (x_ndc += s_x, y_ndc += s_y: the figure centred beside a readout panel
  /// or above a table). Orthographic: P₀₃ += s_x, P₁₃ += s_y; perspective (w = −z_eye):
  /// P₀₂ −= s_x, P₁₂ −= s_y. Rows 2 and 3 (depth and w) do not depend on the shift.
  /// Precondition: width, height ≥ 1.
  CameraView(const Camera& camera, int width, int height,
             const Eigen::Vector2d& lens_shift = Eigen::Vector2d::Zero());
  /// The default camera on a 1 × 1 image.
  CameraView() : CameraView(Camera{}, 1, 1) {}

  /// The pixel position of `p`, row 0 at the top: ((x_ndc + 1) / 2 · width, (1 − y_ndc) / 2 ·
  /// height), ndc = (VP p)_xyz / (VP p)_w. False, and `at` untouched, when VP p is not finite
  /// (a NaN or an infinite coordinate) or w ≤ 1e-9 (at or behind the eye: no image).
  bool project(const Eigen::Vector3d& p, Eigen::Vector2d& at) const;
  /// The ray of the pixel position `at` (project()'s inverse): the world points `near` and `far`
  /// where it meets the near and the far plane, (VP)⁻¹ (x_ndc, y_ndc, ∓1, 1) divided by its w,
  /// with x_ndc = 2 x / width − 1, y_ndc = 1 − 2 y / height. Every point near + t (far − near)
  /// projects to `at`, nearer the viewer for smaller t.
  void ray(const Eigen::Vector2d& at, Eigen::Vector3d& near, Eigen::Vector3d& far) const;
  /// Normalised device coordinates of `p` (x, y in [−1, 1] on the image, y up; z in [−1, 1]
  /// between the near and far planes), with the same false cases as project().
  bool ndc(const Eigen::Vector3d& p, Eigen::Vector3d& out) const;

  /// Distance of `p` in front of the eye along the view axis: −z_eye (negative behind it).
  double distance(const Eigen::Vector3d& p) const { return -(view_ * p.homogeneous()).z(); }
  /// The distance −z_eye of window depth `d` in [0, 1], infinite for 1 (the cleared depth):
  /// z_ndc = 2d − 1; perspective z_ndc = (P₂₂ z_e + P₂₃) / (−z_e), so z_e = −P₂₃ / (z_ndc + P₂₂);
  /// orthographic z_ndc = P₂₂ z_e + P₂₃.
  double depth_distance(float d) const;
  /// Pixels per world unit across the view axis at distance `dist`: (height / 2) · P₁₁ / w with
  /// w = dist (perspective, at least 1e-9) or 1 (orthographic).
  double pixels_per_unit(double dist) const;
  /// The radius in pixels of a ball of `radius` about `center` as the renderer draws it: at its
  /// nearest distance, −z_eye(center) − radius (at least 1e-6), in perspective.
  double pixel_radius(const Eigen::Vector3d& center, double radius) const;

  /// Unit vector from `p` towards the viewer: to the eye (perspective), or the camera's back
  /// axis, the view matrix's third row (orthographic).
  Eigen::Vector3d towards_viewer(const Eigen::Vector3d& p) const;
  /// The camera's right axis in world space (the view matrix's first row): a world length r at p
  /// covers about |P(p + r right) − P(p)| pixels across the screen.
  Eigen::Vector3d right() const { return view_.block<1, 3>(0, 0).transpose(); }
  /// `p` in camera space (the eye at the origin looking down −z), and a direction there and back.
  Eigen::Vector3d camera_point(const Eigen::Vector3d& p) const {
    return (view_ * p.homogeneous()).head<3>();
  }
  Eigen::Vector3d camera_direction(const Eigen::Vector3d& d) const {
    return view_.topLeftCorner<3, 3>() * d;
  }
  Eigen::Vector3d world_direction(const Eigen::Vector3d& d) const {
    return view_.topLeftCorner<3, 3>().transpose() * d;
  }

  /// Whether the sphere (`center`, `radius`) lies between the viewer and `p`: the ray
  /// p + τ d (d = towards_viewer(p)) meets |x − c| = r, τ² + 2 b τ + c₀ = 0 with b = d·(p − c)
  /// and c₀ = |p − c|² − r², at a far root −b + √(b² − c₀) beyond 1e-6 r (so that a point on the
  /// surface facing the viewer is not hidden by its own sphere) and a near root −b − √(b² − c₀)
  /// before the eye (perspective: |E − p|; a point behind the eye is not hidden). A tangent ray
  /// (b² − c₀ ≤ 0) does not hide.
  bool sphere_hides(const Eigen::Vector3d& center, double radius, const Eigen::Vector3d& p) const;

  /// The same view and projection on an image of another size (the text overlay lays labels out
  /// on the image scaled to a fixed height: docs/text.md). Precondition: width, height ≥ 1, in
  /// about the same proportion as this view's.
  CameraView resized(int width, int height) const {
    CameraView v = *this;
    v.width_ = width;
    v.height_ = height;
    return v;
  }

  const Eigen::Matrix4d& view() const { return view_; }
  /// The projection, lens shift included.
  const Eigen::Matrix4d& projection() const { return projection_; }
  /// projection · view: world to clip space.
  const Eigen::Matrix4d& view_projection() const { return view_projection_; }
  bool perspective() const { return perspective_; }
  const Eigen::Vector3d& eye() const { return eye_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Eigen::Matrix4d view_, projection_, view_projection_, inverse_view_projection_;
  bool perspective_;
  Eigen::Vector3d eye_, back_;
  int width_, height_;
};

}  // namespace rotviz::scene

#pragma once
// An orbit camera about a target in the right-handed, z-up world (no GL).
#include <Eigen/Core>

namespace rotviz::scene {

enum class Projection { perspective, orthographic };

struct Camera {
  Projection projection = Projection::perspective;
  double azimuth = 0.0;    // radians, about world z, from +x towards +y
  double elevation = 0.0;  // radians above the xy plane, in (−π/2, π/2)
  double distance = 5.0;   // from target to eye, > 0
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double fov_y = 0.5;  // radians, vertical field of view; the orthographic view frames the same
                       // height at the target: half height = distance · tan(fov_y / 2)

  /// eye = target + distance · (cos el cos az, cos el sin az, sin el).
  Eigen::Vector3d eye() const;
  /// World → camera (OpenGL convention: camera looks down −z, y up on screen).
  Eigen::Matrix4d view() const;
  /// Camera → clip space, depth mapped to [−1, 1]. Precondition: aspect > 0.
  Eigen::Matrix4d projection_matrix(double aspect) const;
};

}  // namespace rotviz::scene

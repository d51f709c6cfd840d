// The orbit camera: rigid view, eye placement, z-up azimuth/elevation, projections.
#include "scene/camera.hpp"
#include "so3/eigen_matchers.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace rotviz::scene {
namespace {

Camera camera(double azimuth, double elevation, double distance, const Eigen::Vector3d& target,
              Projection projection = Projection::perspective) {
  Camera c;
  c.azimuth = azimuth;
  c.elevation = elevation;
  c.distance = distance;
  c.target = target;
  c.projection = projection;
  c.fov_y = 0.6;
  return c;
}

// A spread of orbit positions, including the steep and the negative ones.
std::vector<Camera> cameras() {
  std::vector<Camera> out;
  for (double az : {0.0, 0.7, M_PI / 2, 2.5, -2.0}) {
    for (double el : {0.0, 0.4, -0.9, 1.55, -1.55}) {
      for (double d : {0.5, 6.0, 40.0}) {
        out.push_back(camera(az, el, d, Eigen::Vector3d(0.3, -1.0, 2.0)));
      }
    }
  }
  return out;
}

// Normalized device coordinates of a world point.
Eigen::Vector3d ndc(const Camera& c, const Eigen::Vector3d& p, double aspect) {
  const Eigen::Vector4d clip = c.projection_matrix(aspect) * c.view() * p.homogeneous();
  return clip.head<3>() / clip.w();
}

TEST(Camera, EyeIsAtTheDistanceFromTheTarget) {
  for (const Camera& c : cameras()) {
    EXPECT_NEAR((c.eye() - c.target).norm(), c.distance, 1e-12 * c.distance);
  }
}

TEST(Camera, AzimuthAndElevationConventions) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  // Azimuth about world z, from +x towards +y; elevation above the xy plane (z up).
  EXPECT_EIGEN_NEAR(camera(0, 0, 2, o).eye(), Eigen::Vector3d(2, 0, 0), 1e-15);
  EXPECT_EIGEN_NEAR(camera(M_PI / 2, 0, 2, o).eye(), Eigen::Vector3d(0, 2, 0), 1e-15);
  EXPECT_EIGEN_NEAR(camera(M_PI, 0, 2, o).eye(), Eigen::Vector3d(-2, 0, 0), 1e-15);
  EXPECT_EIGEN_NEAR(camera(0, M_PI / 6, 2, o).eye(), Eigen::Vector3d(std::sqrt(3.0), 0, 1), 1e-15);
  EXPECT_EIGEN_NEAR(camera(M_PI / 4, -M_PI / 4, 2, o).eye(), Eigen::Vector3d(1, 1, -std::sqrt(2.0)),
                    1e-15);
  EXPECT_EIGEN_NEAR(camera(0, 0, 3, Eigen::Vector3d(1, 2, 3)).eye(), Eigen::Vector3d(4, 2, 3),
                    1e-15);
}

TEST(Camera, ViewIsRigid) {
  for (const Camera& c : cameras()) {
    const Eigen::Matrix4d v = c.view();
    const Eigen::Matrix3d r = v.topLeftCorner<3, 3>();
    EXPECT_EIGEN_NEAR(r * r.transpose(), Eigen::Matrix3d::Identity(), 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);  // a rotation, not a reflection
    EXPECT_EIGEN_NEAR(v.row(3), Eigen::RowVector4d(0, 0, 0, 1), 0);
    ASSERT_TRUE(v.allFinite());
  }
}

TEST(Camera, ViewLooksFromTheEyeDownMinusZ) {
  for (const Camera& c : cameras()) {
    const Eigen::Matrix4d v = c.view();
    EXPECT_EIGEN_NEAR((v * c.eye().homogeneous()).head<3>(), Eigen::Vector3d::Zero(),
                      1e-12 * (1 + c.distance));
    EXPECT_EIGEN_NEAR((v * c.target.homogeneous()).head<3>(), Eigen::Vector3d(0, 0, -c.distance),
                      1e-12 * (1 + c.distance));
  }
}

TEST(Camera, WorldZIsUpOnScreenWithoutRoll) {
  for (const Camera& c : cameras()) {
    const Eigen::Matrix3d r = c.view().topLeftCorner<3, 3>();
    EXPECT_NEAR(r.row(0).z(), 0.0, 1e-12);               // screen x (right) is horizontal
    EXPECT_GT((r * Eigen::Vector3d::UnitZ()).y(), 0.0);  // world up is up on screen
  }
  // From +x looking at the origin, +y is on the right (right-handed, z up).
  const Camera c = camera(0, 0, 5, Eigen::Vector3d::Zero());
  EXPECT_GT(ndc(c, Eigen::Vector3d(0, 1, 0), 1.0).x(), 0.0);
  EXPECT_GT(ndc(c, Eigen::Vector3d(0, 0, 1), 1.0).y(), 0.0);
  // From +y, +x is on the left.
  EXPECT_LT(ndc(camera(M_PI / 2, 0, 5, Eigen::Vector3d::Zero()), Eigen::Vector3d(1, 0, 0), 1.0).x(),
            0.0);
}

TEST(Camera, ViewStaysRigidStraightDown) {
  // At the poles the up × back construction degenerates; the view must still be a rotation.
  for (double el : {M_PI / 2, -M_PI / 2, M_PI / 2 - 1e-12}) {
    const Eigen::Matrix4d v = camera(0.4, el, 3, Eigen::Vector3d::Zero()).view();
    ASSERT_TRUE(v.allFinite()) << el;
    const Eigen::Matrix3d r = v.topLeftCorner<3, 3>();
    EXPECT_EIGEN_NEAR(r * r.transpose(), Eigen::Matrix3d::Identity(), 1e-9);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-9);
  }
}

TEST(Camera, TargetProjectsToTheImageCentre) {
  for (Camera c : cameras()) {
    for (Projection p : {Projection::perspective, Projection::orthographic}) {
      c.projection = p;
      for (double aspect : {1.0, 16.0 / 9.0, 0.5}) {
        const Eigen::Vector3d n = ndc(c, c.target, aspect);
        EXPECT_NEAR(n.x(), 0.0, 1e-12);
        EXPECT_NEAR(n.y(), 0.0, 1e-12);
        EXPECT_GT(n.z(), -1.0);  // inside the depth range
        EXPECT_LT(n.z(), 1.0);
      }
    }
  }
}

TEST(Camera, OrthographicFramesTheSameHeightAtTheTarget) {
  for (Camera c : cameras()) {
    const Eigen::Matrix3d r = c.view().topLeftCorner<3, 3>();
    const Eigen::Vector3d right = r.row(0).transpose(), up = r.row(1).transpose();
    const double half_height = c.distance * std::tan(c.fov_y / 2);
    const double aspect = 1.5;
    for (Projection p : {Projection::perspective, Projection::orthographic}) {
      c.projection = p;
      // The top edge and the right edge of the image, in the plane of the target.
      EXPECT_NEAR(ndc(c, c.target + half_height * up, aspect).y(), 1.0, 1e-9);
      EXPECT_NEAR(ndc(c, c.target - half_height * up, aspect).y(), -1.0, 1e-9);
      EXPECT_NEAR(ndc(c, c.target + aspect * half_height * right, aspect).x(), 1.0, 1e-9);
    }
  }
}

TEST(Camera, PerspectiveShrinksWithDistanceOrthographicDoesNot) {
  Camera c = camera(0.3, 0.2, 6, Eigen::Vector3d::Zero());
  const Eigen::Matrix3d r = c.view().topLeftCorner<3, 3>();
  const Eigen::Vector3d up = r.row(1).transpose(), back = r.row(2).transpose();
  const Eigen::Vector3d near_point = up + back, far_point = up - back;  // 1 closer, 1 farther
  EXPECT_GT(ndc(c, near_point, 1).y(), ndc(c, far_point, 1).y());
  c.projection = Projection::orthographic;
  EXPECT_NEAR(ndc(c, near_point, 1).y(), ndc(c, far_point, 1).y(), 1e-12);
}

TEST(Camera, DepthOrderIsPreserved) {
  for (Camera c : cameras()) {
    const Eigen::Vector3d back = c.view().topLeftCorner<3, 3>().row(2).transpose();
    for (Projection p : {Projection::perspective, Projection::orthographic}) {
      c.projection = p;
      // A scene within 2 units of the target is inside the depth range, nearer is smaller.
      const double reach = std::min(2.0, 0.9 * c.distance);
      const double z_near = ndc(c, c.target + reach * back, 1).z();
      const double z_mid = ndc(c, c.target, 1).z();
      const double z_far = ndc(c, c.target - 2.0 * back, 1).z();
      EXPECT_LT(z_near, z_mid);
      EXPECT_LT(z_mid, z_far);
      EXPECT_GT(z_near, -1.0);
      EXPECT_LT(z_far, 1.0);
    }
  }
}

}  // namespace
}  // namespace rotviz::scene

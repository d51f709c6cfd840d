// The camera's geometry on an image (scene/camera_view.hpp): projection against a pinhole
// derived by hand, the lens shift, depth and its inverse, pixel sizes, the cases with no image
// (behind the eye, not a number), and the ray-sphere occlusion at its thresholds.
#include "scene/camera_view.hpp"
#include "so3/eigen_matchers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rotviz::scene {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The hand-derived case: the eye on +x at distance 4 looking at the origin (azimuth 0,
// elevation 0), so camera right = world +y, camera up = world +z, and the distance along the
// view axis of p is 4 − p_x. fov_y = 2 atan(1/2): tan(fov_y / 2) = 1/2. On a 400 × 200 image
// the focal length is f = (200 / 2) / (1/2) = 200 pixels, so a pinhole puts p at
// (200 + f p_y / (4 − p_x), 100 − f p_z / (4 − p_x)).
Camera pinhole(Projection projection = Projection::perspective) {
  Camera c;
  c.projection = projection;
  c.azimuth = 0;
  c.elevation = 0;
  c.distance = 4;
  c.target = Eigen::Vector3d::Zero();
  c.fov_y = 2 * std::atan(0.5);
  return c;
}

Eigen::Vector2d pixel(const CameraView& v, const Eigen::Vector3d& p) {
  Eigen::Vector2d at(kNaN, kNaN);
  EXPECT_TRUE(v.project(p, at)) << p.transpose();
  return at;
}

TEST(CameraView, PerspectiveIsThePinhole) {
  const CameraView v(pinhole(), 400, 200);
  EXPECT_EIGEN_NEAR(pixel(v, {0, 0, 0}), Eigen::Vector2d(200, 100), 1e-12);
  EXPECT_EIGEN_NEAR(pixel(v, {0, 1, 0.5}), Eigen::Vector2d(250, 75), 1e-12);
  EXPECT_EIGEN_NEAR(pixel(v, {1, 1, 0.5}), Eigen::Vector2d(200 + 200.0 / 3, 100 - 100.0 / 3),
                    1e-12);
  EXPECT_EIGEN_NEAR(pixel(v, {-4, -2, -1}), Eigen::Vector2d(200 - 50, 100 + 25), 1e-12);
  EXPECT_NEAR(v.distance({1, 1, 0.5}), 3, 1e-15);
  EXPECT_NEAR(v.distance({5, 0, 0}), -1, 1e-15);  // behind the eye: negative
  EXPECT_NEAR(v.pixels_per_unit(4), 50, 1e-12);   // f / 4
  EXPECT_NEAR(v.pixels_per_unit(0), 200 / 1e-9, 1e-3);
  // A ball of radius 1 at the target, drawn at its nearest distance 3: 200 / 3 pixels.
  EXPECT_NEAR(v.pixel_radius({0, 0, 0}, 1), 200.0 / 3, 1e-12);
  EXPECT_EIGEN_NEAR(v.eye(), Eigen::Vector3d(4, 0, 0), 1e-15);
  EXPECT_EIGEN_NEAR(v.right(), Eigen::Vector3d(0, 1, 0), 1e-15);
  EXPECT_EIGEN_NEAR(v.towards_viewer({0, 3, 0}), Eigen::Vector3d(4, -3, 0) / 5, 1e-15);
}

// Orthographic: the half height at the target is 4 · 1/2 = 2 world units on 100 pixels, so
// p lands at (200 + 50 p_y, 100 − 50 p_z) at any distance.
TEST(CameraView, OrthographicKeepsTheScaleOfTheTarget) {
  const CameraView v(pinhole(Projection::orthographic), 400, 200);
  EXPECT_EIGEN_NEAR(pixel(v, {0, 1, 0.5}), Eigen::Vector2d(250, 75), 1e-12);
  EXPECT_EIGEN_NEAR(pixel(v, {1, 1, 0.5}), Eigen::Vector2d(250, 75), 1e-12);
  EXPECT_EIGEN_NEAR(pixel(v, {-20, -2, -1}), Eigen::Vector2d(100, 150), 1e-12);
  EXPECT_NEAR(v.pixels_per_unit(4), 50, 1e-12);
  EXPECT_NEAR(v.pixels_per_unit(1e-3), 50, 1e-12);
  EXPECT_NEAR(v.pixel_radius({3, 0, 0}, 1), 50, 1e-12);
  EXPECT_EIGEN_NEAR(v.towards_viewer({0, 3, 0}), Eigen::Vector3d(1, 0, 0), 1e-15);
}

// A lens shift s moves every point by s_x · width / 2 to the right and s_y · height / 2 up.
TEST(CameraView, LensShiftMovesTheImage) {
  for (Projection p : {Projection::perspective, Projection::orthographic}) {
    const CameraView plain(pinhole(p), 400, 200);
    const CameraView shifted(pinhole(p), 400, 200, Eigen::Vector2d(0.1, -0.2));
    for (const Eigen::Vector3d& q :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0.5), Eigen::Vector3d(-3, -1, 2)}) {
      EXPECT_EIGEN_NEAR(pixel(shifted, q), pixel(plain, q) + Eigen::Vector2d(20, 20), 1e-12);
      EXPECT_EQ(shifted.distance(q), plain.distance(q));
    }
    EXPECT_EQ(shifted.pixels_per_unit(3), plain.pixels_per_unit(3));
    EXPECT_EQ(shifted.depth_distance(0.5f), plain.depth_distance(0.5f));
    EXPECT_TRUE(shifted.view_projection() == shifted.projection() * shifted.view());
  }
}

// Window depth and back: z_ndc = 2d − 1 between the near plane (0.05 · distance = 0.2) and the
// far plane (4 · distance + 10 = 26).
TEST(CameraView, DepthDistanceInvertsTheProjection) {
  for (Projection p : {Projection::perspective, Projection::orthographic}) {
    const CameraView v(pinhole(p), 400, 200);
    EXPECT_NEAR(v.depth_distance(0.0f), 0.2, 1e-12);
    EXPECT_NEAR(v.depth_distance(std::nextafter(1.0f, 0.0f)), 26,
                p == Projection::perspective ? 0.5 : 1e-5);
    EXPECT_EQ(v.depth_distance(1.0f), kInf);  // the cleared depth: nothing there
    for (double x : {3.5, 2.0, 0.0, -5.0, -20.0}) {
      Eigen::Vector3d n;
      ASSERT_TRUE(v.ndc({x, 0.3, -0.2}, n));
      const double dist = 4 - x;
      EXPECT_NEAR(v.depth_distance(static_cast<float>(0.5 * (n.z() + 1))), dist,
                  1e-5 * dist * dist);
    }
  }
}

// ray() inverts project(): the ray of a point's pixel passes through the point (in perspective
// also through the eye (4, 0, 0)), and both its ends project back onto the pixel, nearer first.
TEST(CameraView, RayInvertsTheProjection) {
  for (Projection p : {Projection::perspective, Projection::orthographic}) {
    const CameraView v(pinhole(p), 400, 200);
    for (const Eigen::Vector3d q : {Eigen::Vector3d(0, 0.3, -0.2), Eigen::Vector3d(2, -1, 0.5)}) {
      const Eigen::Vector2d at = pixel(v, q);
      Eigen::Vector3d near, far;
      v.ray(at, near, far);
      EXPECT_LT(v.distance(near), v.distance(far));
      EXPECT_TRUE(pixel(v, near).isApprox(at, 1e-6)) << pixel(v, near).transpose();
      EXPECT_TRUE(pixel(v, far).isApprox(at, 1e-6)) << pixel(v, far).transpose();
      // q lies on the line through near and far.
      const Eigen::Vector3d d = (far - near).normalized();
      EXPECT_NEAR(((q - near) - (q - near).dot(d) * d).norm(), 0, 1e-9);
      if (p == Projection::perspective)
        EXPECT_NEAR((near - Eigen::Vector3d(4, 0, 0)).cross(d).norm(), 0, 1e-9);
    }
  }
}

// No image: at or behind the eye's plane (w ≤ 1e-9), or a clip point that is not finite. `at`
// is left as it was.
TEST(CameraView, NoPixelBehindTheEyeOrForNonFinitePoints) {
  for (Projection p : {Projection::perspective, Projection::orthographic}) {
    const CameraView v(pinhole(p), 400, 200);
    const Eigen::Vector2d untouched(-7, -7);
    for (const Eigen::Vector3d& q : {Eigen::Vector3d(kNaN, 0, 0), Eigen::Vector3d(0, kNaN, 0),
                                     Eigen::Vector3d(0, 0, kInf), Eigen::Vector3d(-kInf, 0, 0)}) {
      Eigen::Vector2d at = untouched;
      EXPECT_FALSE(v.project(q, at)) << q.transpose();
      EXPECT_EQ(at, untouched);
      Eigen::Vector3d n(1, 2, 3);
      EXPECT_FALSE(v.ndc(q, n));
      EXPECT_EQ(n, Eigen::Vector3d(1, 2, 3));
    }
  }
  const CameraView v(pinhole(), 400, 200);
  Eigen::Vector2d at;
  EXPECT_FALSE(v.project({4, 1, 0}, at));        // in the eye's plane: w = 0
  EXPECT_FALSE(v.project({6, 0, 0}, at));        // behind the eye
  EXPECT_TRUE(v.project({4 - 1e-6, 0, 0}, at));  // just in front of it (w = 1e-6)
}

// A unit sphere at the origin; the eye on +x at distance 4.
TEST(CameraViewSphereHides, BehindInsideAndInFront) {
  for (Projection p : {Projection::perspective, Projection::orthographic}) {
    SCOPED_TRACE(p == Projection::perspective ? "perspective" : "orthographic");
    const CameraView v(pinhole(p), 400, 200);
    const Eigen::Vector3d c = Eigen::Vector3d::Zero();
    EXPECT_TRUE(v.sphere_hides(c, 1, {-2, 0, 0}));   // behind
    EXPECT_TRUE(v.sphere_hides(c, 1, {-1, 0, 0}));   // on the back surface
    EXPECT_TRUE(v.sphere_hides(c, 1, {0, 0, 0}));    // at the centre
    EXPECT_FALSE(v.sphere_hides(c, 1, {1, 0, 0}));   // on the front surface
    EXPECT_FALSE(v.sphere_hides(c, 1, {2, 0, 0}));   // in front
    EXPECT_FALSE(v.sphere_hides(c, 1, {-2, 0, 2}));  // behind, beside it
  }
}

// The hair: a point inside the sphere by more than 1e-6 r from the front surface is hidden,
// one nearer the surface is not (the far root −b + √(b² − c₀) is that depth).
TEST(CameraViewSphereHides, SurfaceHairIsAMillionthOfTheRadius) {
  for (Projection p : {Projection::perspective, Projection::orthographic}) {
    const CameraView v(pinhole(p), 400, 200);
    for (double r : {1.0, 1e-3, 1e3}) {
      const Eigen::Vector3d c(-2 * r, 0, 0);
      const Eigen::Vector3d front = c + Eigen::Vector3d(r, 0, 0);
      EXPECT_TRUE(v.sphere_hides(c, r, front - Eigen::Vector3d(2e-6 * r, 0, 0))) << r;
      EXPECT_FALSE(v.sphere_hides(c, r, front - Eigen::Vector3d(0.5e-6 * r, 0, 0))) << r;
    }
  }
}

// Orthographic rays run along +x: a ray 1 from the axis is tangent (b² − c₀ = 0) and does not
// hide; a little nearer the axis it does.
TEST(CameraViewSphereHides, TangentRayDoesNotHide) {
  const CameraView v(pinhole(Projection::orthographic), 400, 200);
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  EXPECT_FALSE(v.sphere_hides(c, 1, {-2, 0, 1}));
  EXPECT_TRUE(v.sphere_hides(c, 1, {-2, 0, 1 - 1e-9}));
}

// In perspective the ray ends at the eye: a sphere beyond it (or around a point behind the eye)
// hides nothing; orthographic rays have no end.
TEST(CameraViewSphereHides, NothingBeyondTheEyeInPerspective) {
  const CameraView persp(pinhole(), 400, 200);
  const CameraView ortho(pinhole(Projection::orthographic), 400, 200);
  const Eigen::Vector3d beyond(7, 0, 0);  // 3 behind the eye at (4, 0, 0)
  EXPECT_FALSE(persp.sphere_hides(beyond, 1, {2, 0, 0}));
  EXPECT_TRUE(ortho.sphere_hides(beyond, 1, {2, 0, 0}));
  // The eye inside the sphere: the near root lies behind p, the far one ahead: hidden.
  EXPECT_TRUE(persp.sphere_hides({4, 0, 0}, 1, {2, 0, 0}));
}

// A point whose ray to the eye crosses the sphere though it lies outside the sphere's silhouette
// cylinder: hidden in perspective only. From (−2, 1.2, 0) towards the eye at (4, 0, 0) the line
// passes 1.2 · 4 / √(6² + 1.2²) ≈ 0.784 from the centre; along +x it stays 1.2 away.
TEST(CameraViewSphereHides, PerspectiveRaysConverge) {
  const Eigen::Vector3d p(-2, 1.2, 0);
  EXPECT_TRUE(CameraView(pinhole(), 400, 200).sphere_hides(Eigen::Vector3d::Zero(), 1, p));
  EXPECT_FALSE(CameraView(pinhole(Projection::orthographic), 400, 200)
                   .sphere_hides(Eigen::Vector3d::Zero(), 1, p));
}

}  // namespace
}  // namespace rotviz::scene

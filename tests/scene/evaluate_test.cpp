// The scene at a frame: the rotating-frame preset against an independent computation, the
// timeline (t, still frame, frame range) and the time variables.
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "scene/scene_error.hpp"
#include "so3/eigen_matchers.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace rotviz::scene {
namespace {

// Rodrigues' formula, written here independently of so3:
//   R = I + sin θ K + (1 − cos θ) K²,  K = hat(u), |u| = 1.
Eigen::Matrix3d rodrigues(const Eigen::Vector3d& axis, double angle) {
  const Eigen::Vector3d u = axis / axis.norm();
  Eigen::Matrix3d k;
  k << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  return Eigen::Matrix3d::Identity() + std::sin(angle) * k + (1 - std::cos(angle)) * k * k;
}

std::vector<Arrow> arrows(const Scene& s) {
  std::vector<Arrow> out;
  for (const Primitive& p : s.primitives) {
    if (const auto* a = std::get_if<Arrow>(&p)) out.push_back(*a);
  }
  return out;
}
std::vector<Tube> tubes(const Scene& s) {
  std::vector<Tube> out;
  for (const Primitive& p : s.primitives) {
    if (const auto* t = std::get_if<Tube>(&p)) out.push_back(*t);
  }
  return out;
}
// Arrows from the origin whose length is `length`: the frames' axes.
std::vector<Arrow> frame_arrows(const Scene& s, double length) {
  std::vector<Arrow> out;
  for (const Arrow& a : arrows(s)) {
    if (a.origin.norm() < 1e-12 && std::abs(a.vector.norm() - length) < 1e-9) out.push_back(a);
  }
  return out;
}

class RotatingFrame : public ::testing::Test {
 protected:
  RotatingFrame() : d(load_scene("rotating-frame")), params(d.parameters) {
    params.set("axis=1,2,2", false);  // |axis| = 3: the preset must normalize it
    params.set("angle=2.5", false);
    params.set("frames=8", false);
  }
  SceneDescription d;
  ParameterSet params;
  const Eigen::Vector3d axis{1, 2, 2};
  const double angle = 2.5;
  const int frames = 8;
};

TEST_F(RotatingFrame, BodyFrameIsTheRotationAboutTheAxis) {
  for (int f = 0; f < frames; ++f) {
    const Scene s = evaluate(d, params, f);
    const double t = static_cast<double>(f) / frames;  // a loop: t = frame / frames
    const Eigen::Matrix3d r = rodrigues(axis, angle * t);
    const std::vector<Arrow> body = frame_arrows(s, 1.0);
    ASSERT_EQ(body.size(), 3u) << "frame " << f;
    for (int i = 0; i < 3; ++i) {
      EXPECT_EIGEN_NEAR(body[i].vector, r.col(i), 1e-12) << "frame " << f << ", axis " << i;
    }
    EXPECT_GT(body[0].color.r, std::max(body[0].color.g, body[0].color.b));
    EXPECT_GT(body[1].color.g, std::max(body[1].color.r, body[1].color.b));
    EXPECT_GT(body[2].color.b, std::max(body[2].color.r, body[2].color.g));
  }
}

TEST_F(RotatingFrame, BodyFrameMatchesEigenAngleAxis) {
  const Scene s = evaluate(d, params, 5);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(angle * 5.0 / frames, axis.normalized()).toRotationMatrix();
  const std::vector<Arrow> body = frame_arrows(s, 1.0);
  ASSERT_EQ(body.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EIGEN_NEAR(body[i].vector, r.col(i), 1e-12);
}

TEST_F(RotatingFrame, WorldFrameAndAxisStayFixed) {
  for (int f : {0, 3, 7}) {
    const Scene s = evaluate(d, params, f);
    const std::vector<Arrow> all = arrows(s);
    // The world frame: three arrows along the world axes, all of the same length.
    int world = 0;
    for (const Arrow& a : all) {
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
        if (a.origin.norm() < 1e-12 && a.vector.normalized().isApprox(e, 1e-12) &&
            std::abs(a.vector.norm() - 1.0) > 1e-6) {
          ++world;
        }
      }
    }
    EXPECT_EQ(world, 3) << "frame " << f;
    // The axis u: an arrow through the origin along +u, symmetric about it.
    const Eigen::Vector3d u = axis.normalized();
    int on_axis = 0;
    for (const Arrow& a : all) {
      const Eigen::Vector3d mid = a.origin + 0.5 * a.vector;
      if (a.vector.normalized().isApprox(u, 1e-12) && mid.norm() < 1e-12) ++on_axis;
    }
    EXPECT_EQ(on_axis, 1) << "frame " << f;
  }
}

TEST_F(RotatingFrame, TrailsEndAtTheBodyAxesTips) {
  EXPECT_TRUE(tubes(evaluate(d, params, 0)).empty());  // nothing travelled at t = 0
  const Eigen::Vector3d u = axis.normalized();
  for (int f : {1, 4, 7}) {
    const double t = static_cast<double>(f) / frames;
    const Eigen::Matrix3d r = rodrigues(axis, angle * t);
    const std::vector<Tube> trails = tubes(evaluate(d, params, f));
    ASSERT_EQ(trails.size(), 3u) << "frame " << f;
    for (int i = 0; i < 3; ++i) {
      const std::vector<Eigen::Vector3d>& p = trails[i].points;
      ASSERT_GE(p.size(), 2u);
      EXPECT_EIGEN_NEAR(p.front(), Eigen::Vector3d::Unit(i), 1e-12) << "trail " << i;
      EXPECT_EIGEN_NEAR(p.back(), r.col(i), 1e-12) << "frame " << f << ", trail " << i;
      // Every point lies on the circle the tip sweeps: unit distance from the origin, constant
      // height along u.
      for (const Eigen::Vector3d& q : p) {
        EXPECT_NEAR(q.norm(), 1.0, 1e-12);
        EXPECT_NEAR(q.dot(u), u[i], 1e-12);
      }
    }
  }
}

TEST_F(RotatingFrame, BooleanParametersHideTrailsAndWorldFrame) {
  const std::size_t all = arrows(evaluate(d, params, 3)).size();
  params.set("trails=false", false);
  EXPECT_TRUE(tubes(evaluate(d, params, 3)).empty());
  params.set("world_frame=false", false);
  EXPECT_EQ(arrows(evaluate(d, params, 3)).size(), all - 3);
}

TEST_F(RotatingFrame, OneFullTurnByDefault) {
  ParameterSet defaults(d.parameters);
  const int n = frame_count(d, defaults);
  EXPECT_GT(n, 1);
  EXPECT_NEAR(defaults.number("angle"), 2 * M_PI, 1e-12);
  // A loop: the frame after the last would be the first again, and no two frames repeat.
  const Eigen::Vector3d u = std::get<Eigen::Vector3d>(defaults.get("axis")).normalized();
  const std::vector<Arrow> last = frame_arrows(evaluate(d, defaults, n - 1), 1.0);
  ASSERT_EQ(last.size(), 3u);
  const Eigen::Matrix3d expected = rodrigues(u, 2 * M_PI * (n - 1) / n);
  for (int i = 0; i < 3; ++i) EXPECT_EIGEN_NEAR(last[i].vector, expected.col(i), 1e-12);
}

TEST_F(RotatingFrame, LoopTiming) {
  EXPECT_TRUE(d.timeline.loop);
  EXPECT_EQ(frame_count(d, params), 8);
  for (int f = 0; f < 8; ++f) EXPECT_DOUBLE_EQ(time_of(d, f, 8), f / 8.0);
}

TEST_F(RotatingFrame, StillFrame) {
  // still = 0.3 of a loop of n frames: round(0.3 n).
  EXPECT_EQ(still_frame(d, params), 2);  // round(2.4)
  params.set("frames=10", false);
  EXPECT_EQ(still_frame(d, params), 3);
  params.set("frames=120", false);
  EXPECT_EQ(still_frame(d, params), 36);
  params.set("frames=1", false);
  EXPECT_EQ(still_frame(d, params), 0);
}

TEST_F(RotatingFrame, FrameOutOfRange) {
  for (int f : {-1, 8, 1000}) {
    try {
      evaluate(d, params, f);
      ADD_FAILURE() << "frame " << f << " must be refused";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(f)), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("0..7"), std::string::npos) << e.what();
    }
  }
}

TEST_F(RotatingFrame, CameraComesFromTheParameters) {
  params.set("camera.azimuth=90", true);
  params.set("camera.elevation=0.25", false);
  params.set("camera.distance=9", false);
  params.set("camera.projection=orthographic", false);
  params.set("camera.target=1,2,3", false);
  const Scene s = evaluate(d, params, 0);
  EXPECT_DOUBLE_EQ(s.camera.azimuth, M_PI / 2);
  EXPECT_DOUBLE_EQ(s.camera.elevation, 0.25);
  EXPECT_DOUBLE_EQ(s.camera.distance, 9.0);
  EXPECT_EQ(s.camera.projection, Projection::orthographic);
  EXPECT_EIGEN_NEAR(s.camera.target, Eigen::Vector3d(1, 2, 3), 0);
  EXPECT_FALSE(s.lights.empty());
}

// A scene whose sphere shows the time variables: centre [t, frame, frames], radius = time.
SceneDescription clock_scene(bool loop, int frames, double still) {
  return parse_scene(R"({"name": "clock", "timeline": {"frames": )" + std::to_string(frames) +
                         R"(, "fps": 4, "loop": )" + (loop ? "true" : "false") + R"(, "still": )" +
                         std::to_string(still) + R"(},
      "elements": [{"type": "sphere", "center": ["t", "frame", "frames"], "radius": "time + 1"}]})",
                     "clock.json");
}

TEST(Timeline, TimeVariables) {
  const SceneDescription d = clock_scene(false, 5, 0.0);
  const ParameterSet p(d.parameters);
  for (int f = 0; f < 5; ++f) {
    const Scene scene = evaluate(d, p, f);
    const Sphere& s = std::get<Sphere>(scene.primitives.at(0));
    EXPECT_DOUBLE_EQ(s.center.x(), f / 4.0);  // no loop: t = frame / (frames − 1)
    EXPECT_DOUBLE_EQ(s.center.y(), f);
    EXPECT_DOUBLE_EQ(s.center.z(), 5.0);
    EXPECT_DOUBLE_EQ(s.radius, f / 4.0 + 1);  // time = frame / fps seconds
  }
  const SceneDescription loop = clock_scene(true, 5, 0.0);
  EXPECT_DOUBLE_EQ(std::get<Sphere>(evaluate(loop, p, 4).primitives.at(0)).center.x(), 0.8);
}

TEST(Timeline, TimeOf) {
  const SceneDescription once = clock_scene(false, 5, 0.0);
  EXPECT_DOUBLE_EQ(time_of(once, 0, 5), 0.0);
  EXPECT_DOUBLE_EQ(time_of(once, 4, 5), 1.0);  // reaches 1 on the last frame
  EXPECT_DOUBLE_EQ(time_of(once, 0, 1), 0.0);  // a single frame is t = 0
  const SceneDescription loop = clock_scene(true, 5, 0.0);
  EXPECT_DOUBLE_EQ(time_of(loop, 4, 5), 0.8);
  EXPECT_DOUBLE_EQ(time_of(loop, 0, 1), 0.0);
}

TEST(Timeline, StillFrame) {
  auto still = [](bool loop, int frames, double s) {
    const SceneDescription d = clock_scene(loop, frames, s);
    return still_frame(d, ParameterSet(d.parameters));
  };
  EXPECT_EQ(still(false, 5, 0.0), 0);
  EXPECT_EQ(still(false, 5, 1.0), 4);  // the last frame
  EXPECT_EQ(still(false, 5, 0.5), 2);
  EXPECT_EQ(still(false, 11, 0.3), 3);
  EXPECT_EQ(still(false, 1, 0.7), 0);
  EXPECT_EQ(still(false, 5, 7.0), 4);  // clamped to [0, 1]
  EXPECT_EQ(still(false, 5, -1.0), 0);
  EXPECT_EQ(still(true, 10, 0.5), 5);
  EXPECT_EQ(still(true, 10, 1.0), 9);  // t = 1 is frame 10 = frame 0 again; stay in range
}

TEST(Timeline, FrameCountMustBeAWholeNumberInRange) {
  // Numbers outside the table's range are refused when the scene is read; expressions when
  // they are evaluated.
  EXPECT_THROW(parse_scene(R"({"name": "s", "timeline": {"frames": 0}})", "f.json"), SceneError);
  for (const char* frames : {"\"0\"", "\"-3\"", "2.5", "\"100001\"", "\"1 / 0\""}) {
    const SceneDescription d = parse_scene(
        std::string(R"({"name": "s", "timeline": {"frames": )") + frames + "}}", "f.json");
    EXPECT_THROW(frame_count(d, ParameterSet(d.parameters)), SceneError) << frames;
    EXPECT_THROW(evaluate(d, ParameterSet(d.parameters), 0), SceneError) << frames;
  }
  const SceneDescription d = parse_scene(R"({"name": "s", "timeline": {"frames": 100000}})", "f");
  EXPECT_EQ(frame_count(d, ParameterSet(d.parameters)), kMaxFrames);
}

}  // namespace
}  // namespace rotviz::scene

// The sphere figures' elements: the orbit p(t) = exp(ω̂ t) p and the latitude/longitude chart,
// checked against geometry computed here independently (Eigen::AngleAxisd), and the
// exp-map-sphere preset's still figure.
#include "scene/primitives_of.hpp"
#include "scene/evaluate.hpp"
#include "scene/orbit.hpp"
#include "scene/preset.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error_of.hpp"
#include "scene/sphere_grid.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rotviz::scene {
namespace {


std::vector<Primitive> orbit(const std::string& json) {
  std::vector<Primitive> out;
  expand_orbit(parse_orbit(nlohmann::json::parse(json), "test"), nullptr, out);
  return out;
}

TEST(Orbit, CurveIsTheCircleOfExpOmegaHatT) {
  const Eigen::Vector3d w = Eigen::Vector3d(0.35, -0.25, 1.0).normalized();
  const Eigen::Vector3d p = Eigen::Vector3d(1.0, 0.25, 0.2).normalized();
  const auto parts = orbit(R"js({"axis": [0.35, -0.25, 1.0], "point": "normalize([1.0, 0.25, 0.2])",
                               "angle": 5.0, "from": 0.2, "to": 0.9, "samples": 50, "ticks": 10,
                               "arrows": 3})js");
  const auto tubes = all_of<Tube>(parts);
  ASSERT_EQ(tubes.size(), 1u);
  EXPECT_TRUE(tubes[0].show_hidden);
  ASSERT_EQ(tubes[0].points.size(), 50u);
  for (std::size_t i = 0; i < 50; ++i) {
    const double tau = 0.2 + 0.7 * static_cast<double>(i) / 49;
    const Eigen::Vector3d expected = Eigen::AngleAxisd(5.0 * tau, w) * p;
    EXPECT_LT((tubes[0].points[i] - expected).norm(), 1e-13) << i;
    // On the small circle about ω: the component along ω is fixed, the norm too.
    EXPECT_NEAR(tubes[0].points[i].dot(w), p.dot(w), 1e-13);
    EXPECT_NEAR(tubes[0].points[i].norm(), 1.0, 1e-13);
  }
  // Arrowheads point along the velocity ω × p(τ) at τ = from + (to − from)(k + ½)/3.
  const auto arrows = all_of<Arrow>(parts);
  ASSERT_EQ(arrows.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const double tau = 0.2 + 0.7 * (k + 0.5) / 3;
    const Eigen::Vector3d q = Eigen::AngleAxisd(5.0 * tau, w) * p;
    const Eigen::Vector3d v = w.cross(q).normalized();
    EXPECT_GT(arrows[k].vector.normalized().dot(v), 1 - 1e-12) << k;
    EXPECT_LT((arrows[k].origin + 0.5 * arrows[k].vector - q).norm(), 1e-12) << k;  // centred
  }
  // Ticks at τ = k/10 within [0.2, 0.9]: k = 2..9, then the two markers p(from), p(to).
  const auto balls = all_of<Sphere>(parts);
  ASSERT_EQ(balls.size(), 8u + 2u);
  for (int k = 2; k <= 9; ++k) {
    EXPECT_LT((balls[k - 2].center - Eigen::AngleAxisd(0.5 * k, w) * p).norm(), 1e-13) << k;
  }
  EXPECT_LT((balls[8].center - Eigen::AngleAxisd(1.0, w) * p).norm(), 1e-13);  // p(0.2)
  EXPECT_LT((balls[9].center - Eigen::AngleAxisd(4.5, w) * p).norm(), 1e-13);  // R p at 0.9
  EXPECT_GT(balls[8].radius, balls[0].radius);  // markers are larger than ticks
}

TEST(Orbit, NothingTravelledYetIsOnlyTheStartingPoint) {
  const auto parts = orbit(R"({"axis": [0, 0, 1], "point": [1, 0, 0], "to": 0, "ticks": 4})");
  EXPECT_TRUE(all_of<Tube>(parts).empty());
  EXPECT_TRUE(all_of<Arrow>(parts).empty());
  ASSERT_EQ(all_of<Sphere>(parts).size(), 2u);  // the tick at τ = 0 and the marker p
}

TEST(Orbit, BadValuesAreSceneErrors) {
  EXPECT_TRUE(
      contains(error_of([] { orbit(R"({"axis": [0, 0, 0], "point": [1, 0, 0]})"); }), "axis"));
  EXPECT_TRUE(contains(
      error_of([] { orbit(R"({"axis": [0, 0, 1], "point": [1, 0, 0], "to": 1, "samples": 1})"); }),
      "samples"));
  EXPECT_TRUE(contains(error_of([] { orbit(R"({"axis": [0, 0, 1]})"); }), "point"));
  EXPECT_TRUE(contains(
      error_of([] {
        parse_scene(
            R"({"name": "s", "elements": [{"type": "orbit", "axis": [0, 0, 1], "point": [1, 0, 0], "speed": 2}]})",
            "s.json");
      }),
      "unknown key 'speed'"));
}

TEST(SphereGrid, CirclesLieOnTheSphereAtTheirLatitudes) {
  std::vector<Primitive> parts;
  expand_sphere_grid(
      parse_sphere_grid(nlohmann::json::parse(R"({"center": [0.5, 0, -1], "radius": 2,
                                                  "latitudes": 5, "longitudes": 8})"),
                        "test"),
      nullptr, parts);
  const Eigen::Vector3d c(0.5, 0, -1);
  const auto tubes = all_of<Tube>(parts);
  ASSERT_EQ(tubes.size(), 5u + 8u);
  for (std::size_t k = 0; k < 5; ++k) {  // latitude k+1 at polar angle (k+1)·30°
    const double z = 2 * std::cos(M_PI * static_cast<double>(k + 1) / 6);
    for (const Eigen::Vector3d& q : tubes[k].points) {
      EXPECT_NEAR((q - c).norm(), 2.0, 1e-12);
      EXPECT_NEAR(q.z() - c.z(), z, 1e-12);
    }
  }
  EXPECT_GT(tubes[2].radius, tubes[0].radius);      // the equator is emphasised
  for (std::size_t k = 5; k < tubes.size(); ++k) {  // longitudes run pole to pole
    EXPECT_LT((tubes[k].points.front() - (c + Eigen::Vector3d(0, 0, 2))).norm(), 1e-12);
    EXPECT_LT((tubes[k].points.back() - (c - Eigen::Vector3d(0, 0, 2))).norm(), 1e-12);
  }
  for (const Tube& t : tubes) EXPECT_TRUE(t.show_hidden);
  EXPECT_EQ(all_of<Sphere>(parts).size(), 2u);  // the poles
}

TEST(SphereGrid, CountsAreBounded) {
  std::vector<Primitive> parts;
  const auto g = parse_sphere_grid(nlohmann::json::parse(R"({"latitudes": 1000})"), "test");
  EXPECT_TRUE(contains(error_of([&] { expand_sphere_grid(g, nullptr, parts); }), "latitudes"));
}

TEST(SceneFormat, OccluderAndHiddenAreBooleans) {
  const std::string bad = R"({"name": "s", "elements": [{"type": "sphere", "occluder": "yes"}]})";
  EXPECT_TRUE(contains(error_of([&] { parse_scene(bad, "s.json"); }), "occluder"));
  const std::string good = R"({"name": "s", "elements": [
      {"type": "sphere", "occluder": true, "color": "#ffffff80"},
      {"type": "tube", "hidden": true, "points": [[0, 0, 0], [1, 0, 0]]}]})";
  const SceneDescription d = parse_scene(good, "s.json");
  const Scene s = evaluate(d, ParameterSet(d.parameters), 0);
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_TRUE(std::get<Sphere>(s.primitives[0]).occluder);
  EXPECT_TRUE(std::get<Tube>(s.primitives[1]).show_hidden);
}

TEST(ExpMapSpherePreset, StillFigureHasTheSphereTheAxisAndTheOrbit) {
  const SceneDescription d = load_scene("exp-map-sphere");
  ParameterSet params(d.parameters);
  const Scene s = evaluate(d, params, still_frame(d, params));
  const auto balls = all_of<Sphere>(s.primitives);
  const bool has_occluder = std::any_of(balls.begin(), balls.end(), [](const Sphere& b) {
    return b.occluder && b.radius == 1.0 && b.color.a < 1.0f;
  });
  EXPECT_TRUE(has_occluder);
  // The orbit's curve (orange, show_hidden) is on the unit sphere.
  const Color orange = parse_color("warning");
  bool found = false;
  for (const Tube& t : all_of<Tube>(s.primitives)) {
    if (t.color.r != orange.r || t.color.g != orange.g) continue;
    found = true;
    for (const Eigen::Vector3d& q : t.points) EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  }
  EXPECT_TRUE(found);
}

// Distance of the farthest point from the best plane through `pts` (smallest singular
// direction of the centred points), and the spread of the distances to the points' circle
// centre in that plane (0 for a circle).
std::pair<double, double> plane_and_circle_error(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& q : pts) mean += q;
  mean /= static_cast<double>(pts.size());
  Eigen::MatrixXd a(pts.size(), 3);
  for (std::size_t i = 0; i < pts.size(); ++i)
    a.row(static_cast<Eigen::Index>(i)) = (pts[i] - mean).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinV);
  const Eigen::Vector3d n = svd.matrixV().col(2);
  double off_plane = 0;
  for (const auto& q : pts) off_plane = std::max(off_plane, std::abs((q - mean).dot(n)));
  // A planar curve on the unit sphere is a circle about the plane's foot point n (n · mean).
  const Eigen::Vector3d centre = n * n.dot(mean);
  double lo = 1e9, hi = 0;
  for (const auto& q : pts) {
    lo = std::min(lo, (q - centre).norm());
    hi = std::max(hi, (q - centre).norm());
  }
  return {off_plane, hi - lo};
}

TEST(InterpolationSpherePreset, SlerpTraceIsACircularArcAndEulerTraceIsNot) {
  const SceneDescription d = load_scene("interpolation-sphere");
  ParameterSet params(d.parameters);
  const Scene s = evaluate(d, params, frame_count(d, params) - 1);  // the whole traces
  const Color orange = parse_color("warning");
  const Color blue = parse_color("#2c7fb8");
  std::vector<Eigen::Vector3d> slerp, euler;
  for (const Tube& t : all_of<Tube>(s.primitives)) {
    if (t.color.r == orange.r && t.color.g == orange.g) slerp = t.points;
    if (t.color.r == blue.r && t.color.g == blue.g) euler = t.points;
  }
  ASSERT_GT(slerp.size(), 10u);
  ASSERT_EQ(slerp.size(), euler.size());
  for (const auto* trace : {&slerp, &euler}) {  // every sampled point on the unit sphere
    for (const Eigen::Vector3d& q : *trace) EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  }
  // Both start and end at the body z axis of R0 and R1.
  EXPECT_LT((slerp.front() - euler.front()).norm(), 1e-12);
  EXPECT_LT((slerp.back() - euler.back()).norm(), 1e-12);
  const auto [slerp_plane, slerp_circle] = plane_and_circle_error(slerp);
  EXPECT_LT(slerp_plane, 1e-12);   // planar
  EXPECT_LT(slerp_circle, 1e-12);  // and circular
  const auto [euler_plane, euler_circle] = plane_and_circle_error(euler);
  EXPECT_GT(euler_plane, 1e-2);  // for the default pair, clearly not a circle
  (void)euler_circle;
}

TEST(RotationSpec, SlerpEndsAtItsRotationsAndHalvesTheAngle) {
  const std::string scene = R"({"name": "s", "parameters": [
      {"name": "s", "type": "number", "default": 0.5, "description": "slerp parameter"}],
      "elements": [{"type": "frame", "rotation": {"slerp": {
        "from": {"rotvec": [0, 0, 0.4]}, "to": {"rotvec": [0, 0, 1.6]}, "t": "s"}}}]})";
  const SceneDescription d = parse_scene(scene, "s.json");
  ParameterSet params(d.parameters);
  for (double t : {0.0, 0.5, 1.0}) {
    params.set("s", ParameterValue(t));  // explicit: a bare double would pick set(text, degrees)
    const Scene sc = evaluate(d, params, 0);
    const Eigen::Vector3d x_axis = std::get<Arrow>(sc.primitives[0]).vector.normalized();
    const double angle = std::atan2(x_axis.y(), x_axis.x());
    EXPECT_NEAR(angle, 0.4 + 1.2 * t, 1e-12) << t;  // about one axis, at a constant rate
  }
}

TEST(SphereAtlasPreset, TwoChartsCoverTheSphereAndLeaveOutTheirPoles) {
  const SceneDescription d = load_scene("sphere-atlas");
  const ParameterSet params(d.parameters);
  const Scene s = evaluate(d, params, 0);
  const auto patches = all_of<Patch>(s.primitives);
  ASSERT_EQ(patches.size(), 2u);
  // Every point of S² lies in at least one chart's band (sampled on a Fibonacci lattice), and
  // each chart's poles lie outside its own band.
  auto in_band = [](const Patch& p, const Eigen::Vector3d& q) {
    const double theta = std::acos(std::clamp(q.dot(p.pole), -1.0, 1.0));
    return theta >= p.theta0 && theta <= p.theta1;
  };
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, phi = i * M_PI * (3 - std::sqrt(5.0));
    const Eigen::Vector3d q(std::sqrt(1 - z * z) * std::cos(phi),
                            std::sqrt(1 - z * z) * std::sin(phi), z);
    ASSERT_TRUE(in_band(patches[0], q) || in_band(patches[1], q)) << q.transpose();
  }
  for (const Patch& p : patches) {
    EXPECT_FALSE(in_band(p, p.pole));
    EXPECT_FALSE(in_band(p, -p.pole));
    EXPECT_LT(p.color.a, 1.0f);  // translucent, so the overlap shows
  }
  // The grid lines of the charts lie on the (slightly raised) sphere.
  for (const Tube& t : all_of<Tube>(s.primitives)) {
    for (const Eigen::Vector3d& q : t.points) EXPECT_NEAR(q.norm(), 1.01, 1e-12);
  }
}

}  // namespace
}  // namespace rotviz::scene

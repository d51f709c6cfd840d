// The gimbal element: the body's drawn orientation against so3::euler_to_matrix for all 24
// sequences (random, singular and near-singular angles), where the axles and rings are, the
// highlight ramp, the singular family, the two branches, and the errors for bad values.
#include "scene/primitives_of.hpp"
#include "scene/gimbal.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "scene/scene_error.hpp"
#include "so3/eigen_matchers.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/so3.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace rotviz::scene {
namespace {

using D = GimbalDimensions;
constexpr double kPi = so3::kPi;


// The body orientation as drawn: the triad's arrows are the columns of R times their length.
Eigen::Matrix3d drawn_body(const std::vector<Arrow>& arrows, std::size_t first = 0) {
  Eigen::Matrix3d r;
  for (std::size_t i = 0; i < 3; ++i) {
    r.col(static_cast<int>(i)) = arrows[first + i].vector / arrows[first + i].vector.norm();
  }
  return r;
}

// Axles are the segments whose midpoint is the gimbal's centre; outer, middle, inner by length.
std::vector<Segment> axles(const std::vector<Primitive>& ps, const Eigen::Vector3d& center) {
  std::vector<Segment> out;
  for (const Segment& s : all_of<Segment>(ps)) {
    if ((0.5 * (s.a + s.b) - center).norm() < 1e-9) out.push_back(s);
  }
  std::sort(out.begin(), out.end(), [](const Segment& p, const Segment& q) {
    return (p.b - p.a).norm() > (q.b - q.a).norm();
  });
  return out;
}

// The rings' marks: the spheres of the mark radius.
std::vector<Sphere> marks_of(const std::vector<Primitive>& ps) {
  std::vector<Sphere> out;
  for (const Sphere& s : all_of<Sphere>(ps)) {
    if (std::abs(s.radius - D::mark_radius) < 1e-12) out.push_back(s);
  }
  return out;
}

bool same_color(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

GimbalElement element(const std::string& seq, const Eigen::Vector3d& angles) {
  GimbalElement g;
  g.sequence = seq;
  g.angles = {Expression::constant(angles[0]), Expression::constant(angles[1]),
              Expression::constant(angles[2])};
  return g;
}

const Variables kNoVariables = [](const std::string&) -> std::optional<Value> {
  return std::nullopt;
};

// Random triples and, for each singular middle value of the sequence, the singular point and
// points 1e-14 .. 1e-2 away on both sides.
std::vector<Eigen::Vector3d> angle_cases(const so3::Sequence& seq, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-kPi, kPi);
  std::vector<Eigen::Vector3d> cases;
  for (int i = 0; i < 40; ++i) cases.emplace_back(u(rng), u(rng), u(rng));
  const std::vector<double> singular =
      seq.proper() ? std::vector<double>{0.0, kPi} : std::vector<double>{0.5 * kPi, -0.5 * kPi};
  for (double b : singular) {
    for (double d : {0.0, 1e-14, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2}) {
      for (double side : {-1.0, 1.0}) cases.emplace_back(u(rng), b + side * d, u(rng));
    }
  }
  cases.emplace_back(0, 0, 0);
  cases.emplace_back(3 * kPi, -5.5, 7.25);  // outside the canonical ranges
  return cases;
}

TEST(Gimbal, BodyOrientationIsTheEulerMatrixForAll24Sequences) {
  std::mt19937_64 rng(4);
  const ParameterSet params({});
  double worst = 0;
  int count = 0;
  for (std::string_view name : so3::all_sequence_names()) {
    const so3::Sequence seq = so3::parse_sequence(name);
    for (const Eigen::Vector3d& a : angle_cases(seq, rng)) {
      const Eigen::Matrix3d expected = so3::euler_to_matrix(a, seq);
      // The product of the rings' model transforms.
      const GimbalPose pose = gimbal_pose(seq, a);
      EXPECT_EIGEN_NEAR(pose.rings[2], expected, 1e-12) << name;
      // The drawn triad.
      std::vector<Primitive> out;
      expand_gimbal(element(std::string(name), a), kNoVariables, params, out);
      const std::vector<Arrow> arrows = all_of<Arrow>(out);
      ASSERT_EQ(arrows.size(), 3u);
      const Eigen::Matrix3d drawn = drawn_body(arrows);
      EXPECT_EIGEN_NEAR(drawn, expected, 1e-12) << name << " " << a.transpose();
      worst = std::max(worst, (drawn - expected).cwiseAbs().maxCoeff());
      ++count;
    }
  }
  EXPECT_GT(count, 24 * 60);
  RecordProperty("largest_difference", std::to_string(worst));
  std::printf("[ gimbal   ] %d angle triples, largest |drawn - euler_to_matrix| = %.3g\n", count,
              worst);
}

TEST(Gimbal, AxlesAndRingsAreWhereTheMechanismSays) {
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  const ParameterSet params({});
  for (std::string_view name : so3::all_sequence_names()) {
    const so3::Sequence seq = so3::parse_sequence(name);
    // The mechanism's letters: the sequence's, reversed for an extrinsic one.
    std::array<int, 3> ax = seq.axes;
    if (!seq.intrinsic) std::swap(ax[0], ax[2]);
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d a(u(rng), u(rng), u(rng));
      const Eigen::Vector3d m = seq.intrinsic ? a : Eigen::Vector3d(a[2], a[1], a[0]);
      std::vector<Primitive> out;
      GimbalElement g = element(std::string(name), a);
      const Eigen::Vector3d center(0.5, -1, 2);
      g.origin = Expression::constant(center);
      expand_gimbal(g, kNoVariables, params, out);
      const std::vector<Segment> ax_segments = axles(out, center);
      ASSERT_EQ(ax_segments.size(), 3u) << name;
      auto dir = [](const Segment& s) { return Eigen::Vector3d((s.b - s.a).normalized()); };
      // Outer axle: fixed in the world, along the mechanism's first axis.
      const Eigen::Vector3d u1 = dir(ax_segments[0]);
      EXPECT_NEAR(std::abs(u1.dot(Eigen::Vector3d::Unit(ax[0]))), 1.0, 1e-12) << name;
      // Middle axle: the second axis carried by the outer ring.
      const Eigen::Matrix3d t1 = so3::rot_axis(ax[0], m[0]);
      const Eigen::Vector3d u2 = dir(ax_segments[1]);
      EXPECT_NEAR(std::abs(u2.dot(t1.col(ax[1]))), 1.0, 1e-12) << name;
      // Inner axle: the third axis carried by the middle ring, = R e_3.
      const Eigen::Matrix3d t2 = t1 * so3::rot_axis(ax[1], m[1]);
      const Eigen::Vector3d u3 = dir(ax_segments[2]);
      EXPECT_NEAR(std::abs(u3.dot(t2.col(ax[2]))), 1.0, 1e-12) << name;
      EXPECT_NEAR(std::abs(u3.dot(so3::euler_to_matrix(a, seq).col(ax[2]))), 1.0, 1e-12);
      // Each ring contains its own axle and the next one's bearings; nested radii.
      const std::vector<Ring> rings = all_of<Ring>(out);
      ASSERT_EQ(rings.size(), 3u);
      EXPECT_NEAR(rings[0].normal.dot(u1), 0, 1e-12);
      EXPECT_NEAR(rings[0].normal.dot(u2), 0, 1e-12);
      EXPECT_NEAR(rings[1].normal.dot(u2), 0, 1e-12);
      EXPECT_NEAR(rings[1].normal.dot(u3), 0, 1e-12);
      EXPECT_NEAR(rings[2].normal.dot(u3), 0, 1e-12);
      EXPECT_GT(rings[0].radius, rings[1].radius);
      EXPECT_GT(rings[1].radius, rings[2].radius);
      for (const Ring& r : rings) EXPECT_EIGEN_NEAR(r.center, center, 0.0);
      const std::vector<Sphere> marks = marks_of(out);
      ASSERT_EQ(marks.size(), 3u);
      for (std::size_t n = 0; n < 3; ++n) {
        const Eigen::Vector3d m_dir = marks[n].center - center;
        EXPECT_NEAR(m_dir.norm(), rings[n].radius, 1e-12);  // on the ring ...
        EXPECT_NEAR(m_dir.dot(rings[n].normal), 0, 1e-12);  // ... in its plane
      }
      // Rings carry the colour of their axis letter (the middle one is never highlighted).
      const Color mid = rings[1].color;
      const float channel[3] = {mid.r, mid.g, mid.b};
      EXPECT_GT(channel[ax[1]], std::max(channel[(ax[1] + 1) % 3], channel[(ax[1] + 2) % 3]));
    }
  }
}

TEST(Gimbal, MergeAngleIsTheDistanceToTheSingularity) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (std::string_view name : so3::all_sequence_names()) {
    const so3::Sequence seq = so3::parse_sequence(name);
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector3d a(u(rng), u(rng), u(rng));
      const so3::EulerSolution sol = so3::matrix_to_euler(so3::euler_to_matrix(a, seq), seq);
      EXPECT_NEAR(merge_angle(gimbal_pose(seq, a)), sol.distance_to_singularity, 1e-12) << name;
    }
    const double b = seq.proper() ? 0.0 : 0.5 * kPi;
    EXPECT_LE(merge_angle(gimbal_pose(seq, {0.3, b, -1.1})), kMergeTolerance) << name;
  }
}

TEST(Gimbal, HighlightRampIsMonotoneAndReachesTheWarningColourAtTheSingularity) {
  EXPECT_EQ(highlight_weight(0.0), 1.0);
  EXPECT_EQ(highlight_weight(kMergeTolerance), 1.0);
  EXPECT_EQ(highlight_weight(kHighlightOnset), 0.0);
  EXPECT_EQ(highlight_weight(0.5 * kPi), 0.0);
  double previous = 2.0;
  for (int i = 0; i <= 100000; ++i) {
    const double d = 0.5 * kPi * i / 100000;
    const double w = highlight_weight(d);
    ASSERT_LE(w, previous) << d;
    ASSERT_GE(w, 0.0);
    previous = w;
  }
  EXPECT_GT(highlight_weight(10 * kPi / 180), 0.6);
  EXPECT_GT(highlight_weight(1 * kPi / 180), 0.95);
  EXPECT_LT(highlight_weight(50 * kPi / 180), 0.05);

  const Color warning = parse_color("warning");
  const ParameterSet params({});
  for (std::string_view name : so3::all_sequence_names()) {
    const so3::Sequence seq = so3::parse_sequence(name);
    const double b = seq.proper() ? 0.0 : 0.5 * kPi;
    // Exactly singular: the first and third rings are exactly the warning colour.
    std::vector<Primitive> out;
    expand_gimbal(element(std::string(name), {0.4, b, -0.9}), kNoVariables, params, out);
    std::vector<Ring> rings = all_of<Ring>(out);
    EXPECT_TRUE(same_color(rings[0].color, warning)) << name;
    EXPECT_TRUE(same_color(rings[2].color, warning)) << name;
    EXPECT_FALSE(same_color(rings[1].color, warning)) << name;
    // Far from it: untouched axis colours; between: the warning share grows as d shrinks.
    double previous_share = -1;
    for (double d : {80.0, 60.0, 45.0, 30.0, 15.0, 5.0, 1.0, 0.0}) {
      const double middle = seq.proper() ? d * kPi / 180 : 0.5 * kPi - d * kPi / 180;
      out.clear();
      expand_gimbal(element(std::string(name), {0.4, middle, -0.9}), kNoVariables, params, out);
      rings = all_of<Ring>(out);
      const std::array<int, 3> ax = gimbal_pose(seq, {0, 0, 0}).mechanism.axes;
      const Color base = parse_color(ax[0] == 0 ? "x" : ax[0] == 1 ? "y" : "z");
      // Share of the warning colour along the straight line from base to warning.
      const double share =
          (rings[0].color.r - base.r + rings[0].color.g - base.g + rings[0].color.b - base.b) /
          (warning.r - base.r + warning.g - base.g + warning.b - base.b);
      EXPECT_GE(share, previous_share - 1e-6) << name << " d = " << d;
      previous_share = share;
      if (d >= 60.0) {
        EXPECT_TRUE(same_color(rings[0].color, base)) << name;
      }
    }
    EXPECT_NEAR(previous_share, 1.0, 1e-6);
  }
}

TEST(Gimbal, ExtrinsicSequencesAreTheReversedIntrinsicMechanism) {
  const so3::Sequence xyz = so3::parse_sequence("xyz");
  const GimbalPose p = gimbal_pose(xyz, {0.1, 0.2, 0.3});
  EXPECT_EQ(p.mechanism.name(), "ZYX");
  EXPECT_EIGEN_NEAR(p.angles, Eigen::Vector3d(0.3, 0.2, 0.1), 0.0);
  EXPECT_EQ(mechanism_description(xyz),
            "xyz (a, b, c) is drawn as the intrinsic ZYX with angles (c, b, a): outer ring about z "
            "(fixed in the world), middle about y, inner about x");
  EXPECT_EQ(mechanism_description(so3::parse_sequence("ZYZ")),
            "ZYZ: outer ring about z (fixed in the world), middle about y, inner about z");
}

// The euler-gimbal preset: from 60° away to exactly singular on the last frame, every sequence.
TEST(Gimbal, PresetApproachesTheSingularity) {
  const SceneDescription d = load_scene("euler-gimbal");
  const Color warning = parse_color("warning");
  for (std::string_view name : so3::all_sequence_names()) {
    ParameterSet params(d.parameters);
    params.set("sequence=" + std::string(name), false);
    const int frames = frame_count(d, params);
    ASSERT_EQ(frames, 121);
    const so3::Sequence seq = so3::parse_sequence(name);
    for (int f : {0, 60, 100, 118, 120}) {
      const Scene s = evaluate(d, params, f);
      const Eigen::Matrix3d r = drawn_body(all_of<Arrow>(s.primitives));
      const so3::EulerSolution sol = so3::matrix_to_euler(r, seq);
      EXPECT_NEAR(sol.distance_to_singularity, (60.0 - f / 2.0) * kPi / 180, 1e-9)
          << name << " frame " << f;
    }
    const std::vector<Ring> rings = all_of<Ring>(evaluate(d, params, 120).primitives);
    EXPECT_TRUE(same_color(rings[0].color, warning)) << name;
    EXPECT_TRUE(same_color(rings[2].color, warning)) << name;
  }
}

TEST(Gimbal, FamilyCopiesAllHoldTheBodyInTheSameOrientation) {
  const SceneDescription d = load_scene("euler-gimbal-family");
  for (std::string_view name : so3::all_sequence_names()) {
    const so3::Sequence seq = so3::parse_sequence(name);
    ParameterSet params(d.parameters);
    params.set("sequence=" + std::string(name), false);
    const Scene still = evaluate(d, params, 0);
    const Eigen::Matrix3d r0 = drawn_body(all_of<Arrow>(still.primitives));
    EXPECT_EQ(all_of<Ring>(still.primitives).size(), 2u * 2 * 2 + 3) << name;
    for (int f : {0, 7, 22, 50}) {
      const Scene s = evaluate(d, params, f);
      // The slide along the family moves the rings, never the body.
      EXPECT_EIGEN_NEAR(drawn_body(all_of<Arrow>(s.primitives)), r0, 1e-12) << name << " " << f;
      const GimbalElement& g = std::get<GimbalElement>(d.elements[0].shape);
      const Variables vars = [&](const std::string& n) -> std::optional<Value> {
        if (n == "t") return Value::of(time_of(d, f, frame_count(d, params)));
        return params.variable(n);
      };
      const std::vector<Eigen::Vector3d> family = gimbal_angles(g, vars, params);
      ASSERT_EQ(family.size(), 5u);
      for (std::size_t k = 0; k < family.size(); ++k) {
        EXPECT_EIGEN_NEAR(so3::euler_to_matrix(family[k], seq), r0, 1e-12) << name << " " << k;
        EXPECT_EIGEN_NEAR(gimbal_pose(seq, family[k]).rings[2], r0, 1e-12) << name << " " << k;
      }
      // ... while the copies' outer rings really differ.
      EXPECT_GT(
          (gimbal_pose(seq, family[1]).rings[0] - gimbal_pose(seq, family[4]).rings[0]).norm(), 0.5)
          << name;
    }
  }
}

TEST(Gimbal, BranchesGiveTheSameOrientationWithDifferentRings) {
  const SceneDescription d = load_scene("euler-branches");
  for (std::string_view name : so3::all_sequence_names()) {
    ParameterSet params(d.parameters);
    params.set("sequence=" + std::string(name), false);
    const Scene s = evaluate(d, params, 0);
    const std::vector<Arrow> arrows = all_of<Arrow>(s.primitives);
    ASSERT_EQ(arrows.size(), 6u);
    const Eigen::Matrix3d expected = so3::exp(Eigen::Vector3d(0.55, -0.75, 0.95));
    EXPECT_EIGEN_NEAR(drawn_body(arrows, 0), expected, 1e-12) << name;
    EXPECT_EIGEN_NEAR(drawn_body(arrows, 3), expected, 1e-12) << name;
    const std::vector<Ring> rings = all_of<Ring>(s.primitives);
    ASSERT_EQ(rings.size(), 6u);
    // sigma = -1 turns the outer ring by pi about its axle and the middle ring the other way:
    // every ring lies in the same plane as its twin, and the marks show the difference.
    for (int n = 0; n < 3; ++n) {
      EXPECT_NEAR(std::abs(rings[n].normal.dot(rings[n + 3].normal)), 1.0, 1e-12) << name;
    }
    const std::vector<Sphere> marks = marks_of(s.primitives);
    ASSERT_EQ(marks.size(), 6u);
    for (int n = 0; n < 2; ++n) {
      EXPECT_GT(((marks[n].center - rings[n].center) - (marks[n + 3].center - rings[n + 3].center))
                    .norm(),
                0.5)
          << name << " ring " << n;
    }
    EXPECT_EIGEN_NEAR(marks[2].center - rings[2].center, marks[5].center - rings[5].center, 1e-12);
    // Side by side: the two centres are apart and on the screen's horizontal.
    EXPECT_GT((rings[0].center - rings[3].center).norm(), 3.5);
    EXPECT_NEAR(rings[0].center.z(), 0.0, 1e-12);
  }
}

SceneDescription one_gimbal(const std::string& fields) {
  return parse_scene(R"({"name": "g", "parameters": [{"name": "sequence", "type": "choice",
      "default": "ZYZ", "choices": ["ZYZ", "xyz", "QQQ"]}],
      "elements": [{"type": "gimbal", )" +
                         fields + "}]}",
                     "g.json");
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Gimbal, BadValuesAreOneLineSceneErrors) {
  auto parse_error = [](const std::string& fields) {
    return error_of([&] { one_gimbal(fields); });
  };
  auto eval_error = [](const std::string& fields, const std::string& set = "") {
    return error_of([&] {
      const SceneDescription d = one_gimbal(fields);
      ParameterSet p(d.parameters);
      if (!set.empty()) p.set(set, false);
      evaluate(d, p, 0);
    });
  };
  EXPECT_NE(parse_error(R"("sequence": "ZYQ", "angles": [0, 0, 0])")
                .find("g.json.elements[0].sequence: "),
            std::string::npos);
  EXPECT_NE(parse_error(R"("sequence": "ZYZ", "angles": [0, 0, 0], "colour": "x")").find("colour"),
            std::string::npos);
  EXPECT_NE(parse_error(R"("sequence": "ZYZ")").find("needs one of"), std::string::npos);
  EXPECT_NE(parse_error(R"("sequence": "ZYZ", "angles": [0, 0])").find("elements[0].angles"),
            std::string::npos);
  EXPECT_NE(parse_error(R"("sequence": "ZYZ", "angles": [0, 0, 0], "branch": "alternate")")
                .find("\"branch\" needs \"rotation\""),
            std::string::npos);
  EXPECT_NE(
      parse_error(R"("sequence": 3, "angles": [0, 0, 0])").find("sequence: expected a string"),
      std::string::npos);
  // A non-number angle: an unknown name and a vector.
  EXPECT_NE(eval_error(R"("sequence": "ZYZ", "angles": ["foo", 0, 0])")
                .find("g.json.elements[0].angles[0]"),
            std::string::npos);
  EXPECT_NE(eval_error(R"("sequence": "ZYZ", "angles": [0, "[1, 2, 3]", 0])").find("vector"),
            std::string::npos);
  // A choice parameter holding a string that is no sequence.
  const std::string bad =
      eval_error(R"("sequence": "$sequence", "angles": [0, 0, 0])", "sequence=QQQ");
  EXPECT_NE(bad.find("g.json.elements[0]: sequence: "), std::string::npos) << bad;
  EXPECT_NE(bad.find("QQQ"), std::string::npos) << bad;
  // The alternate branch of a singular rotation does not exist.
  EXPECT_NE(eval_error(R"("sequence": "ZYZ", "rotation": "identity", "branch": "alternate")")
                .find("singular"),
            std::string::npos);
  for (const std::string& e : {parse_error(R"("sequence": "ZYQ", "angles": [0, 0, 0])"),
                               eval_error(R"("sequence": "ZYZ", "angles": ["foo", 0, 0])")}) {
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  // Preset parameters: an unknown sequence and a non-number angle from the command line.
  const SceneDescription d = load_scene("euler-gimbal");
  ParameterSet p(d.parameters);
  EXPECT_NE(error_of([&] { p.set("sequence=ZYQ", false); }).find("ZYQ"), std::string::npos);
  EXPECT_NE(error_of([&] { p.set("first=abc", false); }), "no error");
}

}  // namespace
}  // namespace rotviz::scene

// The lecture figures' numbers come from the rotation library: each preset's geometry, for
// random parameters, agrees with what so3 computes on its own (so3::rot, exp, compose,
// euler_to_matrix; not the scene's own expressions) to 1e-12, and the angles in the captions
// and the readout panel describe the rotation drawn. Issue 8, item 3.
#include "primitives_of.hpp"
#include "scene/evaluate.hpp"
#include "scene/frame_style.hpp"
#include "scene/gimbal.hpp"
#include "scene/preset.hpp"
#include "scene/readout.hpp"
#include "so3/eigen_matchers.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/so3.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace rotviz::scene {
namespace {

constexpr double kTolerance = 1e-12;

struct Figure {
  SceneDescription d;
  ParameterSet params;
  Scene at_still() const { return evaluate(d, params, still_frame(d, params)); }
};

Figure figure(const std::string& preset, const Eigen::Vector3d& axis, double angle,
              const Eigen::Vector3d& p) {
  Figure f{load_scene(preset), ParameterSet({})};
  f.params = ParameterSet(f.d.parameters);
  f.params.set("axis", ParameterValue(axis));
  f.params.set("angle", ParameterValue(angle));
  f.params.set("p", ParameterValue(p));
  return f;
}

bool has_sphere_at(const Scene& s, const Eigen::Vector3d& c) {
  for (const Sphere& x : all_of<Sphere>(s.primitives)) {
    if ((x.center - c).norm() < kTolerance) return true;
  }
  return false;
}

const Arrow* arrow_of(const Scene& s, const Color& color) {
  for (const Primitive& p : s.primitives) {
    const auto* a = std::get_if<Arrow>(&p);
    if (a && a->color.r == color.r && a->color.g == color.g && a->color.b == color.b) return a;
  }
  return nullptr;
}

constexpr double kPi = so3::kPi;
constexpr double kDeg = kPi / 180;
const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kY = Eigen::Vector3d::UnitY(),
                      kZ = Eigen::Vector3d::UnitZ();

bool same_color(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

// A preset with the named angle parameters set.
Figure angles_figure(const std::string& preset,
                     const std::vector<std::pair<std::string, double>>& angles) {
  Figure f{load_scene(preset), ParameterSet({})};
  f.params = ParameterSet(f.d.parameters);
  for (const auto& [name, value] : angles) f.params.set(name, ParameterValue(value));
  return f;
}

// A `frame` element as drawn: three consecutive arrows of its style's x, y, z colours from one
// origin, the columns of its rotation times its scale.
struct DrawnFrame {
  Eigen::Vector3d origin;
  Eigen::Matrix3d rotation;
};

// The frames drawn in one style, in the order of the scene's elements.
std::vector<DrawnFrame> frames_of(const Scene& s, const FrameStyle& style) {
  std::vector<DrawnFrame> out;
  const std::vector<Primitive>& ps = s.primitives;
  for (std::size_t i = 0; i + 2 < ps.size(); ++i) {
    std::array<const Arrow*, 3> a{};
    bool match = true;
    for (std::size_t k = 0; k < 3 && match; ++k) {
      a[k] = std::get_if<Arrow>(&ps[i + k]);
      match = a[k] && same_color(a[k]->color, parse_color(style.colors[k])) &&
              (a[k]->origin - a[0]->origin).norm() == 0;
    }
    if (!match) continue;
    DrawnFrame f{a[0]->origin, Eigen::Matrix3d()};
    for (int k = 0; k < 3; ++k) f.rotation.col(k) = a[k]->vector.normalized();
    out.push_back(f);
    i += 2;
  }
  return out;
}

const Label* label_of(const Scene& s, const std::string& text) {
  for (const Label& l : s.labels) {
    if (l.text == text) return &l;
  }
  return nullptr;
}

// The whole degrees a caption shows ("ψ = 40°"), in order.
std::vector<double> degrees_in(const std::string& caption) {
  static const std::regex number("(-?[0-9]+)°");  // std::regex matches the UTF-8 bytes of °
  std::vector<double> out;
  for (auto it = std::sregex_iterator(caption.begin(), caption.end(), number);
       it != std::sregex_iterator(); ++it) {
    out.push_back(std::stod((*it)[1].str()));
  }
  return out;
}

// The figure's text against the library: the caption's three angles (the parameters, in the
// sequence's letter order, to the nearest degree) give R through so3::euler_to_matrix to within
// their rounding, and the readout panel, switched on, is the panel of the library's R.
void expect_text_shows(Figure f, const std::array<double, 3>& angles, const std::string& seq,
                       const Eigen::Matrix3d& R) {
  f.params.set("readout", ParameterValue(true));
  const Scene s = f.at_still();
  const std::vector<double> shown = degrees_in(s.caption);
  ASSERT_EQ(shown.size(), 3u) << s.caption;
  double rounding = 0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(shown[i] - angles[i] / kDeg), 0.5) << i << ": " << s.caption;
    rounding += std::abs(shown[i] * kDeg - angles[i]);
  }
  const so3::Sequence sequence = so3::parse_sequence(seq);
  const Eigen::Vector3d shown_rad(shown[0] * kDeg, shown[1] * kDeg, shown[2] * kDeg);
  // Each elementary rotation is an isometry, so the distance is at most the angles' errors.
  EXPECT_LE(so3::distance(so3::euler_to_matrix(shown_rad, sequence), R), rounding + 1e-12)
      << s.caption;
  const Readout expected = make_readout(R, sequence);
  EXPECT_EQ(s.readout.lines, expected.lines);
  EXPECT_EQ(s.readout.warning, expected.warning);
}

class LectureFigures : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    std::mt19937 rng(static_cast<unsigned>(GetParam()));
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> a(0.1, 3.0);
    axis_ = Eigen::Vector3d(n(rng), n(rng), n(rng));
    p_ = Eigen::Vector3d(n(rng), n(rng), n(rng));
    angle_ = a(rng);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double& x : unit_) x = u(rng);  // drawn last: the draws above stay as they were
  }
  Eigen::Vector3d axis_, p_;
  double angle_ = 0;
  std::array<double, 3> unit_{};  // in [-1, 1], scaled to each preset's angle ranges
};

// axis-angle: the three arrows p cos φ, uuᵀ(1 − cos φ) p, û p sin φ stand head to tail from O
// and end at Rp = Rot(u, φ) p, where the Rp arrow and the orbit of p's tip end too.
TEST_P(LectureFigures, RodriguesVectorsSumToTheLibrarysRp) {
  const Scene s = figure("axis-angle", axis_, angle_, p_).at_still();
  const Eigen::Vector3d rp = so3::rot(axis_.normalized(), angle_) * p_;
  const Arrow* first = arrow_of(s, parse_color("#1b9e77"));
  const Arrow* second = arrow_of(s, parse_color("#1f5fd6"));
  const Arrow* third = arrow_of(s, parse_color("#c51b7d"));
  const Arrow* whole = arrow_of(s, parse_color("warning"));
  ASSERT_TRUE(first && second && third && whole);
  EXPECT_LT(first->origin.norm(), kTolerance);
  EXPECT_LT((second->origin - (first->origin + first->vector)).norm(), kTolerance);
  EXPECT_LT((third->origin - (second->origin + second->vector)).norm(), kTolerance);
  EXPECT_LT((third->origin + third->vector - rp).norm(), kTolerance);
  EXPECT_LT((whole->origin + whole->vector - rp).norm(), kTolerance);
  // The middle vector lies along u, the last is perpendicular to it and to p.
  EXPECT_LT(second->vector.cross(axis_).norm(), kTolerance * (1 + second->vector.norm()));
  EXPECT_LT(std::abs(third->vector.dot(axis_)), kTolerance);
}

// fixed-point-rotation: P′ is marked at R P, and the axis u is R's eigenvector for λ = 1.
TEST_P(LectureFigures, EulersTheoremPointMovesToTheLibrarysRP) {
  const Scene s = figure("fixed-point-rotation", axis_, angle_, p_).at_still();
  const Eigen::Matrix3d r = so3::rot(axis_.normalized(), angle_);
  EXPECT_TRUE(has_sphere_at(s, r * p_)) << "no marker at R p";
  EXPECT_LT((r * axis_.normalized() - axis_.normalized()).norm(), kTolerance);
}

// composition: the frames A, B, C, D are drawn with ᴬR_A = I, ᴬR_B = Rot(x, ψ),
// ᴬR_C = ᴬR_B ᴮR_C and ᴬR_D = ᴬR_B ᴮR_C ᶜR_D (Rot(y, φ), Rot(z, θ)) from so3's exp and compose;
// at each of B, C, D the frame before it stands faint, with the step's axis x_A, y_B, z_C
// through it. The product is the X-Y-Z Euler matrix of (ψ, φ, θ) (the readout's sequence).
TEST_P(LectureFigures, CompositionFramesAreTheLibrarysProducts) {
  const double psi = 2 * kPi * unit_[0], phi = 2 * kPi * unit_[1], theta = 2 * kPi * unit_[2];
  const Figure f = angles_figure("composition", {{"psi", psi}, {"phi", phi}, {"theta", theta}});
  const Scene s = f.at_still();
  const Eigen::Matrix3d A_R_B = so3::exp(psi * kX), B_R_C = so3::exp(phi * kY),
                        C_R_D = so3::exp(theta * kZ);
  const Eigen::Matrix3d A_R_C = so3::compose(A_R_B, B_R_C);
  const Eigen::Matrix3d A_R_D = so3::compose(A_R_C, C_R_D);
  const std::array<Eigen::Matrix3d, 4> expected{Eigen::Matrix3d::Identity(), A_R_B, A_R_C, A_R_D};

  const std::vector<DrawnFrame> body = frames_of(s, kBodyStyle);
  ASSERT_EQ(body.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EIGEN_NEAR(body[k].rotation, expected[k], kTolerance) << k;
  EXPECT_EIGEN_NEAR(body[3].rotation,
                    so3::euler_to_matrix({psi, phi, theta}, so3::parse_sequence("XYZ")),
                    kTolerance);

  const std::vector<DrawnFrame> ghosts = frames_of(s, kWorldStyle);
  ASSERT_EQ(ghosts.size(), 3u);
  const Color axis_grey = parse_color("#6b6b6b");
  std::vector<Arrow> axes;
  for (const Arrow& a : all_of<Arrow>(s.primitives)) {
    if (same_color(a.color, axis_grey)) axes.push_back(a);
  }
  ASSERT_EQ(axes.size(), 3u);
  const std::array<Eigen::Vector3d, 3> step_axis{kX, A_R_B * kY, A_R_C * kZ};
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT((ghosts[k].origin - body[k + 1].origin).norm(), kTolerance) << k;
    EXPECT_EIGEN_NEAR(ghosts[k].rotation, expected[k], kTolerance) << k;
    EXPECT_EIGEN_NEAR(axes[k].vector.normalized(), step_axis[k], kTolerance) << k;
    EXPECT_LT((axes[k].origin + 0.5 * axes[k].vector - body[k + 1].origin).norm(), kTolerance);
  }
}

TEST_P(LectureFigures, CompositionCaptionAndReadoutShowTheLibrarysRotation) {
  const double psi = 2 * kPi * unit_[0], phi = 2 * kPi * unit_[1], theta = 2 * kPi * unit_[2];
  const Eigen::Matrix3d A_R_D =
      so3::compose(so3::compose(so3::exp(psi * kX), so3::exp(phi * kY)), so3::exp(theta * kZ));
  expect_text_shows(angles_figure("composition", {{"psi", psi}, {"phi", phi}, {"theta", theta}}),
                    {psi, phi, theta}, "XYZ", A_R_D);
}

// so3::euler_to_matrix of (a, 0, 0), (a, b, 0) and (a, b, c) in the intrinsic sequence `seq`
// ("ZYZ"), each checked to be a turn about the moving frame's own axis of its letter (body-fixed):
// R1 = exp(a e₁), R2 = exp(b R1 e₂) R1, R3 = exp(c R2 e₃) R2.
std::array<Eigen::Matrix3d, 3> partial_rotations(const std::string& seq,
                                                 const Eigen::Vector3d& angles) {
  const so3::Sequence s = so3::parse_sequence(seq);
  auto axis = [&](int k) { return Eigen::Vector3d::Unit(seq[k] - 'X'); };
  const std::array<Eigen::Matrix3d, 3> r{
      so3::euler_to_matrix({angles[0], 0, 0}, s), so3::euler_to_matrix({angles[0], angles[1], 0}, s),
      so3::euler_to_matrix(angles, s)};
  EXPECT_EIGEN_NEAR(r[0], so3::exp(angles[0] * axis(0)), kTolerance);
  EXPECT_EIGEN_NEAR(r[1], so3::exp(angles[1] * (r[0] * axis(1))) * r[0], kTolerance);
  EXPECT_EIGEN_NEAR(r[2], so3::exp(angles[2] * (r[1] * axis(2))) * r[1], kTolerance);
  return r;
}

// euler-zyz: the fixed frame, x′y′z′ and x″y″z″ (faint) and the body frame x‴y‴z‴ are
// so3::euler_to_matrix of (0, 0, 0), (φ, 0, 0), (φ, θ, 0) and (φ, θ, ψ) in ZYZ; each turn is
// about the body axis of the frame before it (θ about y′, ψ about z″); the arcs of the axis tips
// run from the tip before each turn to the tip after it, about that axis.
TEST_P(LectureFigures, EulerZyzStepsAreTheLibrarysPartialSequences) {
  const double phi = 2 * kPi * unit_[0], theta = kPi * unit_[1], psi = 2 * kPi * unit_[2];
  const Scene s =
      angles_figure("euler-zyz", {{"phi", phi}, {"theta", theta}, {"psi", psi}}).at_still();
  // Body-fixed axes: a turn about the moving frame's own axis, R = Rz(φ) Ry(θ) Rz(ψ).
  const auto [R1, R2, R3] = partial_rotations("ZYZ", {phi, theta, psi});

  const std::vector<DrawnFrame> faint = frames_of(s, kWorldStyle);
  ASSERT_EQ(faint.size(), 3u);
  EXPECT_EIGEN_NEAR(faint[0].rotation, Eigen::Matrix3d::Identity(), kTolerance);
  EXPECT_EIGEN_NEAR(faint[1].rotation, R1, kTolerance);
  EXPECT_EIGEN_NEAR(faint[2].rotation, R2, kTolerance);
  const std::vector<DrawnFrame> body = frames_of(s, kBodyStyle);
  ASSERT_EQ(body.size(), 1u);
  EXPECT_EIGEN_NEAR(body[0].rotation, R3, kTolerance);

  std::vector<Tube> arcs;
  for (const Tube& t : all_of<Tube>(s.primitives)) {
    if (same_color(t.color, parse_color("warning"))) arcs.push_back(t);
  }
  ASSERT_EQ(arcs.size(), 3u);
  const double l = 1.2;  // the frames' scale
  struct Arc {
    Eigen::Vector3d from, to, axis;
  };
  const std::array<Arc, 3> expected{Arc{l * kX, l * R1.col(0), kZ},
                                    Arc{l * kZ, l * R2.col(2), R1.col(1)},
                                    Arc{l * R2.col(0), l * R3.col(0), R2.col(2)}};
  for (int k = 0; k < 3; ++k) {
    ASSERT_GE(arcs[k].points.size(), 2u);
    EXPECT_EIGEN_NEAR(arcs[k].points.front(), expected[k].from, kTolerance) << k;
    EXPECT_EIGEN_NEAR(arcs[k].points.back(), expected[k].to, kTolerance) << k;
    for (const Eigen::Vector3d& p : arcs[k].points) {  // a circle about the axis
      EXPECT_NEAR(p.norm(), l, kTolerance) << k;
      EXPECT_NEAR(p.dot(expected[k].axis), expected[k].from.dot(expected[k].axis), kTolerance)
          << k;
    }
  }
}

TEST_P(LectureFigures, EulerZyzCaptionAndReadoutShowTheLibrarysRotation) {
  const double phi = 2 * kPi * unit_[0], theta = kPi * unit_[1], psi = 2 * kPi * unit_[2];
  expect_text_shows(angles_figure("euler-zyz", {{"phi", phi}, {"theta", theta}, {"psi", psi}}),
                    {phi, theta, psi}, "ZYZ",
                    so3::euler_to_matrix({phi, theta, psi}, so3::parse_sequence("ZYZ")));
}

// euler-xyz-rpy: the aircraft's frame x_D y_D z_D is so3::euler_to_matrix((ψ, φ, θ), XYZ); the
// gimbal's rings stand where the partial sequences put them: the roll (outer) ring turns about
// the fixed x, the pitch (middle) ring about y of Rot(x, ψ), the yaw (inner) ring about z_D, each
// ring in the plane of its own axle and the next (outer normal z of (ψ, 0, 0), middle normal x of
// (ψ, φ, 0), inner normal y_D); "pitch φ" sits on the pitch axle, "yaw θ" on the yaw ring at −x_D.
TEST_P(LectureFigures, EulerXyzRpyGimbalIsTheLibrarysPartialSequences) {
  const double psi = 2 * kPi * unit_[0], phi = kPi * unit_[1], theta = 2 * kPi * unit_[2];
  const Scene s =
      angles_figure("euler-xyz-rpy", {{"psi", psi}, {"phi", phi}, {"theta", theta}}).at_still();
  const auto [R1, R2, R3] = partial_rotations("XYZ", {psi, phi, theta});

  const std::vector<DrawnFrame> body = frames_of(s, kBodyStyle);
  ASSERT_EQ(body.size(), 1u);
  EXPECT_EIGEN_NEAR(body[0].rotation, R3, kTolerance);

  using D = GimbalDimensions;
  const std::array<double, 3> radius{D::outer_radius, D::middle_radius, D::inner_radius};
  const std::array<Eigen::Vector3d, 3> normal{R1.col(2), R2.col(0), R3.col(1)};
  const std::array<Eigen::Vector3d, 3> axle{kX, R1.col(1), R2.col(2)};
  const std::vector<Ring> rings = all_of<Ring>(s.primitives);
  for (int k = 0; k < 3; ++k) {
    const auto ring = std::find_if(rings.begin(), rings.end(),
                                   [&](const Ring& r) { return r.radius == radius[k]; });
    ASSERT_NE(ring, rings.end()) << k;
    EXPECT_LT(ring->normal.normalized().cross(normal[k]).norm(), kTolerance) << k;
    EXPECT_LT(std::abs(ring->normal.normalized().dot(axle[k])), kTolerance) << k;
  }
  // The axles: the three longest segments centred on the gimbal, outer to inner.
  std::vector<Segment> axles;
  for (const Segment& x : all_of<Segment>(s.primitives)) {
    if ((0.5 * (x.a + x.b)).norm() < kTolerance) axles.push_back(x);
  }
  std::sort(axles.begin(), axles.end(), [](const Segment& p, const Segment& q) {
    return (p.b - p.a).norm() > (q.b - q.a).norm();
  });
  ASSERT_GE(axles.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT((axles[k].b - axles[k].a).normalized().cross(axle[k]).norm(), kTolerance) << k;
  }

  const Label* pitch = label_of(s, "pitch φ");
  const Label* yaw = label_of(s, "yaw θ");
  ASSERT_TRUE(pitch && yaw);
  EXPECT_EIGEN_NEAR(pitch->anchor, 1.62 * R1.col(1), kTolerance);
  EXPECT_EIGEN_NEAR(yaw->anchor, -(D::inner_radius + D::ring_thickness) * R3.col(0), kTolerance);
}

TEST_P(LectureFigures, EulerXyzRpyCaptionAndReadoutShowTheLibrarysRotation) {
  const double psi = 2 * kPi * unit_[0], phi = kPi * unit_[1], theta = 2 * kPi * unit_[2];
  expect_text_shows(
      angles_figure("euler-xyz-rpy", {{"psi", psi}, {"phi", phi}, {"theta", theta}}),
      {psi, phi, theta}, "XYZ",
      so3::euler_to_matrix({psi, phi, theta}, so3::parse_sequence("XYZ")));
}

INSTANTIATE_TEST_SUITE_P(RandomParameters, LectureFigures, ::testing::Range(1, 21));

}  // namespace
}  // namespace rotviz::scene

// The lecture figures' numbers come from the rotation library: each preset's geometry, for
// random parameters, agrees with so3::rot (Rodrigues through the library, not the scene's own
// expressions) to 1e-12. Issue 8, item 3.
#include "primitives_of.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "so3/so3.hpp"

#include <gtest/gtest.h>

#include <random>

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

class LectureFigures : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    std::mt19937 rng(static_cast<unsigned>(GetParam()));
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> a(0.1, 3.0);
    axis_ = Eigen::Vector3d(n(rng), n(rng), n(rng));
    p_ = Eigen::Vector3d(n(rng), n(rng), n(rng));
    angle_ = a(rng);
  }
  Eigen::Vector3d axis_, p_;
  double angle_ = 0;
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

INSTANTIATE_TEST_SUITE_P(RandomParameters, LectureFigures, ::testing::Range(1, 21));

}  // namespace
}  // namespace rotviz::scene

// Label placement (no overlaps, clear of taken boxes, inside the bounds, first place at the gap
// along `away`) and the occlusion test of label anchors behind occluder spheres.
#include "render/label_layout.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace rotviz {

std::ostream& operator<<(std::ostream& os, const Box& b) {
  return os << "[" << b.min.x() << ", " << b.min.y() << " + " << b.size.x() << "×" << b.size.y()
            << "]";
}

namespace {

// No two boxes overlap, none overlaps a taken box, every one is inside the bounds.
void expect_free(const std::vector<Box>& boxes, const Box& bounds, const std::vector<Box>& taken) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(boxes[i].inside(bounds)) << "box " << i << " " << boxes[i];
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(boxes[i].overlaps(boxes[j]))
          << "boxes " << j << " " << boxes[j] << " and " << i << " " << boxes[i];
    }
    for (const Box& t : taken) {
      EXPECT_FALSE(boxes[i].overlaps(t)) << "box " << i << " " << boxes[i] << " on taken " << t;
    }
  }
}

// min over the box of (p − anchor)·d: the distance of the box's nearest point along d.
double support_distance(const Box& b, const Eigen::Vector2d& anchor, const Eigen::Vector2d& d) {
  double best = 1e300;
  for (int cx = 0; cx < 2; ++cx) {
    for (int cy = 0; cy < 2; ++cy) {
      const Eigen::Vector2d corner(cx ? b.max().x() : b.min.x(), cy ? b.max().y() : b.min.y());
      best = std::min(best, (corner - anchor).dot(d));
    }
  }
  return best;
}

const Box kBounds{{0, 0}, {640, 360}};

TEST(BoxGeometry, OverlapsAndInside) {
  const Box a{{0, 0}, {10, 10}};
  EXPECT_TRUE(a.overlaps(Box{{5, 5}, {10, 10}}));
  EXPECT_FALSE(a.overlaps(Box{{10, 0}, {5, 5}}));  // touching edges do not overlap
  EXPECT_FALSE(a.overlaps(Box{{0, 11}, {5, 5}}));
  EXPECT_TRUE(Box({{2, 2}, {3, 3}}).inside(a));
  EXPECT_FALSE(Box({{8, 2}, {3, 3}}).inside(a));
}

TEST(PlaceLabels, FirstPlaceIsAtTheGapAlongAway) {
  const Eigen::Vector2d anchor(300, 200);
  const Eigen::Vector2d size(24, 12);
  const double gap = 5;
  // Along +x: the left edge at anchor.x + gap, centred vertically.
  Box b = place_labels({{anchor, {2, 0}, size}}, gap, kBounds, {})[0];
  EXPECT_NEAR(b.min.x(), anchor.x() + gap, 1e-9);
  EXPECT_NEAR(b.min.y() + 0.5 * size.y(), anchor.y(), 1e-9);
  // Up the screen (y down): the bottom edge at anchor.y − gap.
  b = place_labels({{anchor, {0, -7}, size}}, gap, kBounds, {})[0];
  EXPECT_NEAR(b.max().y(), anchor.y() - gap, 1e-9);
  EXPECT_NEAR(b.min.x() + 0.5 * size.x(), anchor.x(), 1e-9);
  // Any direction: the box's nearest point along d is at the gap, its centre on the ray.
  for (double a_deg = 0; a_deg < 360; a_deg += 25) {
    const Eigen::Vector2d d(std::cos(a_deg * M_PI / 180), std::sin(a_deg * M_PI / 180));
    b = place_labels({{anchor, 3.0 * d, size}}, gap, kBounds, {})[0];
    EXPECT_NEAR(support_distance(b, anchor, d), gap, 1e-9) << a_deg << "°";
    const Eigen::Vector2d c = b.min + 0.5 * b.size - anchor;
    EXPECT_NEAR(c.x() * d.y() - c.y() * d.x(), 0.0, 1e-9) << a_deg << "°";
    EXPECT_GT(c.dot(d), 0.0);
    EXPECT_EQ(b.size, size);
  }
  // No direction: above right, along (1, −1)/√2.
  b = place_labels({{anchor, {0, 0}, size}}, gap, kBounds, {})[0];
  const Eigen::Vector2d up_right(std::sqrt(0.5), -std::sqrt(0.5));
  EXPECT_NEAR(support_distance(b, anchor, up_right), gap, 1e-9);
  EXPECT_GT(b.min.x(), anchor.x());
  EXPECT_LT(b.max().y(), anchor.y());
}

TEST(PlaceLabels, KeptInsideTheBounds) {
  // Anchors at the edges and corners, pushed outwards.
  const std::vector<LabelRequest> labels{{{638, 180}, {1, 0}, {30, 12}},
                                         {{2, 2}, {-1, -1}, {30, 12}},
                                         {{320, 359}, {0, 1}, {30, 12}},
                                         {{639, 1}, {0, 0}, {30, 12}}};
  expect_free(place_labels(labels, 4, kBounds, {}), kBounds, {});
}

TEST(PlaceLabels, AvoidsEachOtherAndTakenBoxes) {
  // A title across the top and a panel at the left; the first places of these labels overlap
  // them (and each other), turned places are free.
  const std::vector<Box> taken{{{200, 10}, {240, 24}}, {{10, 10}, {150, 200}}};
  const std::vector<LabelRequest> labels{{{300, 36}, {1, 0}, {20, 14}},
                                         {{175, 100}, {-1, 0}, {20, 14}},
                                         {{300, 38}, {1, 0}, {20, 14}}};
  for (const LabelRequest& l : labels) {
    const Box first = place_labels({l}, 4, kBounds, {})[0];
    EXPECT_TRUE(first.overlaps(taken[0]) || first.overlaps(taken[1])) << first;
  }
  const std::vector<Box> boxes = place_labels(labels, 4, kBounds, taken);
  ASSERT_EQ(boxes.size(), labels.size());
  expect_free(boxes, kBounds, taken);
}

TEST(PlaceLabels, RandomScenesHaveNoOverlaps) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> x(40, 600), y(40, 320), s(-1, 1), w(10, 40);
  const std::vector<Box> taken{{{220, 10}, {200, 20}}};
  for (int scene = 0; scene < 50; ++scene) {
    std::vector<LabelRequest> labels;
    for (int i = 0; i < 8; ++i)
      labels.push_back({{x(rng), y(rng)}, {s(rng), s(rng)}, {w(rng), 14}});
    SCOPED_TRACE("scene " + std::to_string(scene));
    expect_free(place_labels(labels, 4, kBounds, taken), kBounds, taken);
  }
}

// Several labels at one anchor (the tips of a frame seen end-on): with room around, all are
// placed apart.
TEST(PlaceLabels, CrowdedAnchorStillYieldsDisjointBoxes) {
  for (int n : {2, 3, 4, 6}) {
    for (const Eigen::Vector2d& away : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)}) {
      const std::vector<LabelRequest> labels(n, LabelRequest{{320, 180}, away, {18, 14}});
      SCOPED_TRACE(std::to_string(n) + " labels, away " + std::to_string(away.x()));
      expect_free(place_labels(labels, 4, kBounds, {}), kBounds, {});
    }
  }
}

// --- hidden_from_viewer -----------------------------------------------------------------------

// Whether an occluder of `s` hides `p` from its camera (the image size plays no part).
bool hidden_from_viewer(const Eigen::Vector3d& p, const scene::Scene& s) {
  return rotviz::hidden_from_viewer(p, s, scene::CameraView(s.camera, 640, 360));
}

// Eye on +x at distance 5 looking at the origin; a unit occluder sphere at the origin.
scene::Scene sphere_scene(scene::Projection projection, bool occluder = true) {
  scene::Scene s;
  s.camera.projection = projection;
  s.camera.azimuth = 0;
  s.camera.elevation = 0;
  s.camera.distance = 5;
  s.camera.target = Eigen::Vector3d::Zero();
  scene::Sphere sphere;
  sphere.radius = 1;
  sphere.occluder = occluder;
  s.primitives.push_back(sphere);
  return s;
}

TEST(HiddenFromViewer, BehindAndInFrontOfTheSphere) {
  for (scene::Projection p : {scene::Projection::perspective, scene::Projection::orthographic}) {
    const scene::Scene s = sphere_scene(p);
    SCOPED_TRACE(p == scene::Projection::perspective ? "perspective" : "orthographic");
    ASSERT_TRUE(s.camera.eye().isApprox(Eigen::Vector3d(5, 0, 0)));
    EXPECT_TRUE(hidden_from_viewer({-2, 0, 0}, s));         // behind
    EXPECT_TRUE(hidden_from_viewer({-1, 0, 0}, s));         // on the back surface
    EXPECT_TRUE(hidden_from_viewer({0, 0, 0}, s));          // inside
    EXPECT_TRUE(hidden_from_viewer({-1.5, 0.3, -0.2}, s));  // behind, off axis
    EXPECT_FALSE(hidden_from_viewer({2, 0, 0}, s));         // in front
    EXPECT_FALSE(hidden_from_viewer({1, 0, 0}, s));         // on the front surface
    const Eigen::Vector3d front = Eigen::Vector3d(1, 0.5, 0.3).normalized();
    EXPECT_FALSE(hidden_from_viewer(front, s));  // on the front surface, off axis
    EXPECT_TRUE(hidden_from_viewer(Eigen::Vector3d(-front.x(), front.y(), front.z()), s));
    EXPECT_FALSE(hidden_from_viewer({-2, 0, 1.5}, s));  // behind but beside it
    EXPECT_FALSE(hidden_from_viewer({6, 0, 0}, s));     // behind the eye is not hidden
  }
}

// A point whose ray to the eye crosses the sphere though it lies outside the sphere's
// silhouette cylinder: hidden in perspective only. From (−2, 1.2, 0) towards the eye at (5, 0, 0)
// the line passes 0.845 from the centre; along +x it stays 1.2 away.
TEST(HiddenFromViewer, PerspectiveAndOrthographicDiffer) {
  const Eigen::Vector3d p(-2, 1.2, 0);
  EXPECT_TRUE(hidden_from_viewer(p, sphere_scene(scene::Projection::perspective)));
  EXPECT_FALSE(hidden_from_viewer(p, sphere_scene(scene::Projection::orthographic)));
}

TEST(HiddenFromViewer, OnlyOccludersHide) {
  for (scene::Projection p : {scene::Projection::perspective, scene::Projection::orthographic}) {
    const scene::Scene s = sphere_scene(p, false);
    EXPECT_FALSE(hidden_from_viewer({-2, 0, 0}, s));
    EXPECT_FALSE(hidden_from_viewer({-1, 0, 0}, s));
  }
  EXPECT_FALSE(hidden_from_viewer({-2, 0, 0}, scene::Scene{}));  // no spheres at all
}

TEST(CapsuleGeometry, SegmentAgainstTheGrownBox) {
  const Box box{{10, 10}, {20, 10}};  // x 10..30, y 10..20
  EXPECT_TRUE((Capsule{{0, 15}, {40, 15}, 0}).overlaps(box));   // straight through
  EXPECT_FALSE((Capsule{{0, 25}, {40, 25}, 0}).overlaps(box));  // 5 px below
  EXPECT_TRUE((Capsule{{0, 25}, {40, 25}, 6}).overlaps(box));   // ... within its radius
  EXPECT_FALSE((Capsule{{0, 0}, {5, 5}, 4}).overlaps(box));     // ends before the corner
  EXPECT_TRUE((Capsule{{20, 15}, {20, 15}, 1}).overlaps(box));  // a disc inside
  EXPECT_TRUE((Capsule{{35, 0}, {35, 40}, 5}).overlaps(box));   // vertical, touching
  EXPECT_FALSE((Capsule{{36, 0}, {36, 40}, 5}).overlaps(box));
}

// A thick line across the first place moves the label off it; with no room clear of the figure
// within reach, the label takes the place clear of the other text only.
TEST(PlaceLabels, KeepsClearOfTheFigureWhereItCan) {
  const Box bounds{{0, 0}, {400, 300}};
  const LabelRequest l{{200, 150}, {1, 0}, {40, 20}};
  const std::vector<Box> alone = place_labels({l}, 4, bounds, {});
  const Capsule across{{alone[0].min.x() + 20, 0}, {alone[0].min.x() + 20, 300}, 3};
  const std::vector<Box> moved = place_labels({l}, 4, bounds, {}, {across});
  EXPECT_TRUE(alone[0].overlaps(Box{{across.a.x() - 3, 0}, {6, 300}}));
  EXPECT_FALSE(across.overlaps(moved[0])) << moved[0];
  EXPECT_LT((moved[0].min - l.anchor).norm(), 4 + 5 * 10 + 45) << "it stays near its anchor";
  // Everything within reach is figure: the label keeps the place it had without a figure.
  const Capsule everywhere{{0, 150}, {400, 150}, 400};
  const std::vector<Box> fallback = place_labels({l}, 4, bounds, {}, {everywhere});
  EXPECT_TRUE(fallback[0].min.isApprox(alone[0].min)) << fallback[0] << " vs " << alone[0];
}

// figure_capsules: an opaque arrow gives its shaft and head, a translucent sphere and a line
// thinner than `thin` give nothing.
TEST(FigureCapsules, OpaqueAndThickOnly) {
  scene::Scene s = sphere_scene(scene::Projection::orthographic, false);
  s.primitives.clear();
  scene::Arrow arrow;
  arrow.origin = Eigen::Vector3d(0, -1, 0);
  arrow.vector = Eigen::Vector3d(0, 2, 0);
  arrow.radius = 0.05;
  s.primitives.push_back(arrow);
  scene::Sphere glass;
  glass.radius = 1;
  glass.color.a = 0.4f;
  s.primitives.push_back(glass);
  scene::Tube thin;
  thin.points = {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 0, 1)};
  thin.radius = 0.001;
  s.primitives.push_back(thin);
  const std::vector<Capsule> c =
      figure_capsules(s, scene::CameraView(s.camera, 400, 400), 1.0, 2.0);
  ASSERT_EQ(c.size(), 2u) << "shaft and head of the arrow only";
  EXPECT_GT(c[0].radius, 2.0 + 1.0);  // the shaft's pixel radius plus the margin
  EXPECT_NEAR((c[0].a - c[1].b).norm(), (c[0].a - c[0].b).norm() + (c[1].a - c[1].b).norm(), 1e-9);
}

// A long tube is followed by at most kMaxTubeCapsules chords, from its first point to its last.
TEST(FigureCapsules, LongTubesAreBounded) {
  scene::Scene s = sphere_scene(scene::Projection::orthographic, false);
  s.primitives.clear();
  scene::Tube tube;
  tube.radius = 0.02;
  const int n = 100001;
  for (int i = 0; i < n; ++i) tube.points.emplace_back(0, -1 + 2.0 * i / (n - 1), 0.1 * std::sin(i * 0.01));
  s.primitives.push_back(tube);
  const std::vector<Capsule> c =
      figure_capsules(s, scene::CameraView(s.camera, 400, 400), 1.0, 2.0);
  EXPECT_LE(c.size(), kMaxTubeCapsules);
  EXPECT_GT(c.size(), kMaxTubeCapsules / 2);
  Eigen::Vector2d first, last;
  const Eigen::Matrix4d vp = s.camera.projection_matrix(1.0) * s.camera.view();
  const Eigen::Vector4d a = vp * tube.points.front().homogeneous(), b = vp * tube.points.back().homogeneous();
  first = Eigen::Vector2d((a.x() / a.w() * 0.5 + 0.5) * 400, (0.5 - a.y() / a.w() * 0.5) * 400);
  last = Eigen::Vector2d((b.x() / b.w() * 0.5 + 0.5) * 400, (0.5 - b.y() / b.w() * 0.5) * 400);
  EXPECT_LT((c.front().a - first).norm(), 1e-9);
  EXPECT_LT((c.back().b - last).norm(), 1e-9);
}

// Beyond kMaxFigureCapsules in all (here rings, 48 chords each) the figure gives no capsules.
TEST(FigureCapsules, TooManyGiveNone) {
  scene::Scene s = sphere_scene(scene::Projection::orthographic, false);
  s.primitives.clear();
  scene::Ring ring;
  ring.normal = Eigen::Vector3d::UnitX();
  ring.radius = 0.5;
  ring.thickness = 0.05;
  const scene::CameraView view(s.camera, 400, 400);
  const std::size_t rings = kMaxFigureCapsules / 48;
  for (std::size_t i = 0; i < rings; ++i) s.primitives.push_back(ring);
  EXPECT_EQ(figure_capsules(s, view, 1.0, 2.0).size(), rings * 48);
  s.primitives.push_back(ring);
  EXPECT_TRUE(figure_capsules(s, view, 1.0, 2.0).empty());
}

}  // namespace
}  // namespace rotviz

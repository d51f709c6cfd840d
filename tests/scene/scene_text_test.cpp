// Figure text in the scene model: the reserved parameters labels/title/readout, the labels of
// every element at their documented anchors (computed here with Eigen), the label element,
// strict keys, and the `singular`/`away` variables of Euler rotation specs.
#include "scene/evaluate.hpp"
#include "scene/gimbal.hpp"
#include "scene/preset.hpp"
#include "scene/primitives_of.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error_of.hpp"
#include "so3/eigen_matchers.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace rotviz::scene {
namespace {

std::string with_elements(const std::string& elements, const std::string& extra = "") {
  return R"({"name": "s", )" + extra + R"("elements": [)" + elements + "]}";
}

Scene evaluate_json(const std::string& json, const std::vector<std::string>& assignments = {},
                    int frame = 0) {
  const SceneDescription d = parse_scene(json, "test.json");
  ParameterSet params(d.parameters);
  for (const std::string& a : assignments) params.set(a, false);
  return evaluate(d, params, frame);
}

const ParameterSpec* find_parameter(const SceneDescription& d, const std::string& name) {
  for (const ParameterSpec& p : d.parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const Label* find_label(const Scene& s, const std::string& text) {
  for (const Label& l : s.labels) {
    if (l.text == text) return &l;
  }
  ADD_FAILURE() << "no label '" << text << "'";
  return nullptr;
}

const Eigen::Vector3d kAxis = Eigen::Vector3d(1, 2, 2).normalized();
const char* const kRotation = R"({"axis_angle": {"axis": [1, 2, 2], "angle": 0.7}})";
Eigen::Matrix3d rotation() {
  return Eigen::AngleAxisd(0.7, kAxis).toRotationMatrix();
}

TEST(TextParameters, EveryParsedSceneHasLabelsAndTitle) {
  const SceneDescription d = parse_scene(R"({"name": "m"})", "m.json");
  for (const char* name : {"labels", "title"}) {
    const ParameterSpec* p = find_parameter(d, name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_EQ(p->type, ParameterType::boolean);
    EXPECT_EQ(std::get<bool>(p->default_value), true);
  }
  EXPECT_EQ(find_parameter(d, "readout"), nullptr);  // only with a "readout" block
  EXPECT_FALSE(d.readout.has_value());
}

TEST(TextParameters, ReadoutBlockAddsTheReadoutParameter) {
  const std::string block =
      R"("readout": {"rotation": {"quat": [1, 0, 0, 0]}, "sequence": "XYZ"}, )";
  const SceneDescription d = parse_scene(with_elements("", block), "r.json");
  const ParameterSpec* p = find_parameter(d, "readout");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(std::get<bool>(p->default_value), true);  // "show" defaults to true
  const std::string hidden =
      R"("readout": {"rotation": "identity", "sequence": "XYZ", "show": false}, )";
  const SceneDescription h = parse_scene(with_elements("", hidden), "r.json");
  EXPECT_EQ(std::get<bool>(find_parameter(h, "readout")->default_value), false);
  EXPECT_TRUE(evaluate_json(with_elements("", hidden)).readout.lines.empty());
  const Scene shown = evaluate_json(with_elements("", hidden), {"readout=true"});
  ASSERT_FALSE(shown.readout.lines.empty());
  EXPECT_NE(shown.readout.lines[4].find("Euler XYZ"), std::string::npos) << shown.readout.lines[4];
}

TEST(TextParameters, DeclaringAReservedNameIsAnError) {
  for (const char* name : {"labels", "title"}) {
    const std::string json = std::string(R"({"name": "s", "parameters": [{"name": ")") + name +
                             R"(", "type": "boolean", "default": true}]})";
    const std::string e = error_of([&] { parse_scene(json, "s.json"); });
    EXPECT_TRUE(contains(e, "reserved")) << e;
    EXPECT_TRUE(contains(e, name)) << e;
  }
  const std::string json =
      R"({"name": "s", "parameters": [{"name": "readout", "type": "boolean", "default": true}],
          "readout": {"rotation": "identity"}})";
  const std::string e = error_of([&] { parse_scene(json, "s.json"); });
  EXPECT_TRUE(contains(e, "reserved")) << e;
  EXPECT_TRUE(contains(e, "readout")) << e;
}

TEST(TextParameters, LabelsFalseGivesNoLabelsTitleFalseNoTitleOrCaption) {
  const SceneDescription d = load_scene("rotating-frame");
  ParameterSet params(d.parameters);
  const Scene on = evaluate(d, params, 30);
  EXPECT_FALSE(on.labels.empty());
  EXPECT_EQ(on.title, d.title);
  EXPECT_FALSE(on.caption.empty());
  params.set("labels=false", false);
  const Scene no_labels = evaluate(d, params, 30);
  EXPECT_TRUE(no_labels.labels.empty());
  EXPECT_EQ(no_labels.title, d.title);
  EXPECT_EQ(no_labels.primitives.size(), on.primitives.size());  // geometry unchanged
  params.set("title=false", false);
  const Scene bare = evaluate(d, params, 30);
  EXPECT_TRUE(bare.title.empty());
  EXPECT_TRUE(bare.caption.empty());
  EXPECT_TRUE(bare.readout.lines.empty());  // the preset's readout is off by default
}

TEST(TextParameters, CaptionIsFilledInPerFrame) {
  // rotating-frame: "|ω| t = {angle * t / deg:.0f}°", a 120-frame loop of 2π: t = f / 120.
  const SceneDescription d = load_scene("rotating-frame");
  const ParameterSet params(d.parameters);
  for (int f : {0, 30, 45, 100}) {
    const std::string degrees = std::to_string(static_cast<int>(std::lround(360.0 * f / 120)));
    const std::string caption = evaluate(d, params, f).caption;
    EXPECT_NE(caption.find("= " + degrees + "°"), std::string::npos) << f << ": " << caption;
  }
}

TEST(ElementLabels, FrameLabelsAtTheTips) {
  const Scene s = evaluate_json(with_elements(
      std::string(
          R"({"type": "frame", "origin": [1, -2, 0.5], "scale": 1.5, "labels": ["x'", "y_1", "{2 * 3}"], "rotation": )") +
      kRotation + "}"));
  ASSERT_EQ(s.labels.size(), 3u);
  const Eigen::Matrix3d r = rotation();
  const char* const texts[3] = {"x'", "y_1", "6"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.labels[i].text, texts[i]);
    EXPECT_EIGEN_NEAR(s.labels[i].anchor, Eigen::Vector3d(1, -2, 0.5) + 1.5 * r.col(i), 1e-12);
    EXPECT_EIGEN_NEAR(s.labels[i].away.normalized(), r.col(i), 1e-12);
  }
  // Without "labels" a frame has none.
  EXPECT_TRUE(evaluate_json(with_elements(R"({"type": "frame"})")).labels.empty());
}

TEST(ElementLabels, ArrowAxisSphereRing) {
  const Scene s = evaluate_json(with_elements(
      R"({"type": "arrow", "from": [1, 0, 0], "to": [1, 2, 3], "label": "v"},
         {"type": "axis", "direction": [0, 3, 4], "through": [1, 1, 0], "length": 2, "label": "u"},
         {"type": "sphere", "center": [0, 3, 4], "radius": 0.5, "label": "p"},
         {"type": "ring", "center": [0, 0, 1], "normal": [1, 0, 1], "radius": 2, "thickness": 0.1, "label": "c"},
         {"type": "ring", "center": [0, 0, 0], "normal": [0, 0, 1], "radius": 1, "label": "flat"})"));
  ASSERT_EQ(s.labels.size(), 5u);
  const Label* v = find_label(s, "v");
  ASSERT_NE(v, nullptr);
  EXPECT_EIGEN_NEAR(v->anchor, Eigen::Vector3d(1, 2, 3), 1e-12);
  EXPECT_EIGEN_NEAR(v->away.normalized(), Eigen::Vector3d(0, 2, 3).normalized(), 1e-12);
  const Label* u = find_label(s, "u");
  ASSERT_NE(u, nullptr);
  EXPECT_EIGEN_NEAR(u->anchor, Eigen::Vector3d(1, 1, 0) + 2 * Eigen::Vector3d(0, 0.6, 0.8), 1e-12);
  const Label* p = find_label(s, "p");
  ASSERT_NE(p, nullptr);  // beside the sphere, away from the origin
  EXPECT_EIGEN_NEAR(p->anchor, Eigen::Vector3d(0, 3, 4) * (1 + 0.5 / 5), 1e-12);
  // The ring's highest point: the centre plus (radius + thickness) along world z projected into
  // the ring's plane; for normal (1, 0, 1)/√2 that is (−1, 0, 1)/√2.
  const Label* c = find_label(s, "c");
  ASSERT_NE(c, nullptr);
  EXPECT_EIGEN_NEAR(c->anchor,
                    Eigen::Vector3d(0, 0, 1) + 2.1 * Eigen::Vector3d(-1, 0, 1) / std::sqrt(2.0),
                    1e-12);
  const Label* flat = find_label(s, "flat");
  ASSERT_NE(flat, nullptr);  // a level ring: its +x point
  EXPECT_EIGEN_NEAR(flat->anchor, Eigen::Vector3d(1.02, 0, 0), 1e-12);
}

TEST(ElementLabels, TrailLabelAtTheMiddleOfTheDrawnPart) {
  const Scene s = evaluate_json(with_elements(
      R"({"type": "trail", "point": [1, 0, 0], "from": 0, "to": 1, "samples": 65, "label": "path",
          "rotation": {"axis_angle": {"axis": [0, 0, 1], "angle": "pi * t"}}})"));
  ASSERT_EQ(s.labels.size(), 1u);
  // The trail from t = 0 to 1 of Rz(π t) (1, 0, 0): the middle sample is at t = 1/2, (0, 1, 0).
  EXPECT_EIGEN_NEAR(s.labels[0].anchor, Eigen::Vector3d(0, 1, 0), 1e-9);
  EXPECT_EIGEN_NEAR(s.labels[0].away.normalized(), Eigen::Vector3d(0, 1, 0), 1e-9);
}

TEST(ElementLabels, OrbitLabelsBesidePAndRp) {
  const Scene s = evaluate_json(with_elements(
      R"({"type": "orbit", "axis": [0, 0, 2], "angle": "pi", "point": [0, 0.6, 0.8],
          "to": 0.5, "radius": 0.02, "labels": ["p_0", "R p"]})"));
  ASSERT_EQ(s.labels.size(), 2u);
  const double marker = 3.5 * 0.02;
  const Eigen::Vector3d p(0, 0.6, 0.8);
  const Eigen::Vector3d rp = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()) * p;
  const Label* l0 = find_label(s, "p_0");
  const Label* l1 = find_label(s, "R p");
  ASSERT_TRUE(l0 && l1);
  EXPECT_EIGEN_NEAR(l0->anchor, p + marker * p.normalized(), 1e-12);
  EXPECT_EIGEN_NEAR(l1->anchor, rp + marker * rp.normalized(), 1e-12);
  const std::string e = error_of([] {
    parse_scene(with_elements(
                    R"({"type": "orbit", "axis": [0, 0, 1], "point": [1, 0, 0], "labels": ["p"]})"),
                "o.json");
  });
  EXPECT_TRUE(contains(e, "labels: expected exactly 2 strings")) << e;
}

TEST(ElementLabels, GimbalLabelsNameTheRingsAndTheBodyAxes) {
  const std::string gimbal =
      R"({"type": "gimbal", "sequence": "ZYZ", "origin": [0.5, 0, 0], "scale": 2, "frame": 1,
          "angles": [0.3, 0.8, -0.4]})";
  const Scene s = evaluate_json(with_elements(gimbal));
  ASSERT_EQ(s.labels.size(), 6u);
  const double radii[3] = {GimbalDimensions::outer_radius, GimbalDimensions::middle_radius,
                           GimbalDimensions::inner_radius};
  const char* const names[3] = {"φ", "θ", "ψ"};
  for (int n = 0; n < 3; ++n) {
    const Label* l = find_label(s, names[n]);
    ASSERT_NE(l, nullptr);
    EXPECT_NEAR((l->anchor - Eigen::Vector3d(0.5, 0, 0)).norm(),
                2 * (radii[n] + GimbalDimensions::mark_radius), 1e-12)
        << names[n];
  }
  // The body triad's tips: origin + scale · frame_length · R.col(i), R = Rz Ry Rz.
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  const char* const axes[3] = {"x'", "y'", "z'"};
  for (int i = 0; i < 3; ++i) {
    const Label* l = find_label(s, axes[i]);
    ASSERT_NE(l, nullptr);
    EXPECT_EIGEN_NEAR(l->anchor,
                      Eigen::Vector3d(0.5, 0, 0) + 2 * GimbalDimensions::frame_length * r.col(i),
                      1e-9);
  }
  std::string off = gimbal;
  off.insert(off.size() - 1, R"(, "labels": 0)");
  EXPECT_TRUE(evaluate_json(with_elements(off)).labels.empty());
  EXPECT_TRUE(evaluate_json(with_elements(gimbal), {"labels=false"}).labels.empty());
}

TEST(ElementLabels, LabelElement) {
  const Scene s = evaluate_json(with_elements(
      R"({"type": "label", "at": "[1, 2, 3] * k", "away": [0, 0, 1], "text": "k = {k:.1f}",
          "color": "axis"})",
      R"("parameters": [{"name": "k", "type": "number", "default": 2}], )"));
  ASSERT_EQ(s.labels.size(), 1u);
  EXPECT_EQ(s.labels[0].text, "k = 2.0");
  EXPECT_EIGEN_NEAR(s.labels[0].anchor, Eigen::Vector3d(2, 4, 6), 1e-12);
  EXPECT_EIGEN_NEAR(s.labels[0].away, Eigen::Vector3d(0, 0, 1), 1e-12);
  EXPECT_TRUE(s.primitives.empty());
  const std::string e = error_of(
      [] { parse_scene(with_elements(R"({"type": "label", "at": [0, 0, 0]})"), "l.json"); });
  EXPECT_TRUE(contains(e, "text")) << e;
  const std::string bad_template = error_of([] {
    parse_scene(with_elements(R"({"type": "label", "at": [0, 0, 0], "text": "{x"})"), "l.json");
  });
  EXPECT_TRUE(contains(bad_template, "never closed")) << bad_template;
  EXPECT_TRUE(contains(bad_template, "elements[0]")) << bad_template;
}

TEST(ElementLabels, UnknownKeysAreStillErrors) {
  for (const char* element :
       {R"({"type": "frame", "label": "x"})",
        R"({"type": "arrow", "to": [1, 0, 0], "labels": ["a"]})",
        R"({"type": "axis", "direction": [1, 0, 0], "text": "u"})",
        R"({"type": "sphere", "labels": "p"})",
        R"({"type": "tube", "points": [[0,0,0],[1,0,0]], "label": "t"})",
        R"({"type": "label", "at": [0, 0, 0], "text": "a", "label": "b"})",
        R"({"type": "gimbal", "sequence": "ZYZ", "angles": [0, 1, 0], "label": "g"})"}) {
    const std::string e = error_of([&] { parse_scene(with_elements(element), "k.json"); });
    EXPECT_TRUE(contains(e, "elements[0]")) << element << ": " << e;
  }
  const std::string e = error_of(
      [] { parse_scene(with_elements(R"({"type": "frame", "labels": ["x", "y"]})"), "k.json"); });
  EXPECT_TRUE(contains(e, "labels: expected exactly 3 strings")) << e;
}

// `singular + away * d` is a middle angle at distance d from the singularity for every sequence.
TEST(EulerSpec, SingularAndAwayVariables) {
  struct Case {
    const char* seq;
    Eigen::Matrix3d expected;
  };
  const Case cases[] = {
      {"XYZ", Eigen::AngleAxisd(0.5 * M_PI - 0.1, Eigen::Vector3d::UnitY()).toRotationMatrix()},
      {"ZYZ", Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix()},
      {"zxz", Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix()},
      {"ZXY", Eigen::AngleAxisd(0.5 * M_PI - 0.1, Eigen::Vector3d::UnitX()).toRotationMatrix()},
  };
  for (const Case& c : cases) {
    const Scene s = evaluate_json(with_elements(
        std::string(
            R"({"type": "frame", "labels": ["a", "b", "c"], "rotation": {"euler": {"seq": ")") +
        c.seq + R"(", "angles": [0, "singular + away * 0.1", 0]}}})"));
    ASSERT_EQ(s.labels.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EIGEN_NEAR(s.labels[i].anchor, c.expected.col(i), 1e-12) << c.seq;
    }
  }
}

}  // namespace
}  // namespace rotviz::scene

#pragma once
// A scene file (or preset) as read from JSON: its parameters, timeline, camera and elements,
// with expressions still unevaluated. evaluate() turns it into a Scene for one frame.
// The format is documented in docs/scene-format.md; `rotviz schema` prints it as a JSON Schema.
#include "scene/color.hpp"
#include "scene/definitions.hpp"
#include "scene/expression.hpp"
#include "scene/field_table.hpp"
#include "scene/gimbal.hpp"
#include "scene/orbit.hpp"
#include "scene/quaternion_path.hpp"
#include "scene/sphere_grid.hpp"
#include "scene/parameter.hpp"
#include "scene/readout.hpp"
#include "scene/text_template.hpp"
#include "scene/rotation_spec.hpp"
#include "scene/scene.hpp"
#include "scene/timeline.hpp"

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace rotviz::scene {

/// Three arrows x, y, z (red, green, blue) for the columns of R, from `origin`.
/// Style "world": muted and thin; "body": saturated.
struct FrameElement {
  RotationSpec rotation;
  Expression origin = Expression::constant(Eigen::Vector3d::Zero());
  Expression scale = Expression::constant(1.0);
  bool world = false;
  std::vector<TextTemplate> labels = std::vector<TextTemplate>(3);  // at the x, y, z tips, e.g. x′ y′ z′ for a body frame
};

struct ArrowElement {
  Expression from = Expression::constant(Eigen::Vector3d::Zero());
  Expression to = Expression::constant(Eigen::Vector3d::UnitX());
  Expression radius = Expression::constant(0.02);
  Color color;
  TextTemplate label;  // at the tip
};

/// A rotation axis: a thin line through `through` along ±direction, with a head at the + end.
struct AxisElement {
  Expression direction = Expression::constant(Eigen::Vector3d::UnitZ());
  Expression through = Expression::constant(Eigen::Vector3d::Zero());
  Expression length = Expression::constant(1.5);  // from the point to each end
  Color color;
  TextTemplate label;  // at the + end
};

struct SphereElement {
  Expression center = Expression::constant(Eigen::Vector3d::Zero());
  Expression radius = Expression::constant(0.05);
  Color color;
  bool occluder = false;  // hides the back parts of `hidden` curves (see scene::Sphere)
  TextTemplate label;     // beside it, away from the origin
};

struct TubeElement {
  std::vector<Expression> points;
  Expression radius = Expression::constant(0.01);
  Color color;
  bool hidden = false;  // faint and dashed where an occluder hides it
};

/// The path of R(τ) · point for τ from `from` to `to`, where R's expressions see the time
/// variable t bound to τ: the trace of a body point under an animated rotation.
struct TrailElement {
  RotationSpec rotation;
  Expression point = Expression::constant(Eigen::Vector3d::UnitX());
  Expression from = Expression::constant(0.0);
  Expression to = Expression::parse("t");
  Expression samples = Expression::constant(128);
  Expression radius = Expression::constant(0.012);
  Color color;
  bool hidden = false;  // faint and dashed where an occluder hides it
  TextTemplate label;   // at the middle of the drawn part, away from the origin
};

/// A band of the sphere about `pole` between polar angles `theta` = [θ0, θ1]: a chart's domain.
struct PatchElement {
  Expression center = Expression::constant(Eigen::Vector3d::Zero());
  Expression pole = Expression::constant(Eigen::Vector3d::UnitZ());
  Expression radius = Expression::constant(1.0);
  Expression theta0 = Expression::constant(0.0);
  Expression theta1 = Expression::parse("pi");
  Color color;
};

struct RingElement {
  Expression center = Expression::constant(Eigen::Vector3d::Zero());
  Expression normal = Expression::constant(Eigen::Vector3d::UnitZ());
  Expression radius = Expression::constant(1.0);
  Expression thickness = Expression::constant(0.02);
  Color color;
  TextTemplate label;  // on the ring, at its highest point
};

/// Text alone at a point, e.g. naming one of two gimbals side by side.
struct LabelElement {
  Expression at = Expression::constant(Eigen::Vector3d::Zero());
  Expression away = Expression::constant(Eigen::Vector3d::Zero());  // see scene::Label
  TextTemplate text;
  Color color;
};

struct Element {
  std::string where;  // "elements[3]", for error messages
  Expression visible = Expression::constant(1.0);
  std::variant<FrameElement, ArrowElement, AxisElement, SphereElement, TubeElement, TrailElement,
               RingElement, GimbalElement, SphereGridElement, OrbitElement, PatchElement,
               QuaternionPathElement, LabelElement>
      shape;
};

struct CameraSpec {
  std::string projection = "perspective";  // or "orthographic"; "$name" reads a choice
  Expression azimuth = Expression::parse("35 * deg");
  Expression elevation = Expression::parse("25 * deg");
  Expression distance = Expression::constant(6.0);
  Expression fov = Expression::parse("30 * deg");
  Expression target = Expression::constant(Eigen::Vector3d::Zero());
};

struct SceneDescription {
  std::string name;
  std::string title;        // drawn at the top of the figure (parameter `title`)
  TextTemplate caption;     // drawn at the bottom, with values filled in per frame
  std::string description;
  std::optional<ReadoutSpec> readout;
  Table table;
  std::vector<ParameterSpec> parameters;
  Timeline timeline;
  CameraSpec camera;
  std::vector<Light> lights;
  double ambient = 0.35;
  std::vector<Element> elements;
  Definitions definitions;  // "define": names the elements, caption and readout use
  std::string source;  // the JSON text it was read from (recorded in rendered PNGs)
  std::string origin;  // the file (or preset) it was read from: the start of its errors' paths
};

/// A table has at most this many columns and rows.
inline constexpr std::size_t kMaxTableCells = 16;

/// The tables of the format (field_table.hpp): the top level, a parameter, the camera block, a
/// table, a light; every element type in the order the parser lists them; and every other
/// object of the format (camera, timeline, tracks, readout, table, light, rotation objects).
const FieldTable& scene_fields();
const FieldTable& parameter_fields();
const FieldTable& camera_fields();
const FieldTable& table_fields();
const FieldTable& light_fields();
std::vector<const FieldTable*> element_tables();
std::vector<const FieldTable*> object_tables();

/// Parses scene JSON. `origin` names the file or preset in messages. Throws SceneError, for
/// malformed JSON with line and column, and for input beyond the limits of scene_limits.hpp. The
/// camera parameters camera.azimuth, camera.elevation, camera.distance and camera.projection, and
/// the text switches `labels` and `title`, are added to every scene; `readout` to a scene with a
/// "readout" block. `files` opens the logs its data tracks name (data_track.hpp).
SceneDescription parse_scene(const std::string& json_text, const std::string& origin,
                             const DataFiles& files = {});

}  // namespace rotviz::scene

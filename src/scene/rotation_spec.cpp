#include "scene/rotation_spec.hpp"

#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/timeline.hpp"
#include "scene/work_budget.hpp"
#include "so3/axis_angle.hpp"
#include "so3/error.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"
#include "so3/so3.hpp"

#include <nlohmann/json.hpp>

namespace rotviz::scene {

const std::vector<Field>& rotation_forms() {
  static const std::vector<Field> forms = {
      Field("rotvec", FieldKind::vector,
            "the rotation vector φu (axis times angle in radians; norm ≤ π is canonical)"),
      Field("axis_angle", FieldKind::object, "an axis and an angle").refers("axis_angle"),
      Field("quat", FieldKind::scalars, "a quaternion [w, x, y, z], normalized when read").sized(4),
      Field("euler", FieldKind::object, "Euler angles in a sequence").refers("euler"),
      Field("matrix", FieldKind::matrix, "a rotation matrix, rows first (body → world)"),
      Field("compose", FieldKind::rotations,
            "the product R1 · R2 · … of the listed rotations (R2 applied first, in world "
            "coordinates)"),
      Field("slerp", FieldKind::object, "spherical interpolation along the shorter arc")
          .refers("slerp"),
      Field("track", FieldKind::text,
            "the current value of the timeline's rotation track of this name")
          .sized(1),
  };
  return forms;
}

const FieldTable& axis_angle_fields() {
  static const FieldTable t{
      "axis_angle",
      "the rotation by `angle` radians about `axis` (any non-zero vector, normalized)",
      {Field("axis", FieldKind::vector, "the rotation axis u").needed(),
       Field("angle", FieldKind::scalar, "the angle φ in radians").needed()}};
  return t;
}

const FieldTable& euler_fields() {
  static const FieldTable t{
      "euler",
      "R from three angles in a sequence (uppercase intrinsic, lowercase extrinsic); the angles "
      "may use `singular` and `away`",
      {Field("seq", FieldKind::sequence, "the sequence, e.g. \"ZYZ\", or \"$name\" of a choice")
           .needed(),
       Field("angles", FieldKind::scalars, "the three angles in radians, in letter order")
           .sized(3)
           .needed()}};
  return t;
}

const FieldTable& slerp_fields() {
  static const FieldTable t{
      "slerp",
      "q0 (q0⁻¹ q1)^t on the shorter arc between two rotations",
      {Field("from", FieldKind::rotation, "the rotation at t = 0").needed(),
       Field("to", FieldKind::rotation, "the rotation at t = 1").needed(),
       Field("t", FieldKind::scalar, "the interpolation parameter").needed()}};
  return t;
}

std::string rotation_form_names() {
  std::string names;
  for (const Field& f : rotation_forms()) names += (names.empty() ? "" : ", ") + f.key;
  return names;
}

namespace {

// An error of the defined rotation `name`, as the place that uses it reports it:
// "rotation 'R' of \"define\": axis-angle has a zero axis ...".
std::string defined_here(const std::string& name, const SceneError& e) {
  std::string message = e.what();
  const std::string plain = "rotation: ";
  if (message.compare(0, plain.size(), plain) == 0) message.erase(0, plain.size());
  return "rotation '" + name + "' of \"define\": " + message;
}

}  // namespace

RotationSpec RotationSpec::parse(const nlohmann::json& j, const std::string& where,
                                 const RotationLookup& rotations) {
  RotationSpec r;
  if (j.is_string() && j.get<std::string>() == "identity") return r;
  if (j.is_string() && rotations) {
    r.kind = Kind::named;
    r.track = j.get<std::string>();
    r.definition = rotations(r.track, where);
    r.definition_size = r.definition->size();
    return r;
  }
  if (!j.is_object() || j.size() != 1) {
    throw SceneError(where + ": a rotation is \"identity\" or an object with one key of " +
                     rotation_form_names());
  }
  const std::string key = j.begin().key();
  const nlohmann::json& value = j.begin().value();
  const std::string here = where + "." + key;
  if (key == "rotvec") {
    r.kind = Kind::rotvec;
    r.numbers = {parse_expression(value, here)};
  } else if (key == "axis_angle") {
    r.kind = Kind::axis_angle;
    const FieldTable& t = axis_angle_fields();
    t.check(value, here);
    r.numbers = {t.expression(value, "axis", here), t.expression(value, "angle", here)};
  } else if (key == "quat") {
    r.kind = Kind::quat;
    r.numbers = parse_expressions(value, 4, here);
  } else if (key == "euler") {
    r.kind = Kind::euler;
    euler_fields().check(value, here);
    const nlohmann::json& seq = require(value, "seq", here);
    if (!seq.is_string())
      throw SceneError(here + ".seq: expected a sequence string such as \"ZYZ\"");
    r.sequence = seq.get<std::string>();
    if (r.sequence.empty() || r.sequence[0] != '$') {
      try {
        so3::parse_sequence(r.sequence);
      } catch (const so3::InputError& e) {
        throw SceneError(here + ".seq: " + e.what());
      }
    }
    r.numbers = parse_expressions(require(value, "angles", here), 3, here + ".angles");
  } else if (key == "matrix") {
    r.kind = Kind::matrix;
    if (!value.is_array() || value.size() != 3)
      throw SceneError(here + ": expected 3 rows of 3 numbers");
    for (std::size_t i = 0; i < 3; ++i) {
      const auto row = parse_expressions(value[i], 3, here + "[" + std::to_string(i) + "]");
      r.numbers.insert(r.numbers.end(), row.begin(), row.end());
    }
  } else if (key == "compose") {
    r.kind = Kind::compose;
    if (!value.is_array() || value.empty())
      throw SceneError(here + ": expected a list of rotations");
    for (std::size_t i = 0; i < value.size(); ++i) {
      r.factors.push_back(parse(value[i], here + "[" + std::to_string(i) + "]", rotations));
    }
  } else if (key == "slerp") {
    r.kind = Kind::slerp;
    const FieldTable& t = slerp_fields();
    t.check(value, here);
    r.factors = {parse(require(value, "from", here), here + ".from", rotations),
                 parse(require(value, "to", here), here + ".to", rotations)};
    r.numbers = {t.expression(value, "t", here)};
  } else if (key == "track") {
    r.kind = Kind::track;
    if (!value.is_string() || value.get<std::string>().empty()) {
      throw SceneError(here + ": expected the name of a rotation track of the timeline");
    }
    r.track = value.get<std::string>();
  } else {
    throw SceneError(where + ": unknown rotation kind '" + key +
                     "' (allowed: " + rotation_form_names() + ", \"identity\")");
  }
  return r;
}

std::size_t RotationSpec::size() const {
  // A compose of 8 copies of a compose of 8 copies ... 16 levels deep is 8^16 rotations.
  std::size_t n = saturating_add(1, definition_size);
  for (const Expression& e : numbers) n = saturating_add(n, e.size());
  for (const RotationSpec& f : factors) n = saturating_add(n, f.size());
  return n;
}

Eigen::Matrix3d RotationSpec::evaluate(const Variables& vars, const ParameterSet& params) const {
  try {
    switch (kind) {
      case Kind::identity:
        return Eigen::Matrix3d::Identity();
      case Kind::rotvec:
        return so3::exp(numbers[0].vector(vars));
      case Kind::axis_angle:
        return so3::to_matrix(
            so3::from_axis_angle_input(numbers[0].vector(vars), numbers[1].scalar(vars)));
      case Kind::quat: {
        const so3::Quaternion q{numbers[0].scalar(vars), numbers[1].scalar(vars),
                                numbers[2].scalar(vars), numbers[3].scalar(vars)};
        return so3::to_matrix(so3::normalize(q));
      }
      case Kind::euler: {
        const so3::Sequence seq = resolve_sequence(sequence, params);
        const Variables v = euler_variables(vars, seq);
        const Eigen::Vector3d angles(numbers[0].scalar(v), numbers[1].scalar(v),
                                     numbers[2].scalar(v));
        return so3::euler_to_matrix(angles, seq);
      }
      case Kind::matrix: {
        Eigen::Matrix3d m;
        for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = numbers[i].scalar(vars);
        const so3::RotationCheck c = so3::check(m);
        if (!c.is_rotation) {
          throw SceneError("matrix is not a rotation: orthogonality error " +
                           std::to_string(c.orthogonality_error) + ", determinant " +
                           std::to_string(c.determinant));
        }
        return so3::orthonormalize(m);
      }
      case Kind::slerp: {
        // q(t) = q0 (q0⁻¹ q1)^t along the shorter arc (so3::slerp), as a matrix.
        const so3::Quaternion q0 = so3::from_matrix(factors[0].evaluate(vars, params));
        const so3::Quaternion q1 = so3::from_matrix(factors[1].evaluate(vars, params));
        return so3::to_matrix(so3::slerp(q0, q1, numbers[0].scalar(vars), true));
      }
      case Kind::track: {
        // The evaluation context passes the track's value as its rotation vector.
        const std::optional<Value> v = vars ? vars(rotation_track_variable(track)) : std::nullopt;
        if (!v || !v->is_vector) {
          throw SceneError("no rotation track '" + track + "' in the timeline's \"tracks\"");
        }
        return so3::exp(v->vector);
      }
      case Kind::named:
        try {
          return definition->evaluate(vars, params);
        } catch (const SceneError& e) {  // the definition is where to look: name it
          throw SceneError(defined_here(track, e));
        }
      case Kind::compose: {
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        for (const RotationSpec& f : factors) r = so3::compose(r, f.evaluate(vars, params));
        return r;
      }
    }
  } catch (const so3::InputError& e) {
    throw SceneError(std::string("rotation: ") + e.what());
  }
  return Eigen::Matrix3d::Identity();
}

so3::Quaternion RotationSpec::quaternion(const Variables& vars, const ParameterSet& params) const {
  try {
    switch (kind) {
      case Kind::identity:
        return so3::Quaternion{};
      case Kind::rotvec:
        return so3::from_rotvec_input(numbers[0].vector(vars));
      case Kind::axis_angle:
        return so3::from_axis_angle_input(numbers[0].vector(vars), numbers[1].scalar(vars));
      case Kind::quat:
        return so3::normalize({numbers[0].scalar(vars), numbers[1].scalar(vars),
                               numbers[2].scalar(vars), numbers[3].scalar(vars)});
      case Kind::named:
        try {
          return definition->quaternion(vars, params);
        } catch (const SceneError& e) {
          throw SceneError(defined_here(track, e));
        }
      case Kind::compose: {
        so3::Quaternion q;
        for (const RotationSpec& f : factors) q = so3::compose(q, f.quaternion(vars, params));
        return q;
      }
      case Kind::euler:
      case Kind::matrix:
      case Kind::slerp:
      case Kind::track:
        break;
    }
  } catch (const so3::InputError& e) {
    throw SceneError(std::string("rotation: ") + e.what());
  }
  throw SceneError(
      "a quaternion path needs a rotation written as rotvec, axis_angle, quat, identity or a "
      "compose of them (the other forms give a matrix, whose quaternion sign is not continuous)");
}

Variables euler_variables(const Variables& vars, const so3::Sequence& seq) {
  const double singular = seq.proper() ? 0.0 : 0.5 * so3::kPi;
  const double away = seq.proper() ? 1.0 : -1.0;
  return [=](const std::string& name) -> std::optional<Value> {
    if (name == "singular") return Value::of(singular);
    if (name == "away") return Value::of(away);
    return vars ? vars(name) : std::nullopt;
  };
}

so3::Sequence resolve_sequence(const std::string& text, const ParameterSet& params) {
  const std::string name = !text.empty() && text[0] == '$' ? params.text(text.substr(1)) : text;
  try {
    return so3::parse_sequence(name);
  } catch (const so3::InputError& e) {
    throw SceneError(std::string("sequence: ") + e.what());
  }
}

}  // namespace rotviz::scene

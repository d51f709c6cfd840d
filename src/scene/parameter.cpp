#include "scene/parameter.hpp"

#include "scene/did_you_mean.hpp"
#include "scene/scene_error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rotviz::scene {
namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

const char* to_string(ParameterType type) {
  switch (type) {
    case ParameterType::number: return "number";
    case ParameterType::angle: return "angle";
    case ParameterType::integer: return "integer";
    case ParameterType::boolean: return "boolean";
    case ParameterType::vec3: return "vec3";
    case ParameterType::choice: return "choice";
  }
  return "?";
}

const std::vector<ParameterType>& parameter_types() {
  static const std::vector<ParameterType> types = {
      ParameterType::number,  ParameterType::angle, ParameterType::integer,
      ParameterType::boolean, ParameterType::vec3,  ParameterType::choice};
  return types;
}

std::string format_value(const ParameterSpec& spec, const ParameterValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  if (const auto* v = std::get_if<Eigen::Vector3d>(&value)) {
    return "[" + number_text((*v)[0]) + ", " + number_text((*v)[1]) + ", " + number_text((*v)[2]) + "]";
  }
  const double d = std::get<double>(value);
  if (spec.type == ParameterType::angle) {
    return number_text(d) + " (" + number_text(d * 180.0 / M_PI) + "°)";
  }
  return number_text(d);
}

void check_value(const ParameterSpec& spec, const ParameterValue& value) {
  const std::string where = "parameter '" + spec.name + "'";
  switch (spec.type) {
    case ParameterType::number:
    case ParameterType::angle:
    case ParameterType::integer: {
      const auto* d = std::get_if<double>(&value);
      if (!d || !std::isfinite(*d)) throw SceneError(where + " takes a finite " + to_string(spec.type));
      if (spec.type == ParameterType::integer && *d != std::floor(*d)) {
        throw SceneError(where + " takes a whole number, not " + number_text(*d));
      }
      if ((spec.min && *d < *spec.min) || (spec.max && *d > *spec.max)) {
        // An angle in radians and degrees, as `rotviz describe` shows it.
        throw SceneError(where + " = " + format_value(spec, *d) + " is outside its range [" +
                         (spec.min ? format_value(spec, *spec.min) : "-inf") + ", " +
                         (spec.max ? format_value(spec, *spec.max) : "inf") + "]");
      }
      return;
    }
    case ParameterType::boolean:
      if (!std::holds_alternative<bool>(value)) throw SceneError(where + " takes true or false");
      return;
    case ParameterType::vec3: {
      const auto* v = std::get_if<Eigen::Vector3d>(&value);
      if (!v || !v->allFinite()) throw SceneError(where + " takes a vector of 3 finite numbers");
      return;
    }
    case ParameterType::choice: {
      const auto* s = std::get_if<std::string>(&value);
      if (!s || std::find(spec.choices.begin(), spec.choices.end(), *s) == spec.choices.end()) {
        throw SceneError(where + " takes one of: " + join(spec.choices) +
                         (s ? " (got '" + *s + "')" : ""));
      }
      return;
    }
  }
}

ParameterValue parse_value(const ParameterSpec& spec, const std::string& text, bool degrees) {
  const std::string where = "parameter '" + spec.name + "'";
  ParameterValue value;
  try {
    switch (spec.type) {
      case ParameterType::number:
      case ParameterType::angle:
      case ParameterType::integer: {
        double d = Expression::parse(text).scalar(nullptr);
        if (spec.type == ParameterType::angle && degrees) d *= M_PI / 180.0;
        value = d;
        break;
      }
      case ParameterType::boolean: {
        static const char* yes[] = {"true", "1", "yes", "on"};
        static const char* no[] = {"false", "0", "no", "off"};
        if (std::find(std::begin(yes), std::end(yes), text) != std::end(yes)) {
          value = true;
        } else if (std::find(std::begin(no), std::end(no), text) != std::end(no)) {
          value = false;
        } else {
          throw SceneError(where + " takes true or false, not '" + text + "'");
        }
        break;
      }
      case ParameterType::vec3: {
        const bool bracketed = !text.empty() && text.find('[') != std::string::npos;
        value = Expression::parse(bracketed ? text : "[" + text + "]").vector(nullptr);
        break;
      }
      case ParameterType::choice:
        value = text;
        break;
    }
  } catch (const SceneError& e) {
    if (std::string(e.what()).rfind(where, 0) == 0) throw;
    throw SceneError(where + " (" + to_string(spec.type) + "): " + e.what());
  }
  check_value(spec, value);
  return value;
}

ParameterSet::ParameterSet(const std::vector<ParameterSpec>& specs) : specs_(specs) {
  for (const ParameterSpec& s : specs_) values_[s.name] = s.default_value;
}

const ParameterSpec& ParameterSet::spec(const std::string& name) const {
  for (const ParameterSpec& s : specs_) {
    if (s.name == name) return s;
  }
  std::vector<std::string> names;
  for (const ParameterSpec& s : specs_) names.push_back(s.name);
  const std::vector<std::string> close = suggestions(name, names);
  throw SceneError("unknown parameter '" + name + "'" +
                   (close.empty() ? "" : " (did you mean " + join(close) + "?)") +
                   "; `rotviz describe` lists the parameters");
}

void ParameterSet::set(const std::string& assignment, bool degrees) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw SceneError("--set '" + assignment + "': expected name=value");
  }
  const std::string name = assignment.substr(0, eq);
  values_[name] = parse_value(spec(name), assignment.substr(eq + 1), degrees);
}

void ParameterSet::set(const std::string& name, const ParameterValue& value) {
  check_value(spec(name), value);
  values_[name] = value;
}

const ParameterValue& ParameterSet::get(const std::string& name) const {
  spec(name);  // throws for an unknown name
  return values_.at(name);
}

double ParameterSet::number(const std::string& name) const {
  const ParameterValue& v = get(name);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  throw SceneError("parameter '" + name + "' is not a number");
}

const std::string& ParameterSet::text(const std::string& name) const {
  const ParameterValue& v = get(name);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  throw SceneError("parameter '" + name + "' is not a choice");
}

std::optional<Value> ParameterSet::variable(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  if (const auto* d = std::get_if<double>(&it->second)) return Value::of(*d);
  if (const auto* b = std::get_if<bool>(&it->second)) return Value::of(*b ? 1.0 : 0.0);
  if (const auto* v = std::get_if<Eigen::Vector3d>(&it->second)) return Value::of(*v);
  return std::nullopt;  // choices are text, read by the fields that take them
}

}  // namespace rotviz::scene

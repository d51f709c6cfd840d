#include "scene/definitions.hpp"

#include "scene/did_you_mean.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <functional>
#include <set>

namespace rotviz::scene {
namespace {

using nlohmann::json;

// Names every expression already knows (expression.cpp and evaluate.cpp), and the rotation
// "identity": a definition may not take them.
constexpr const char* kReservedNames[] = {"pi",    "tau",    "deg",      "t",    "time",
                                          "frame", "frames", "singular", "away", "identity"};

bool is_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : separator) + s;
  return out;
}

// Reads the definitions in dependency order: a rotation is parsed when first used (by another
// rotation, or in file order), an expression's names are checked against everything defined.
class Reader {
 public:
  Reader(const json& j, const std::string& where, const std::vector<ParameterSpec>& parameters)
      : j_(j), where_(where) {
    for (const ParameterSpec& p : parameters) parameters_.insert(p.name);
  }

  Definitions read() {
    if (!j_.is_object()) {
      throw SceneError(where_ + ": expected an object of named expressions and rotations");
    }
    if (j_.size() > kMaxDefinitions) {
      throw SceneError(where_ + ": " + std::to_string(j_.size()) + " definitions; the limit is " +
                       std::to_string(kMaxDefinitions));
    }
    for (const auto& item : j_.items()) check_name(item.key());
    for (const auto& item : j_.items()) {
      if (!item.value().is_object()) {
        out_.expressions.emplace(item.key(), parse_expression(item.value(), here(item.key())));
      }
    }
    for (const auto& item : j_.items()) {
      if (item.value().is_object()) rotation(item.key(), here(item.key()));
    }
    for (const auto& [name, e] : out_.expressions) depth(name, {});
    return std::move(out_);
  }

 private:
  std::string here(const std::string& name) const { return where_ + "." + name; }

  void check_name(const std::string& name) const {
    if (!is_name(name)) {
      throw SceneError(here(name) +
                       ": a definition's name is letters, digits and '_', not "
                       "starting with a digit");
    }
    if (std::find(std::begin(kReservedNames), std::end(kReservedNames), name) !=
        std::end(kReservedNames)) {
      throw SceneError(here(name) + ": '" + name + "' is a name every scene already has");
    }
    if (parameters_.count(name) != 0) {
      throw SceneError(here(name) + ": '" + name + "' is already a parameter's name");
    }
  }

  // The defined rotation `name`, parsed on first use; `used_at` names where it was asked for.
  std::shared_ptr<const RotationSpec> rotation(const std::string& name,
                                               const std::string& used_at) {
    const auto done = out_.rotations.find(name);
    if (done != out_.rotations.end()) return done->second;
    const auto it = j_.find(name);
    if (it == j_.end() || !it->is_object()) {
      std::vector<std::string> rotations;
      for (const auto& item : j_.items()) {
        if (item.value().is_object()) rotations.push_back(item.key());
      }
      const std::vector<std::string> close = suggestions(name, rotations);
      throw SceneError(used_at + ": unknown rotation '" + name + "'" +
                       (it != j_.end() ? " (it is an expression; a rotation is an object)"
                        : close.empty()
                            ? (rotations.empty() ? " (\"define\" names no rotations)" : "")
                            : " (did you mean " + join(close, ", ") + "?)"));
    }
    if (std::find(active_.begin(), active_.end(), name) != active_.end()) {
      throw SceneError(here(active_.front()) +
                       ": the definitions refer to themselves in a cycle (" +
                       cycle_text(active_, name) + ")");
    }
    if (active_.size() >= kMaxDefinitionDepth) {
      throw SceneError(here(active_.front()) + ": definitions nested more than " +
                       std::to_string(kMaxDefinitionDepth) + " deep");
    }
    active_.push_back(name);
    const RotationLookup lookup = [this](const std::string& n, const std::string& w) {
      return rotation(n, w);
    };
    auto spec = std::make_shared<const RotationSpec>(RotationSpec::parse(*it, here(name), lookup));
    active_.pop_back();
    out_.rotations.emplace(name, spec);
    return spec;
  }

  static std::string cycle_text(const std::vector<std::string>& path, const std::string& back) {
    const auto from = std::find(path.begin(), path.end(), back);
    return join(std::vector<std::string>(from, path.end()), " → ") + " → " + back;
  }

  // The longest chain of expression definitions below `name`; refuses unknown names, cycles and
  // chains deeper than kMaxDefinitionDepth.
  std::size_t depth(const std::string& name, std::vector<std::string> path) {
    const auto known = depths_.find(name);
    if (known != depths_.end()) return known->second;
    if (std::find(path.begin(), path.end(), name) != path.end()) {
      throw SceneError(here(path.front()) + ": the definitions refer to themselves in a cycle (" +
                       cycle_text(path, name) + ")");
    }
    path.push_back(name);
    if (path.size() > kMaxDefinitionDepth) {
      throw SceneError(here(path.front()) + ": definitions nested more than " +
                       std::to_string(kMaxDefinitionDepth) + " deep");
    }
    std::size_t deepest = 0;
    for (const std::string& used : out_.expressions.at(name).names()) {
      if (out_.expressions.count(used) != 0) {
        deepest = std::max(deepest, depth(used, path));
      } else if (out_.rotations.count(used) != 0) {
        throw SceneError(here(name) + ": '" + used +
                         "' is a defined rotation; an expression takes numbers and vectors");
      } else if (parameters_.count(used) == 0 &&
                 std::find(std::begin(kReservedNames), std::end(kReservedNames), used) ==
                     std::end(kReservedNames)) {
        std::vector<std::string> candidates(parameters_.begin(), parameters_.end());
        for (const auto& [n, e] : out_.expressions) candidates.push_back(n);
        const std::vector<std::string> close = suggestions(used, candidates);
        throw SceneError(here(name) + ": unknown name '" + used + "'" +
                         (close.empty() ? "" : " (did you mean " + join(close, ", ") + "?)") +
                         "; a definition may use parameters, t, time, frame, frames and other "
                         "definitions");
      }
    }
    depths_[name] = deepest + 1;
    return deepest + 1;
  }

  const json& j_;
  const std::string& where_;
  std::set<std::string> parameters_;
  Definitions out_;
  std::vector<std::string> active_;  // rotations being parsed, outermost first
  std::map<std::string, std::size_t> depths_;
};

}  // namespace

std::optional<Value> Definitions::value(const std::string& name, const Variables& vars,
                                        WorkBudget* budget) const {
  const auto it = expressions.find(name);
  if (it != expressions.end()) {
    if (budget) budget->charge(it->second.size());
    return it->second.evaluate(vars);
  }
  if (rotations.count(name) != 0) {
    throw SceneError("'" + name +
                     "' is a defined rotation; an expression takes numbers and "
                     "vectors");
  }
  return std::nullopt;
}

RotationLookup Definitions::lookup() const {
  return [this](const std::string& name, const std::string& where) {
    const auto it = rotations.find(name);
    if (it != rotations.end()) return it->second;
    std::vector<std::string> names;
    for (const auto& [n, r] : rotations) names.push_back(n);
    const std::vector<std::string> close = suggestions(name, names);
    throw SceneError(where + ": unknown rotation '" + name + "'" +
                     (expressions.count(name) != 0
                          ? " (it is an expression; a rotation is an object)"
                      : !close.empty() ? " (did you mean " + join(close, ", ") + "?)"
                      : names.empty()  ? " (\"define\" names no rotations)"
                                       : "") +
                     "; a rotation is \"identity\", a defined rotation's name or an object with "
                     "one key of " +
                     rotation_form_names());
  };
}

Definitions parse_definitions(const nlohmann::json& j, const std::string& where,
                              const std::vector<ParameterSpec>& parameters) {
  return Reader(j, where, parameters).read();
}

}  // namespace rotviz::scene

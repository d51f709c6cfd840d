#include "scene/field_table.hpp"

#include "scene/json_field.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cassert>

namespace rotviz::scene {

Field::Field(std::string key_, FieldKind kind_, std::string description_)
    : key(std::move(key_)), kind(kind_), description(std::move(description_)) {}

Field Field::defaults(std::string text) const {
  Field f = *this;
  f.fallback = std::move(text);
  return f;
}

Field Field::needed() const {
  Field f = *this;
  f.required = true;
  return f;
}

Field Field::between(double lo, double hi, bool exclusive_lo) const {
  Field f = *this;
  f.minimum = lo;
  f.maximum = hi;
  f.exclusive_minimum = exclusive_lo;
  return f;
}

Field Field::sized(std::size_t count_, std::size_t limit_) const {
  Field f = *this;
  f.count = count_;
  f.limit = limit_;
  return f;
}

Field Field::one_of(std::vector<std::string> words_) const {
  Field f = *this;
  f.words = std::move(words_);
  return f;
}

Field Field::refers(std::string ref_) const {
  Field f = *this;
  f.ref = std::move(ref_);
  return f;
}

Field Field::of(FieldKind item_) const {
  Field f = *this;
  f.item = item_;
  return f;
}

Field Field::matching(std::string pattern_) const {
  Field f = *this;
  f.pattern = std::move(pattern_);
  return f;
}

const Field& FieldTable::field(const std::string& key) const {
  const auto it =
      std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.key == key; });
  assert(it != fields.end() && "the parser asks for a field its table does not list");
  return *it;
}

void FieldTable::check_keys(const nlohmann::json& j, const std::string& where) const {
  std::vector<const char*> allowed;
  for (const Field& f : fields) allowed.push_back(f.key.c_str());
  scene::check_keys(j, where, allowed);
}

Expression FieldTable::expression(const nlohmann::json& j, const std::string& key,
                                  const std::string& where) const {
  const Field& f = field(key);
  if (f.required) return parse_expression(require(j, f.key.c_str(), where), where + "." + key);
  assert(f.fallback && "an optional expression field needs a default");
  return expression_or(j, f.key.c_str(), f.fallback->c_str(), where);
}

Color FieldTable::color(const nlohmann::json& j, const std::string& key,
                        const std::string& where) const {
  const Field& f = field(key);
  assert(f.fallback && "a colour field needs a default");
  return color_or(j, f.key.c_str(), f.fallback->c_str(), where);
}

Field element_type_field(const std::string& type) {
  return Field("type", FieldKind::word, "the element type").one_of({type}).needed();
}

Field element_visible_field() {
  return Field("visible", FieldKind::scalar,
               "drawn when not 0: an expression, e.g. a boolean parameter's name")
      .defaults("1");
}

}  // namespace rotviz::scene

#include "scene/field_table.hpp"

#include "scene/did_you_mean.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <regex>
#include <sstream>

namespace rotviz::scene {
namespace {

using nlohmann::json;

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool is_scalar(const json& v) {
  return v.is_number() || v.is_string();
}

bool is_vector(const json& v) {
  return v.is_string() ||
         (v.is_array() && v.size() == 3 && std::all_of(v.begin(), v.end(), is_scalar));
}

bool is_value(const json& v) {
  return v.is_number() || is_vector(v);
}

// "N entries" when `v` is not a list of `lo` to `hi` entries (hi 0: no limit) each `item`.
template <class Item>
void check_list(const json& v, const std::string& here, std::size_t lo, std::size_t hi,
                const std::string& what, Item item) {
  const std::string range = hi == 0    ? (lo == 0 ? "" : "at least " + std::to_string(lo) + " ")
                            : lo == hi ? "exactly " + std::to_string(lo) + " "
                            : lo == 0  ? "at most " + std::to_string(hi) + " "
                                       : std::to_string(lo) + " to " + std::to_string(hi) + " ";
  if (!v.is_array()) throw SceneError(here + ": expected a list of " + range + what);
  if (hi > 0 && v.size() > hi && lo != hi) {
    throw SceneError(here + ": " + std::to_string(v.size()) + " entries; the limit is " +
                     std::to_string(hi));
  }
  if (v.size() < lo || (lo == hi && hi > 0 && v.size() != lo)) {
    throw SceneError(here + ": expected " + range + what + ", got " + std::to_string(v.size()));
  }
  for (std::size_t i = 0; i < v.size(); ++i) item(v[i], here + "[" + std::to_string(i) + "]");
}

void expect(bool ok, const std::string& here, const std::string& what) {
  if (!ok) throw SceneError(here + ": expected " + what);
}

void check_scalar(const json& v, const std::string& here) {
  expect(is_scalar(v), here, "a number or an expression string");
}

void check_vector(const json& v, const std::string& here) {
  if (v.is_array() && v.size() == 3) {
    for (std::size_t i = 0; i < 3; ++i) {
      expect(is_scalar(v[i]), here + "[" + std::to_string(i) + "]",
             "a number or an expression string");
    }
  }
  expect(is_vector(v), here, "[x, y, z] or an expression string");
}

void check_string(const json& v, const std::string& here) {
  expect(v.is_string(), here, "a string");
}

// A number written as a number against [minimum, maximum] (an expression is checked when it is
// evaluated, by its reader).
void check_range(const Field& f, double x, const std::string& here) {
  const bool low = f.minimum && (f.exclusive_minimum ? x <= *f.minimum : x < *f.minimum);
  const bool high = f.maximum && x > *f.maximum;
  if (low || high) {
    throw SceneError(here + ": " + number_text(x) + " is outside " +
                     (f.exclusive_minimum ? "(" : "[") +
                     (f.minimum ? number_text(*f.minimum) : "-inf") + ", " +
                     (f.maximum ? number_text(*f.maximum) : "inf") + "]");
  }
}

void check_text(const Field& f, const json& v, const std::string& here) {
  check_string(v, here);
  const std::string& s = v.get_ref<const std::string&>();
  const bool too_long = f.limit > 0 && s.size() > f.limit;
  if (!f.pattern.empty() &&
      (too_long || s.size() < f.count ||
       !std::regex_search(s, std::regex(f.pattern, std::regex::ECMAScript)))) {
    // A name: the rule in words covers its length too, and the reader sees what was written.
    throw SceneError(here + ": '" + printable_text(s, kQuotedChars) + "' is not allowed (" +
                     f.pattern_words + ")");
  }
  if (too_long) {
    throw SceneError(here + ": " + std::to_string(s.size()) + " bytes; the limit is " +
                     std::to_string(f.limit));
  }
  if (s.size() < f.count) {
    throw SceneError(here + ": expected at least " + std::to_string(f.count) +
                     (f.count == 1 ? " character" : " characters"));
  }
}

void check_kind(const Field& f, FieldKind kind, const json& v, const std::string& here) {
  const auto strings = [&](const json& s, const std::string& at) { check_string(s, at); };
  switch (kind) {
    case FieldKind::scalar:
      check_scalar(v, here);
      if (v.is_number()) check_range(f, v.get<double>(), here);
      return;
    case FieldKind::vector:
      check_vector(v, here);
      return;
    case FieldKind::value:
      if (!v.is_number()) check_vector(v, here);
      return;
    case FieldKind::setting:
      expect(v.is_boolean() || is_value(v), here, "an expression, [x, y, z], true or false");
      return;
    case FieldKind::scalars:
      check_list(v, here, f.count, f.count, "numbers or expressions (" + f.description + ")",
                 check_scalar);
      return;
    case FieldKind::vectors:
      check_list(v, here, f.count, f.limit, "points (" + f.description + ")", check_vector);
      return;
    case FieldKind::matrix:
      check_list(v, here, 3, 3, "rows of 3 numbers", [](const json& row, const std::string& at) {
        check_list(row, at, 3, 3, "numbers or expressions", check_scalar);
      });
      return;
    case FieldKind::color:
      parse_color_field(v, here);
      return;
    case FieldKind::text:
      check_text(f, v, here);
      return;
    case FieldKind::texts:
      check_list(v, here, f.count, f.count, "strings (" + f.description + ")", strings);
      return;
    case FieldKind::strings:
      check_list(v, here, 1, f.limit, "strings (" + f.description + ")", strings);
      return;
    case FieldKind::string_rows:
      check_list(v, here, 0, f.limit, "rows", [&](const json& row, const std::string& at) {
        check_list(row, at, 1, f.limit, "strings", strings);
      });
      return;
    case FieldKind::flag:
      expect(v.is_boolean(), here, "true or false");
      return;
    case FieldKind::word:
      check_string(v, here);
      if (!f.words.empty() &&
          std::find(f.words.begin(), f.words.end(), v.get<std::string>()) == f.words.end()) {
        const std::string s = v.get<std::string>();
        std::string list;
        for (const std::string& w : f.words) list += (list.empty() ? "" : ", ") + w;
        throw SceneError(here + ": unknown value '" + printable_text(s, kQuotedChars) + "'" +
                         did_you_mean(s, f.words) + " (allowed: " + list + ")");
      }
      return;
    case FieldKind::sequence:
      check_string(v, here);
      return;
    case FieldKind::rotation:
      expect(v.is_string() || v.is_object(), here,
             "a rotation: \"identity\", a defined rotation's name or an object");
      return;
    case FieldKind::rotations:
      check_list(v, here, 1, 0, "rotations", [&](const json& r, const std::string& at) {
        check_kind(f, FieldKind::rotation, r, at);
      });
      return;
    case FieldKind::keys:
      check_list(v, here, 1, f.limit, "keys [seconds, value]",
                 [&](const json& key, const std::string& at) {
                   expect(key.is_array() && key.size() == 2, at, "[seconds, value]");
                   check_scalar(key[0], at + "[0]");
                   check_kind(f, f.item, key[1], at + "[1]");
                 });
      return;
    case FieldKind::integer:
      expect(v.is_number() && std::floor(v.get<double>()) == v.get<double>(), here,
             "a whole number");
      check_range(f, v.get<double>(), here);
      return;
    case FieldKind::object:
      expect(v.is_object(), here, "an object");
      return;
    case FieldKind::objects:
      check_list(v, here, 0, f.limit, "objects", [](const json& o, const std::string& at) {
        expect(o.is_object(), at, "an object");
      });
      return;
    case FieldKind::any:
      return;
  }
}

void check_field(const Field& f, const json& v, const std::string& here) {
  check_kind(f, f.kind, v, here);
}

}  // namespace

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

Field Field::matching(std::string pattern_, std::string words_) const {
  Field f = *this;
  f.pattern = std::move(pattern_);
  f.pattern_words = std::move(words_);
  return f;
}

const Field& FieldTable::field(const std::string& key) const {
  const auto it =
      std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.key == key; });
  assert(it != fields.end() && "the parser asks for a field its table does not list");
  return *it;
}

std::vector<std::string> FieldTable::keys() const {
  std::vector<std::string> out;
  for (const Field& f : fields) out.push_back(f.key);
  return out;
}

void FieldTable::check(const nlohmann::json& j, const std::string& where) const {
  if (!j.is_object()) throw SceneError(where + ": expected an object");
  for (const auto& item : j.items()) {
    const auto it = std::find_if(fields.begin(), fields.end(),
                                 [&](const Field& f) { return f.key == item.key(); });
    if (it == fields.end()) throw SceneError(where + ": " + unknown_key(item.key(), keys()));
    check_field(*it, item.value(), where + "." + item.key());
  }
  for (const Field& f : fields) {
    if (f.required && !j.contains(f.key)) {
      throw SceneError(where + ": missing key '" + f.key + "' (" + f.description + ")");
    }
  }
  std::vector<std::string> given;
  for (const std::string& key : exclusive) {
    if (j.contains(key)) given.push_back(key);
  }
  if (given.size() > 1) {
    throw SceneError(where + ": give \"" + given[0] + "\" or \"" + given[1] + "\", not both");
  }
  if (given.empty() && exclusive_required) {
    std::string list;
    for (const std::string& key : exclusive) list += (list.empty() ? "\"" : ", \"") + key + "\"";
    throw SceneError(where + ": needs one of " + list);
  }
  for (const auto& [key, needs] : dependent) {
    if (j.contains(key) && !j.contains(needs)) {
      throw SceneError(where + ": \"" + key + "\" needs \"" + needs + "\"");
    }
  }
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

std::string FieldTable::string(const nlohmann::json& j, const std::string& key) const {
  const Field& f = field(key);
  const auto it = j.find(key);
  return it != j.end() ? it->get<std::string>() : f.fallback.value_or("");
}

bool FieldTable::flag(const nlohmann::json& j, const std::string& key) const {
  const Field& f = field(key);
  const auto it = j.find(key);
  return it != j.end() ? it->get<bool>() : f.fallback == std::string("true");
}

TextTemplate FieldTable::text(const nlohmann::json& j, const std::string& key,
                              const std::string& where) const {
  field(key);
  const auto it = j.find(key);
  if (it == j.end()) return {};
  return TextTemplate::parse(it->get<std::string>(), where + "." + key);
}

void FieldTable::texts(const nlohmann::json& j, const std::string& key,
                       std::vector<TextTemplate>& out, const std::string& where) const {
  assert(field(key).count == out.size() && "the table states as many texts as the element has");
  const auto it = j.find(key);
  if (it == j.end()) return;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = TextTemplate::parse((*it)[i].get<std::string>(),
                                 where + "." + key + "[" + std::to_string(i) + "]");
  }
}

std::vector<Expression> FieldTable::expressions(const nlohmann::json& j, const std::string& key,
                                                const std::string& where) const {
  const Field& f = field(key);
  const auto it = j.find(key);
  assert((it != j.end() || f.fallback) && "an optional list field needs a default");
  const json list = it != j.end() ? *it : parse_json_text(*f.fallback, where + "." + key);
  std::vector<Expression> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(parse_expression(list[i], where + "." + key + "[" + std::to_string(i) + "]"));
  }
  return out;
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

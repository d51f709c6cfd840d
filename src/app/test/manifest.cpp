#include "app/test/manifest.hpp"

#include "app/commands/json_location.hpp"
#include "figure/supersample.hpp"
#include "figure/usage_error.hpp"
#include "output/downsample.hpp"
#include "output/output_error.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

namespace rotviz {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_text(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ManifestError("manifest '" + path.string() + "' does not exist or is not a regular file");
  }
  const auto size = fs::file_size(path, ec);
  if (ec || size > scene::kMaxSceneFileBytes) {
    throw ManifestError("manifest '" + path.string() + "' " +
                        (ec ? "cannot be read: " + ec.message()
                            : "is " + std::to_string(size) + " bytes; the limit is " +
                                  std::to_string(scene::kMaxSceneFileBytes)));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw ManifestError("cannot read manifest '" + path.string() + "'");
  return text.str();
}

// The checks of the JSON fields, each naming its place (`where`, e.g. "m.json: figures[2]").
bool boolean(const json& v, const std::string& where) {
  if (!v.is_boolean()) throw ManifestError(where + ": expected true or false");
  return v.get<bool>();
}

std::string text(const json& v, const std::string& where) {
  if (!v.is_string()) throw ManifestError(where + ": expected a string, got " + v.type_name());
  return v.get<std::string>();
}

long long whole(const json& v, const std::string& where, long long lo, long long hi) {
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
    throw ManifestError(where + ": expected a whole number in [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]");
  }
  return v.get<long long>();
}

void check_keys(const json& j, const std::string& where,
                std::initializer_list<const char*> allowed) {
  try {
    scene::check_keys(j, where, allowed);
  } catch (const scene::SceneError& e) {
    throw ManifestError(e.what());
  }
}

std::string figure_name(const json& v, const std::string& where) {
  const std::string name = text(v, where);
  const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
  if (name.empty() || !plain || name.size() > scene::kMaxNameLength || name[0] == '.') {
    throw ManifestError(where + ": '" + name.substr(0, scene::kMaxNameLength) +
                        "' is not allowed (1 to " + std::to_string(scene::kMaxNameLength) +
                        " of the characters A-Z a-z 0-9 - _ ., not starting with '.'; it names "
                        "the report's files)");
  }
  return name;
}

// "set": {"name": value}: a number, true/false, a string (an expression or a choice) or
// [x, y, z]; merged over `into` by name.
void read_set(const json& v, const std::string& where, std::map<std::string, std::string>& into) {
  if (!v.is_object()) {
    throw ManifestError(where + ": expected an object of parameter values, e.g. {\"frame\": 3}");
  }
  for (const auto& item : v.items()) {
    const json& x = item.value();
    const std::string here = where + "." + item.key();
    std::string value;
    if (x.is_string()) {
      value = x.get<std::string>();
    } else if (x.is_boolean()) {
      value = x.get<bool>() ? "true" : "false";
    } else if (x.is_number()) {
      value = x.dump();
    } else if (x.is_array() && x.size() == 3 &&
               std::all_of(x.begin(), x.end(), [](const json& c) { return c.is_number(); })) {
      value = x[0].dump() + "," + x[1].dump() + "," + x[2].dump();
    } else {
      throw ManifestError(here + ": expected a number, true or false, a string or [x, y, z]");
    }
    into[item.key()] = value;
  }
}

void read_tolerance(const json& v, const std::string& where, DiffTolerance& t) {
  check_keys(v, where, {"max_channel", "max_fraction"});
  if (v.contains("max_channel")) {
    t.max_channel = static_cast<int>(whole(v["max_channel"], where + ".max_channel", 0, 255));
  }
  if (v.contains("max_fraction")) {
    const json& f = v["max_fraction"];
    if (!f.is_number() || !(f.get<double>() >= 0.0 && f.get<double>() <= 1.0)) {
      throw ManifestError(where + ".max_fraction: expected a number in [0, 1]");
    }
    t.max_fraction = f.get<double>();
  }
}

// The fields a figure shares with "defaults".
struct Common {
  std::map<std::string, std::string> set;
  bool degrees = false;
  std::string size = "1280x720";  // as `rotviz render`
  bool transparent = false;
  int supersample = 1;
  DiffTolerance tolerance;  // as `rotviz diff`
};

void read_common(const json& j, const std::string& where, Common& c) {
  if (j.contains("set")) read_set(j["set"], where + ".set", c.set);
  if (j.contains("degrees")) c.degrees = boolean(j["degrees"], where + ".degrees");
  if (j.contains("size")) {
    const json& size = j["size"];
    if (!size.is_string()) {
      throw ManifestError(where +
                          ".size: expected a string \"WIDTHxHEIGHT\", e.g. \"640x360\", got " +
                          (size.is_number() ? size.dump() : std::string(size.type_name())));
    }
    c.size = size.get<std::string>();
  }
  if (j.contains("transparent")) c.transparent = boolean(j["transparent"], where + ".transparent");
  if (j.contains("supersample")) {
    c.supersample =
        static_cast<int>(whole(j["supersample"], where + ".supersample", 1, kMaxSupersample));
  }
  if (j.contains("tolerance")) read_tolerance(j["tolerance"], where + ".tolerance", c.tolerance);
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A path the manifest names: no control character, inside the permitted folders (as far as it
// exists: --update makes a golden's directories).
void check_path(const Confinement& files, const std::string& path, const std::string& where) {
  try {
    files.check(path);
  } catch (const OutputError& e) {
    throw ManifestError(where + ": " + e.what());
  }
}

FigureSpec read_figure(const json& j, const std::string& where, const Common& defaults,
                       const Confinement& files) {
  check_keys(j, where,
             {"name", "description", "scene", "set", "degrees", "frame", "frames", "size",
              "transparent", "supersample", "tolerance", "golden"});
  FigureSpec f;
  // A ManifestError, as every other missing key (scene::require's SceneError escaped
  // read_manifest: found by fuzzing, fuzz/regressions/manifest/).
  if (!j.contains("name")) throw ManifestError(where + ": missing key 'name'");
  f.name = figure_name(j["name"], where + ".name");
  if (j.contains("description")) f.description = text(j["description"], where + ".description");
  if (!j.contains("scene")) throw ManifestError(where + ": missing key 'scene'");
  f.scene_label = text(j["scene"], where + ".scene");
  if (f.scene_label.empty())
    throw ManifestError(where + ".scene: expected a preset or a .json file");
  f.scene_file = ends_with(f.scene_label, ".json");
  if (f.scene_file) check_path(files, f.scene_label, where + ".scene");
  Common c = defaults;
  read_common(j, where, c);
  for (const auto& [name, value] : c.set) f.assignments.push_back(name + "=" + value);
  f.degrees = c.degrees;
  try {
    f.size = parse_size(c.size);
  } catch (const UsageError& e) {
    throw ManifestError(where + ".size: " + e.what());
  }
  try {
    check_supersample(f.size, c.supersample);
  } catch (const UsageError& e) {
    throw ManifestError(where + ".supersample: " + e.what());
  }
  f.transparent = c.transparent;
  f.supersample = c.supersample;
  f.tolerance = c.tolerance;
  if (j.contains("frame") && j.contains("frames")) {
    throw ManifestError(where + ": give \"frame\" (one) or \"frames\" (a strip), not both");
  }
  if (j.contains("frame")) {
    f.frame = static_cast<int>(whole(j["frame"], where + ".frame", 0, scene::kMaxFrames - 1));
  }
  if (j.contains("frames")) {
    const json& v = j["frames"];
    if (v.is_string()) {
      f.frames = v.get<std::string>();
    } else if (v.is_array() && !v.empty()) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        const long long n =
            whole(v[i], where + ".frames[" + std::to_string(i) + "]", 0, scene::kMaxFrames - 1);
        f.frames += (i ? "," : "") + std::to_string(n);
      }
    } else {
      throw ManifestError(where + ".frames: expected a list of frame numbers or \"A:B:STEP\"");
    }
  }
  f.golden_label =
      j.contains("golden") ? text(j["golden"], where + ".golden") : "goldens/" + f.name + ".png";
  check_path(files, f.golden_label, where + ".golden");
  if (!ends_with(f.golden_label, ".png")) {
    throw ManifestError(where + ".golden: '" + f.golden_label + "' is not a .png file");
  }
  return f;
}

// `message` ("M: figures[2].size: …", "M: unknown key 'x' …", M the manifest as `where` names
// it) with the line and column of its place in the manifest's `text` after the path, as a scene
// file's errors have them ("M: figures[2].size (line 7, column 13): …"); unchanged when the
// place is not written in the file (a default, the file as a whole).
std::string located(const std::string& message, const std::string& where, const std::string& text) {
  const std::string prefix = where + ": ";
  if (message.compare(0, prefix.size(), prefix) != 0) return message;
  const std::string rest = message.substr(prefix.size());
  const bool top = rest.compare(0, 13, "unknown key '") == 0;
  // Read as a scene error, "M.figures[2].size: …" (or "M: unknown key …"), then put back.
  const std::string as_scene = top ? message : where + "." + rest;
  const std::string placed = with_location(as_scene, where, text);
  if (placed == as_scene) return message;
  return top ? placed : prefix + placed.substr(where.size() + 1);
}

// Everything read_manifest checks after the JSON syntax, into `m`.
void read_figures(const json& j, const std::string& where, Manifest& m,
                  const std::vector<std::string>& allow_outside) {
  if (j.is_object() && j.contains("allow_golden_outside")) {
    throw ManifestError(where +
                        ": \"allow_golden_outside\" is no longer a manifest key: the "
                        "manifest's author cannot widen what it may reach; give the folder on the "
                        "command line instead: rotviz test " +
                        where + " --allow-outside DIR");
  }
  check_keys(j, where, {"$schema", "defaults", "figures"});
  Common defaults;
  if (j.contains("defaults")) {
    check_keys(j["defaults"], where + ": defaults",
               {"set", "degrees", "size", "transparent", "supersample", "tolerance"});
    read_common(j["defaults"], where + ": defaults", defaults);
  }
  try {
    m.files.emplace(m.dir.string(), "the manifest's folder", allow_outside);
  } catch (const OutputError& e) {
    throw ManifestError(where + ": " + e.what());
  }
  const auto figures = j.find("figures");
  if (figures == j.end() || !figures->is_array() || figures->empty() ||
      figures->size() > kMaxManifestFigures) {
    throw ManifestError(where + ": \"figures\" must be a list of 1 to " +
                        std::to_string(kMaxManifestFigures) + " figures");
  }
  std::map<std::string, std::size_t> names;
  std::map<std::string, std::size_t> goldens;
  for (std::size_t i = 0; i < figures->size(); ++i) {
    const std::string here = where + ": figures[" + std::to_string(i) + "]";
    FigureSpec f = read_figure((*figures)[i], here, defaults, *m.files);
    if (const auto [it, fresh] = names.emplace(f.name, i); !fresh) {
      throw ManifestError(here + ".name: '" + f.name + "' is also the name of figures[" +
                          std::to_string(it->second) + "]; names must be unique");
    }
    const std::string golden = (fs::absolute(m.dir) / f.golden_label).lexically_normal().string();
    if (const auto [it, fresh] = goldens.emplace(golden, i); !fresh) {
      throw ManifestError(here + ".golden: '" + f.golden_label +
                          "' is also the golden of figures[" + std::to_string(it->second) +
                          "]; each figure needs its own");
    }
    m.figures.push_back(std::move(f));
  }
}

}  // namespace

Manifest read_manifest(const std::string& path, const std::vector<std::string>& allow_outside) {
  Manifest m;
  m.path = path;
  m.dir = m.path.has_parent_path() ? m.path.parent_path() : fs::path(".");
  const std::string where = path;
  for (const std::string& dir : allow_outside) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw ManifestError("--allow-outside " + dir + ": not a directory");
    }
  }
  json j;
  const std::string source = read_text(m.path);
  try {
    j = scene::parse_json_text(source, where);
  } catch (const scene::SceneError& e) {
    throw ManifestError(e.what());
  }
  try {
    read_figures(j, where, m, allow_outside);
  } catch (const ManifestError& e) {
    throw ManifestError(located(e.what(), where, source));
  }
  return m;
}

}  // namespace rotviz

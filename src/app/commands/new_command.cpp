#include "app/commands/new_command.hpp"

#include "output/atomic_file.hpp"
#include "output/output_error.hpp"
#include "scene/preset.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"
#include "scene/user_text.hpp"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace rotviz {
namespace {

constexpr const char* kSuffix = ".json";
// Where the files `rotviz new` writes expect the schema: beside them (docs/scene-format.md says
// how to write it there with `rotviz schema`, or to map it in the editor's settings).
constexpr const char* kSchemaAddress = "rotviz-scene.schema.json";

// The scene name for a file: its stem with every character outside [A-Za-z0-9_.-] made '-',
// no leading '.', at most kMaxNameLength characters (scene_description.cpp's rule).
std::string scene_name_for(const std::string& path) {
  std::string name = std::filesystem::path(path).stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '-';
  }
  while (!name.empty() && name[0] == '.') name.erase(0, 1);
  if (name.size() > scene::kMaxNameLength) name.resize(scene::kMaxNameLength);
  return name.empty() ? "scene" : name;
}

// Writes `text` to a temporary file beside `path`, then links it to `path`: link(2) fails when
// `path` exists, so an existing file is never replaced, even one created meanwhile.
void write_new_file(const std::string& path, const std::string& text) {
  TemporaryFile tmp(path);
  std::FILE* f = fdopen(tmp.release_fd(), "wb");
  if (!f) throw OutputError("cannot write '" + path + "': " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() &&
                       std::fflush(f) == 0 && fsync(fileno(f)) == 0;
  const int write_errno = errno;
  if (std::fclose(f) != 0 || !written) {
    throw OutputError("cannot write '" + path + "': " + std::strerror(write_errno));
  }
  if (::link(tmp.path().c_str(), path.c_str()) != 0) {
    if (errno == EEXIST) {
      throw OutputError("'" + path + "' already exists; rotviz new does not overwrite files");
    }
    throw OutputError("cannot create '" + path + "': " + std::strerror(errno));
  }
}

// The preset's source with its name replaced by `name` (so renders/NAME.png is the copy's own)
// and a "$schema" line for editors; everything else as the preset has it.
std::string copy_of_preset(const std::string& preset, const std::string& name) {
  std::string text = scene::preset_source(preset);
  const std::string old_name = "\"name\": \"" + preset + "\"";
  const std::size_t at = text.find(old_name);
  if (at != std::string::npos) text.replace(at, old_name.size(), "\"name\": \"" + name + "\"");
  const std::size_t brace = text.find('{');
  if (brace != std::string::npos && text.find("\"$schema\"") == std::string::npos) {
    text.insert(brace + 1, std::string("\n  \"$schema\": \"") + kSchemaAddress + "\",");
  }
  return text;
}

}  // namespace

std::string starter_scene(const std::string& name) {
  std::string text = R"({
  "$schema": "@SCHEMA@",
  "name": "@NAME@",
  "title": "@NAME@",
  "caption": "R = Rot(z, φ),  φ = {angle * t / deg:.0f}°",
  "description": "A starter scene from rotviz new: the world frame, and a body frame turned about z through the angle φ, with the trail of its x axis. Watch it while editing with rotviz view FILE.json, render it with rotviz render FILE.json.",
  "parameters": [
    {"name": "angle", "type": "angle", "default": "60 * deg", "min": "-2 * pi", "max": "2 * pi",
     "description": "the angle φ about z reached on the last frame"}
  ],
  "timeline": {"frames": 61, "fps": 30, "still": 1},
  "define": {
    "R": {"axis_angle": {"axis": [0, 0, 1], "angle": "angle * t"}}
  },
  "elements": [
    {"type": "frame", "style": "world", "labels": ["x", "y", "z"]},
    {"type": "frame", "rotation": "R", "scale": 0.8, "labels": ["x′", "y′", "z′"]},
    {"type": "trail", "rotation": "R", "point": [0.8, 0, 0], "color": "trail-x"}
  ]
}
)";
  auto fill = [&](const std::string& key, const std::string& value) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
      text.replace(at, key.size(), value);
      at += value.size();
    }
  };
  fill("@SCHEMA@", kSchemaAddress);
  fill("@NAME@", name);
  return text;
}

Command add_new_command(CLI::App& root) {
  Command cmd;
  auto path = std::make_shared<std::string>();
  auto from = std::make_shared<std::string>();
  cmd.app = root.add_subcommand(
      "new", "Write a starter scene file (or a copy of a preset's source); never overwrites");
  cmd.app->add_option("file", *path, "the scene file to create, NAME.json")->required();
  cmd.app->add_option("--from", *from, "copy this preset's source instead (see `rotviz list`)");
  cmd.run = [path, from] {
    const std::string& p = *path;
    if (p.size() <= std::strlen(kSuffix) ||
        p.compare(p.size() - std::strlen(kSuffix), std::string::npos, kSuffix) != 0) {
      throw scene::SceneError("new: '" + p + "' does not end in .json (a scene file is NAME.json)");
    }
    std::error_code ec;
    if (std::filesystem::symlink_status(p, ec).type() != std::filesystem::file_type::not_found) {
      throw OutputError("'" + p + "' already exists; rotviz new does not overwrite files");
    }
    const std::string name = scene_name_for(p);
    const std::string text = from->empty() ? starter_scene(name) : copy_of_preset(*from, name);
    scene::parse_scene(text, p);  // what it writes is a valid scene
    write_new_file(p, text);
    // The "$schema" it names: how to write it beside the file when it is not there yet.
    const std::filesystem::path schema = std::filesystem::path(p).parent_path() / kSchemaAddress;
    if (std::filesystem::exists(schema, ec)) {
      std::fprintf(stderr, "wrote %s (its \"$schema\", %s, is beside it)\n",
                   scene::printable_text(p).c_str(),
                   scene::printable_text(schema.string()).c_str());
    } else {
      std::fprintf(stderr,
                   "wrote %s; for an editor's completion write the schema its \"$schema\" names: "
                   "rotviz schema > %s\n",
                   scene::printable_text(p).c_str(),
                   scene::printable_text(schema.string()).c_str());
    }
    return 0;
  };
  return cmd;
}

}  // namespace rotviz

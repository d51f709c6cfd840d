#include "app/commands/describe.hpp"

#include "app/commands/scene_arguments.hpp"
#include "scene/evaluate.hpp"
#include "scene/user_text.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace rotviz {
namespace {

// User text of the scene, escaped for the terminal (scene::printable_text).
std::string shown(const std::string& text) {
  return scene::printable_text(text);
}

// A description's lines, each escaped: its line breaks stay line breaks (a carriage return, a
// control or an escape sequence in it does not reach the terminal).
void print_lines(const std::string& text) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::printf("%s\n", shown(text.substr(start, end - start)).c_str());
    start = end + 1;
  }
}

std::string range_of(const scene::ParameterSpec& p) {
  if (p.type == scene::ParameterType::choice) {
    std::string s;
    for (const std::string& c : p.choices) s += (s.empty() ? "one of " : ", ") + c;
    return s;
  }
  if (!p.min && !p.max) return "";
  auto bound = [&](const std::optional<double>& v, const char* inf) {
    return v ? scene::format_value(p, *v) : std::string(inf);
  };
  return "range [" + bound(p.min, "-inf") + ", " + bound(p.max, "inf") + "]";
}

}  // namespace

Command add_describe_command(CLI::App& root) {
  Command cmd;
  auto args = std::make_shared<SceneArguments>();
  cmd.app = root.add_subcommand("describe", "Describe a preset or scene file and its parameters");
  args->add_to(*cmd.app, false);
  cmd.run = [args] {
    const LoadedScene s = load_scene(*args);
    const scene::SceneDescription& d = s.description;
    std::printf("%s: %s\n", shown(d.name).c_str(), shown(d.title).c_str());
    if (!d.description.empty()) {
      std::printf("\n");
      print_lines(d.description);
    }
    const int frames = scene::frame_count(d, s.params);
    std::printf("\ntimeline: %d frame%s at %g fps%s; the still figure is frame %d\n", frames,
                frames == 1 ? "" : "s", d.timeline.fps, d.timeline.loop ? ", looping" : "",
                scene::still_frame(d, s.params));
    for (const scene::ParameterTrack& t : d.timeline.parameter_tracks) {
      std::printf("  track %s: %s, %zu key%s from %g s to %g s\n", shown(t.parameter).c_str(),
                  shown(t.interpolation).c_str(), t.times.size(), t.times.size() == 1 ? "" : "s",
                  t.times.front(), t.times.back());
    }
    for (const scene::RotationTrack& t : d.timeline.rotation_tracks) {
      if (t.data) {
        std::printf("  rotation track %s: the log %s, %zu samples from %g s to %g s, by slerp\n",
                    shown(t.name).c_str(), shown(t.data->file).c_str(), t.data->times.size(),
                    t.data->times.front(), t.data->times.back());
        continue;
      }
      std::printf("  rotation track %s: %s%s, %zu key%s from %g s to %g s\n", shown(t.name).c_str(),
                  shown(t.interpolation).c_str(), t.ease ? " eased" : "", t.times.size(),
                  t.times.size() == 1 ? "" : "s", t.times.front(), t.times.back());
    }
    std::printf("\nparameters (set with --set name=value; angles in radians, or --degrees):\n");
    std::size_t width = 0;
    for (const auto& p : d.parameters) width = std::max(width, shown(p.name).size());
    for (const auto& p : d.parameters) {
      std::printf("  %-*s  %-7s  default %s\n", static_cast<int>(width), shown(p.name).c_str(),
                  scene::to_string(p.type), shown(scene::format_value(p, p.default_value)).c_str());
      std::printf("  %-*s  %s", static_cast<int>(width), "", shown(p.description).c_str());
      const std::string range = range_of(p);
      if (!range.empty()) std::printf("; %s", shown(range).c_str());
      std::printf("\n");
    }
    return 0;
  };
  return cmd;
}

}  // namespace rotviz

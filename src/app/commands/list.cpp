#include "app/commands/list.hpp"

#include "scene/preset.hpp"
#include "scene/user_text.hpp"

#include <algorithm>
#include <cstdio>

namespace rotviz {

Command add_list_command(CLI::App& root) {
  Command cmd;
  cmd.app = root.add_subcommand("list", "List the preset scenes, one line each");
  cmd.run = [] {
    const std::vector<std::string> names = scene::preset_names();
    std::size_t width = 0;
    for (const std::string& n : names) width = std::max(width, n.size());
    for (const std::string& n : names) {
      const scene::SceneDescription d = scene::load_scene(n);
      std::printf("%-*s  %s\n", static_cast<int>(width), n.c_str(),
                  scene::printable_text(d.title).c_str());
    }
    return 0;
  };
  return cmd;
}

}  // namespace rotviz

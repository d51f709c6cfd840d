#include "app/commands/schema_command.hpp"

#include "scene/scene_schema.hpp"

#include <cstdio>

namespace rotviz {

Command add_schema_command(CLI::App& root) {
  Command cmd;
  cmd.app = root.add_subcommand(
      "schema", "Print the JSON Schema (draft 2020-12) of scene files, for editors and validators");
  cmd.run = [] {
    const std::string text = scene::scene_schema().dump(1) + "\n";
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : 2;
  };
  return cmd;
}

}  // namespace rotviz

#include "app/convert.hpp"

namespace rotviz {

Command add_convert_command(CLI::App& root) {
  Command cmd;
  cmd.app = root.add_subcommand("convert", "Convert rotations between coordinate systems");
  cmd.run = [] { return 2; };
  return cmd;
}

}  // namespace rotviz

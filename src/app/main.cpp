// rotviz: figures and animations of 3D rotations, rendered off-screen.
#include "app/command.hpp"
#include "app/convert.hpp"

#include <iostream>
#include <vector>

int main(int argc, char** argv) {
  // --- Command line --------------------------------------------------------------------------
  CLI::App root{"rotviz: figures and animations of 3D rotations, rendered off-screen"};
  root.require_subcommand(1);
  std::vector<rotviz::Command> commands = {
      rotviz::add_convert_command(root),
  };
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return root.exit(e);
  }

  // --- Run the chosen subcommand -------------------------------------------------------------
  for (const rotviz::Command& cmd : commands) {
    if (cmd.app->parsed()) return cmd.run();
  }
  return 2;
}

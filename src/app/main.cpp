// rotviz: figures and animations of 3D rotations, rendered off-screen.
#include "app/command.hpp"
#include "app/commands/describe.hpp"
#include "app/commands/diff.hpp"
#include "app/commands/gallery.hpp"
#include "app/commands/list.hpp"
#include "app/commands/new_command.hpp"
#include "app/commands/render_command.hpp"
#include "app/commands/schema_command.hpp"
#include "app/commands/test_command.hpp"
#include "app/commands/version.hpp"
#include "app/commands/view_command.hpp"
#include "app/convert/convert.hpp"
#include "app/error_report.hpp"
#include "app/process/huge_pages.hpp"
#include "app/process/interrupt_signals.hpp"
#include "scene/user_text.hpp"
#include "scene/work_budget.hpp"

#include <cstdio>
#include <exception>
#include <vector>

int main(int argc, char** argv) {
  // --- Process set-up ------------------------------------------------------------------------
  rotviz::keep_heap_on_huge_pages();

  // --- Command line --------------------------------------------------------------------------
  CLI::App root{"rotviz: figures and animations of 3D rotations, rendered off-screen"};
  root.require_subcommand(1);
  rotviz::add_version_flag(root);
  const std::vector<rotviz::Command> commands = {
      rotviz::add_list_command(root),   rotviz::add_describe_command(root),
      rotviz::add_render_command(root), rotviz::add_diff_command(root),
      rotviz::add_convert_command(root), rotviz::add_gallery_command(root),
      rotviz::add_view_command(root),   rotviz::add_test_command(root),
      rotviz::add_schema_command(root), rotviz::add_new_command(root),
  };
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "rotviz: %s (see --help)\n",
                 rotviz::scene::printable_text(e.what()).c_str());
    return rotviz::kErrorStatus;
  }

  // --- Run the chosen subcommand; a user's or the environment's failure is one line ----------
  for (const rotviz::Command& cmd : commands) {
    if (!cmd.app->parsed()) continue;
    try {
      return cmd.run();
    } catch (const rotviz::scene::EvaluationStopped& e) {
      // SIGINT or SIGTERM during an evaluation: the unwinding removed every temporary.
      std::fprintf(stderr, "rotviz: stopped by %s\n", rotviz::signal_name(e.signal()));
      return rotviz::interrupted_status(e.signal());
    } catch (const std::exception& e) {  // rotviz::Error of any kind, std::bad_alloc, the rest
      return rotviz::report_error(e);
    }
  }
  return rotviz::kErrorStatus;
}

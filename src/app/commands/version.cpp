#include "app/commands/version.hpp"

#include "app/commands/build_info.hpp"
#include "render/context.hpp"
#include "render/render_error.hpp"

namespace rotviz {

std::string version_text() {
  std::string renderer;
  try {
    const Context context;  // about 150 ms: only --version pays for it
    renderer = context.renderer() + ", OpenGL " + context.version();
  } catch (const RenderError& e) {
    renderer = std::string("unavailable: ") + e.what();
  }
  return std::string("rotviz ") + project_version() + "\ngit revision: " + git_revision() +
         "\nrenderer: " + renderer;
}

void add_version_flag(CLI::App& root) {
  root.set_version_flag("--version", version_text,
                        "Print the version, the git revision and the OpenGL renderer, then exit");
}

}  // namespace rotviz

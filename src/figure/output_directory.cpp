#include "figure/output_directory.hpp"

#include "output/output_error.hpp"

#include <unistd.h>

namespace rotviz {

void prepare_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create directory '" + dir.string() + "': " + ec.message());
  if (!std::filesystem::is_directory(dir)) {
    throw OutputError("'" + dir.string() + "' is not a directory");
  }
  if (access(dir.c_str(), W_OK) != 0) {
    throw OutputError("cannot write into '" + dir.string() + "': permission denied");
  }
}

PngWriteOptions still_png_options(const scene::SceneDescription& d) {
  PngWriteOptions options;
  options.text = {{"Software", "rotviz"}, {"Title", d.title}};
  return options;
}

}  // namespace rotviz

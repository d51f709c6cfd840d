#include "figure/scene_files.hpp"

#include "output/confinement.hpp"
#include "output/output_error.hpp"
#include "scene/scene_error.hpp"

#include <filesystem>

namespace rotviz {

scene::DataFiles confined_data_files(const std::string& scene_path) {
  const std::string folder = std::filesystem::path(scene_path).parent_path().string();
  scene::DataFiles files;
  files.open = [folder = folder.empty() ? std::string(".") : folder](const std::string& path) {
    try {
      const Confinement confined(folder, "the scene file's folder", {},
                                 "a scene reads only the files beside or below it");
      const int fd = confined.open_file(path);
      if (fd < 0) throw scene::SceneError("cannot open " + path + ": no such file");
      return fd;
    } catch (const OutputError& e) {
      throw scene::SceneError(e.what());
    }
  };
  return files;
}

}  // namespace rotviz

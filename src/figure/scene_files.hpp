#pragma once
// The files a scene file's data tracks may read: those beside it or below it, and nothing else
// (a scene from a stranger reads only its own folder: output/confinement.hpp). The command line
// and the Python module load scene files through it.
#include "scene/data_track.hpp"

#include <string>

namespace rotviz {

/// The DataFiles of the scene file `scene_path`: its data tracks open their logs relative to the
/// file's folder, confined to it (symlinks resolved), a refusal as scene::SceneError. A preset
/// name is no file: give scene::DataFiles{} for it (load_scene opens a preset's own data).
scene::DataFiles confined_data_files(const std::string& scene_path);

}  // namespace rotviz

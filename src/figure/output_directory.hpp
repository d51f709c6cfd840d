#pragma once
// Where the render and gallery commands write, checked before any rendering.
#include "output/png.hpp"
#include "scene/scene_description.hpp"

#include <filesystem>

namespace rotviz {

/// Creates `dir` if needed and checks that files can be created in it; throws OutputError.
void prepare_directory(const std::filesystem::path& dir);

/// PNG metadata of a figure: the software and the scene's title.
PngWriteOptions still_png_options(const scene::SceneDescription& d);

}  // namespace rotviz

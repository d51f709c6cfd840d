#pragma once
// `rotviz test --init DIR [SCENE.json...]`: a starter suite, DIR/rotviz-test.json with one
// figure per preset (or per scene file given) at 640x360, and its goldens made by --update.
#include <string>
#include <vector>

namespace rotviz {

/// The manifest's file name in DIR.
inline constexpr const char* kInitManifest = "rotviz-test.json";

/// Writes the manifest (never over an existing one), then runs the suite with --update so that
/// every golden is written. Throws ManifestError (exit 2) for an existing manifest, a scene
/// file that cannot be read, or two scenes of one name; returns run_suite's status.
int init_suite(const std::string& dir, const std::vector<std::string>& scene_files, int jobs);

}  // namespace rotviz

#pragma once
// The manifest of `rotviz test` (docs/testing.md, docs/test-manifest.schema.json): the figures
// of a user's suite, each a scene with parameter values, a frame or a strip of frames, a size,
// and the golden PNG it must match.
#include "figure/frame_range.hpp"
#include "output/confinement.hpp"
#include "output/image_diff.hpp"
#include "scene/user_text.hpp"
#include "so3/error.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotviz {

/// A bad manifest (or a figure that cannot be made from it): one line naming the file and the
/// place, exit 2.
/// The message is kept printable (scene::printable_text), whatever it quotes of the manifest, as
/// SceneError's is: a name holding a control character is quoted with it escaped.
class ManifestError : public Error {
 public:
  explicit ManifestError(const std::string& what)
      : Error(ErrorKind::scene, scene::printable_text(what)) {}
};

/// The most figures in one manifest.
constexpr std::size_t kMaxManifestFigures = 10000;

struct FigureSpec {
  std::string name;         // [A-Za-z0-9_.-], 1..64 characters, not starting with '.'
  std::string description;  // shown in the report
  std::string scene_label;  // a preset's name, or a scene file's path, as the manifest writes it
  bool scene_file = false;  // the label ends in .json: the file is read through Manifest::files
  std::vector<std::string> assignments;  // name=value (--set syntax), sorted by name
  bool degrees = false;
  std::optional<int> frame;  // one frame; neither this nor `frames`: the scene's still
  std::string frames;        // a strip: "F1,F2,..." or "A:B:STEP" (--strip syntax)
  Size size;
  bool transparent = false;
  int supersample = 1;
  DiffTolerance tolerance;
  std::string golden_label;  // as the manifest writes it; read and written through Manifest::files
};

struct Manifest {
  std::filesystem::path path;
  std::filesystem::path dir;  // the directory relative paths start from
  std::vector<FigureSpec> figures;
  // Every file the manifest names (scenes, goldens, the default report directory) is reached
  // through this: inside the manifest's folder or one of --allow-outside (docs/hardening.md).
  std::optional<Confinement> files;
  // The command a hint names for rewriting one figure's golden; empty: `rotviz test PATH
  // --update --only NAME` (the pytest plugin's report names `pytest --rotviz-update`).
  std::string update_command;
};

/// `name` if it may name a figure (1 to scene::kMaxNameLength of A-Z a-z 0-9 - _ ., not starting
/// with '.': it names the report's files); else throws ManifestError saying so, after `where`.
std::string check_figure_name(const std::string& name, const std::string& where);

/// Reads and checks a manifest: JSON syntax (line and column), known keys and types, names
/// unique, paths without control characters, goldens unique .png files, scenes and goldens
/// inside the manifest's folder or a folder of `allow_outside` (the command line's
/// --allow-outside) with symbolic links resolved, sizes within the renderer's limits. The
/// scenes are not loaded (check_figure does). Throws ManifestError.
Manifest read_manifest(const std::string& path, const std::vector<std::string>& allow_outside);

}  // namespace rotviz

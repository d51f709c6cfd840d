#pragma once
// `rotviz render --sheet LIST` (a contact sheet) and `--strip LIST` (a handout strip): chosen
// frames tiled into one PNG.
#include "app/animation/contact_sheet.hpp"
#include "app/commands/scene_arguments.hpp"
#include "app/process/interrupt_signals.hpp"
#include "output/png.hpp"
#include "render/renderer.hpp"

#include <string>
#include <vector>

namespace rotviz {

/// Frame `frame` of the scene as a tile of a sheet or strip: without its title and caption,
/// which would repeat in every cell.
scene::Scene sheet_tile_scene(const LoadedScene& scene, int frame,
                              const scene::StopCheck& stop = {});

/// Renders `frames` (each `supersample`× larger, filtered down) into the cells of `layout` and
/// writes `out` (a .png) with `png`'s metadata. Returns the exit status: 0, or
/// interrupted_status(signal) if stopped before the file was written.
int render_sheet(const LoadedScene& scene, const std::vector<int>& frames,
                 const SheetLayout& layout, const RenderOptions& options, int supersample,
                 const std::string& out, const PngWriteOptions& png, bool quiet,
                 InterruptSignals& signals);

}  // namespace rotviz

#include "output/png_sequence.hpp"

#include "output/output_error.hpp"

#include <cstdio>
#include <filesystem>

namespace rotviz {

std::string sequence_frame_path(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return (std::filesystem::path(dir) / name).string();
}

bool is_complete_frame(const std::string& path, int width, int height) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    const PngFile f = load_png(path);  // decodes every row: a truncated file fails here
    return f.image.width == width && f.image.height == height;
  } catch (const OutputError&) {
    return false;
  }
}

PngSequence::PngSequence(std::string dir, OptionsOf options_of)
    : dir_(std::move(dir)), options_of_(std::move(options_of)) {}

void PngSequence::write(const Image& image, int index) {
  save_png(sequence_frame_path(dir_, index), image, options_of_(index));
}

}  // namespace rotviz

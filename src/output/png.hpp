#pragma once
// PNG files: written by a small encoder over libdeflate (fast: rendered frames are mostly
// background), read through libpng, a decoder built for untrusted input.
#include "image/image.hpp"
#include "output/directory.hpp"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace rotviz {

/// Text chunks (tEXt/iTXt): keyword, UTF-8 value.
using PngText = std::vector<std::pair<std::string, std::string>>;

struct PngWriteOptions {
  int compression = 2;  // libdeflate level 1..12; measured here, 2 is faster than 1 and smaller
  double dpi = 0;       // > 0 writes a pHYs chunk
  PngText text;         // e.g. {"Software", "rotviz"}
};

/// Encodes straight-alpha RGBA8 as an 8-bit RGBA PNG, or RGB when every alpha is 255 (read back
/// as the same RGBA). Throws OutputError.
void write_png(std::FILE* out, const Image& image, const PngWriteOptions& options = {});

/// Writes `path` atomically (temporary file, then rename).
void save_png(const std::string& path, const Image& image, const PngWriteOptions& options = {});
/// The same for the file `name` in `dir`.
void save_png(const Directory& dir, const std::string& name, const Image& image,
              const PngWriteOptions& options = {});

/// The limits a PNG must respect, checked from its header before any pixel memory is
/// allocated: each side, and the area (decoded to RGBA8: 4 bytes a pixel, 256 MiB at the limit).
/// Ancillary chunks (text) are read only up to kMaxPngTextBytes each (decompressed) and the first
/// kMaxPngTextChunks of them: at most 32 MiB of text.
constexpr int kMaxPngSide = 16384;
constexpr long kMaxPngPixels = 8192L * 8192L;
constexpr std::size_t kMaxPngTextBytes = 1u << 20;
constexpr int kMaxPngTextChunks = 32;

struct PngFile {
  Image image;  // converted to 8-bit straight RGBA whatever the file's colour type
  PngText text;
};

/// Reads any PNG colour type into RGBA8. Throws OutputError for a missing, unreadable,
/// truncated or corrupt file, or one beyond the limits above.
PngFile load_png(const std::string& path);
/// The same from an open stream; `name` names it in messages.
PngFile read_png(std::FILE* in, const std::string& name);

}  // namespace rotviz

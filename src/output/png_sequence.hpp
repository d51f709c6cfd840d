#pragma once
// A directory of frame_%05d.png files named by absolute frame index, so that shards of one
// animation rendered apart fit together. Each file is written atomically.
#include "output/frame_sink.hpp"
#include "output/png.hpp"

#include <functional>
#include <string>

namespace rotviz {

/// DIR/frame_NNNNN.png for frame `index` ≥ 0.
std::string sequence_frame_path(const std::string& dir, int index);

/// Whether `path` is a complete, decodable PNG of width × height (what --resume may skip).
bool is_complete_frame(const std::string& path, int width, int height);

class PngSequence : public FrameSink {
 public:
  /// The metadata of frame `index` (its resolution, the record of what made it); called from
  /// several threads at once.
  using OptionsOf = std::function<PngWriteOptions(int index)>;
  /// Precondition: `dir` exists and is writable (see app/output_directory.hpp).
  PngSequence(std::string dir, OptionsOf options_of);
  void write(const Image& image, int index) override;
  bool concurrent() const override { return true; }
  void commit() override {}  // every frame is complete once written

 private:
  std::string dir_;
  OptionsOf options_of_;
};

}  // namespace rotviz

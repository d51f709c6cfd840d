// Fuzz target: the PNG reader behind `rotviz diff` (and `--from-png`), fed the bytes of a file.
// An OutputError is the expected answer to a bad file; anything else is a bug.
#include "output/output_error.hpp"
#include "output/png.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;  // fmemopen needs a non-empty buffer
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(
      fmemopen(const_cast<std::uint8_t*>(data), size, "rb"), &std::fclose);
  if (!in) return 0;
  try {
    rotviz::read_png(in.get(), "fuzz.png");
  } catch (const rotviz::OutputError&) {
  }
  return 0;
}

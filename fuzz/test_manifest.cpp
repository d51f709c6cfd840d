// Fuzz target: a `rotviz test` manifest, read as `rotviz test MANIFEST` reads it: the bytes are
// written to a file in a directory of its own and read_manifest is called on it (a thin call of
// the public reader, so the reader's own rules apply unchanged). A ManifestError is the
// expected answer to bad input (its text is made printable where it is printed: main and
// `rotviz test` escape it); anything else escaping, a crash, a hang or a sanitizer finding is
// a bug.
#include "app/test/manifest.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

// A directory of this process's own, made once and removed at exit.
struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    std::string name = (std::filesystem::temp_directory_path() / "rotviz-fuzz-XXXXXX").string();
    if (mkdtemp(name.data()) == nullptr) std::abort();
    dir = name;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch scratch;
  const std::filesystem::path path = scratch.dir / "manifest.json";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();
  }
  try {
    rotviz::read_manifest(path.string());
  } catch (const rotviz::ManifestError&) {
  }
  return 0;
}

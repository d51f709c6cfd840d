// Fuzz target: bytes as a `rotviz test` manifest, in a folder beside a secret it must not reach
// (issue 31). A fixed tree is made once: home/ holds the manifest, a scene, links inside and
// links out (relative, absolute, a loop); outside/ holds secret.json and secret.png. Each input
// is written as home/m.json and read by read_manifest; then every scene file and golden it
// names is opened as `rotviz test` opens them. Aborts when a file opened is not inside home/
// (its /proc/self/fd path) or is a secret, or when an error message is not one printable line
// or quotes the secret's bytes; any other exception, a crash or a sanitizer finding is a bug.
#include "suite/manifest.hpp"
#include "output/output_error.hpp"
#include "strict_json.hpp"

#include <unistd.h>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

constexpr const char* kSecret = "SECRET-3141592653";

struct Tree {
  fs::path root, home, outside;
  Tree() {
    std::string pattern = (fs::temp_directory_path() / "rotviz-fuzz-manifest-XXXXXX").string();
    root = fs::canonical(mkdtemp(pattern.data()));
    home = root / "home";
    outside = root / "outside";
    fs::create_directories(home / "scenes");
    fs::create_directories(outside);
    std::ofstream(outside / "secret.json") << "\"" << kSecret << "\n";
    std::ofstream(outside / "secret.png") << kSecret;
    std::ofstream(home / "scenes" / "s.json") << R"({"name": "s", "elements": []})";
    std::ofstream(home / "notes.json") << "not json " << kSecret;  // inside, not a scene
    fs::create_directory_symlink("scenes", home / "alias");
    fs::create_directory_symlink("../outside", home / "out");
    fs::create_directory_symlink(outside, home / "out_abs");
    fs::create_symlink("../outside/secret.json", home / "secret.json");
    fs::create_symlink("../outside/secret.png", home / "secret.png");
    fs::create_symlink("loop", home / "loop");
  }
  ~Tree() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

void check_message(const std::string& message) {
  if (!rotviz::fuzz::printable_message(message)) std::abort();
  if (message.find(kSecret) != std::string::npos) std::abort();
}

// The file `fd` is open on lies inside home/ and is no secret.
void check_inside(int fd, const Tree& tree) {
  char target[4096];
  const std::string link = "/proc/self/fd/" + std::to_string(fd);
  const ssize_t n = readlink(link.c_str(), target, sizeof target - 1);
  close(fd);
  if (n <= 0) std::abort();
  const std::string path(target, static_cast<std::size_t>(n));
  if (path.compare(0, tree.home.string().size() + 1, tree.home.string() + "/") != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Tree tree;
  const fs::path manifest = tree.home / "m.json";
  {
    std::ofstream out(manifest, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const rotviz::Manifest m = rotviz::read_manifest(manifest.string(), {});
    for (const rotviz::FigureSpec& f : m.figures) {
      for (const std::string* path : {f.scene_file ? &f.scene_label : nullptr, &f.golden_label}) {
        if (path == nullptr) continue;
        try {
          const int fd = m.files->open_file(*path);
          if (fd >= 0) check_inside(fd, tree);
        } catch (const rotviz::OutputError& e) {
          check_message(e.what());
        }
      }
    }
  } catch (const rotviz::ManifestError& e) {
    check_message(e.what());
  }
  return 0;
}

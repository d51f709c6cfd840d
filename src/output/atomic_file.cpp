#include "output/atomic_file.hpp"

#include "output/output_error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotviz {

void write_atomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string temp = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) {
    throw OutputError("cannot write '" + path + "': " + std::strerror(errno));
  }
  fchmod(fd, 0644);
  std::FILE* f = fdopen(fd, "wb");
  if (!f) {
    const int err = errno;
    close(fd);
    unlink(temp.c_str());
    throw OutputError("cannot write '" + path + "': " + std::strerror(err));
  }
  try {
    write(f);
  } catch (...) {
    std::fclose(f);
    unlink(temp.c_str());
    throw;
  }
  // No fsync: rename is atomic against interruption of the process, which is what a reader
  // of a half-written frame would see; durability across power loss is not promised.
  const bool flushed = std::fflush(f) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !flushed) {
    unlink(temp.c_str());
    throw OutputError("cannot write '" + path + "': " + std::strerror(flushed ? errno : err));
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int rename_err = errno;
    unlink(temp.c_str());
    throw OutputError("cannot write '" + path + "': " + std::strerror(rename_err));
  }
}

}  // namespace rotviz

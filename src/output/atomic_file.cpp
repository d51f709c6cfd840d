#include "output/atomic_file.hpp"

#include "output/output_error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace rotviz {
namespace {

[[noreturn]] void cannot_write(const std::string& target, int err) {
  throw OutputError("cannot write '" + target + "': " + std::strerror(err));
}

}  // namespace

TemporaryFile::TemporaryFile(std::string target) : target_(std::move(target)) {
  namespace fs = std::filesystem;
  const fs::path t(target_);
  const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  path_ = (dir / ("." + t.filename().string() + ".XXXXXX")).string();
  fd_ = mkstemp(path_.data());
  if (fd_ < 0) cannot_write(target_, errno);
  fchmod(fd_, 0644);
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) close(fd_);
  if (!renamed_) unlink(path_.c_str());
}

int TemporaryFile::release_fd() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void TemporaryFile::rename_to_target() {
  if (std::rename(path_.c_str(), target_.c_str()) != 0) cannot_write(target_, errno);
  renamed_ = true;
}

void write_atomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  TemporaryFile temp(path);
  const int fd = temp.release_fd();
  std::FILE* f = fdopen(fd, "wb");
  if (!f) {
    const int err = errno;
    close(fd);
    cannot_write(path, err);
  }
  try {
    write(f);
  } catch (const OutputError& e) {  // e.g. the encoder's "No space left on device"
    std::fclose(f);
    throw OutputError("cannot write '" + path + "': " + e.what());
  } catch (...) {
    std::fclose(f);
    throw;
  }
  // No fsync: rename is atomic against interruption of the process, which is what a reader
  // of a half-written frame would see; durability across power loss is not promised.
  const bool flushed = std::fflush(f) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !flushed) cannot_write(path, flushed ? errno : err);
  temp.rename_to_target();
}

}  // namespace rotviz

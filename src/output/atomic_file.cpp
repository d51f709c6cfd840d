#include "output/atomic_file.hpp"

#include "output/output_error.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>

namespace rotviz {
namespace {

constexpr std::size_t kRandomChars = 6;
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";

[[noreturn]] void cannot_write(const std::string& target, int err) {
  throw OutputError("cannot write '" + target + "': " + std::strerror(err));
}

std::string random_suffix() {
  unsigned char bytes[kRandomChars];
  if (getrandom(bytes, sizeof bytes, 0) != static_cast<ssize_t>(sizeof bytes)) {
    // getrandom cannot fail for 6 bytes once the pool is ready; the clock is a fallback, and
    // O_EXCL makes a collision a retry, never a shared file.
    const auto t = static_cast<unsigned long>(clock());
    for (std::size_t i = 0; i < kRandomChars; ++i) bytes[i] = static_cast<unsigned char>(t >> i);
  }
  std::string s;
  for (unsigned char b : bytes) s += kAlphabet[b % (sizeof kAlphabet - 1)];
  return s;
}

Directory parent_directory(const std::string& target) {
  const std::filesystem::path t(target);
  const std::string dir = t.has_parent_path() ? t.parent_path().string() : std::string(".");
  const int fd = open(dir.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) cannot_write(target, errno);
  return Directory(fd, t.has_parent_path() ? dir : std::string());
}

}  // namespace

std::string temporary_prefix(const std::string& name) {
  std::size_t keep = std::min(name.size(), static_cast<std::size_t>(NAME_MAX) - kRandomChars - 2);
  while (keep > 0 && keep < name.size() && (static_cast<unsigned char>(name[keep]) & 0xC0) == 0x80)
    --keep;  // not inside a UTF-8 character
  return "." + name.substr(0, keep) + ".";
}

TemporaryFile::TemporaryFile(std::string target)
    : dir_(parent_directory(target)),
      name_(std::filesystem::path(target).filename().string()),
      target_(std::move(target)) {
  create();
}

TemporaryFile::TemporaryFile(const Directory& dir, std::string name)
    : dir_(dir.duplicate()), name_(std::move(name)), target_(dir_.path_of(name_)) {
  create();
}

void TemporaryFile::create() {
  const std::string prefix = temporary_prefix(name_);
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temp_ = prefix + random_suffix();
    // O_EXCL: never an existing file, never through a symbolic link. 0666: the umask decides.
    fd_ = openat(dir_.fd(), temp_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST) cannot_write(target_, errno);
  }
  if (fd_ < 0) cannot_write(target_, EEXIST);
  path_ = dir_.path_of(temp_);
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) close(fd_);
  if (!renamed_) unlinkat(dir_.fd(), temp_.c_str(), 0);
}

int TemporaryFile::release_fd() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void TemporaryFile::rename_to_target() {
  // A file replaced keeps its mode (the umask made the temporary's).
  struct stat old {};
  if (fstatat(dir_.fd(), name_.c_str(), &old, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(old.st_mode)) {
    fchmodat(dir_.fd(), temp_.c_str(), old.st_mode & 07777, 0);
  }
  if (renameat(dir_.fd(), temp_.c_str(), dir_.fd(), name_.c_str()) != 0) {
    cannot_write(target_, errno);
  }
  renamed_ = true;
}

namespace {

void write_into(TemporaryFile& temp, const std::function<void(std::FILE*)>& write) {
  const std::string& path = temp.target();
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

}  // namespace

void write_atomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  TemporaryFile temp(path);
  write_into(temp, write);
}

void write_atomically(const Directory& dir, const std::string& name,
                      const std::function<void(std::FILE*)>& write) {
  TemporaryFile temp(dir, name);
  write_into(temp, write);
}

int remove_stale_temporaries(const Directory& dir, const std::vector<std::string>& names) {
  std::set<std::string> prefixes;
  for (const std::string& n : names) prefixes.insert(temporary_prefix(n));
  const int fd = openat(dir.fd(), ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return 0;
  const std::unique_ptr<DIR, int (*)(DIR*)> listing(fdopendir(fd), &closedir);
  if (!listing) {
    close(fd);
    return 0;
  }
  int removed = 0;
  while (const dirent* e = readdir(listing.get())) {
    const std::string entry = e->d_name;
    if (entry.size() <= kRandomChars) continue;
    const std::string prefix = entry.substr(0, entry.size() - kRandomChars);
    const bool random = entry.find_first_not_of(kAlphabet, prefix.size()) == std::string::npos;
    struct stat st {};
    if (random && prefixes.count(prefix) != 0 &&
        fstatat(dir.fd(), entry.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode) &&
        unlinkat(dir.fd(), entry.c_str(), 0) == 0) {
      ++removed;
    }
  }
  return removed;
}

}  // namespace rotviz

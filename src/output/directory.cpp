#include "output/directory.hpp"

#include "output/output_error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <utility>

namespace rotviz {

Directory Directory::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw OutputError("cannot open directory '" + path + "': " + std::strerror(errno));
  return Directory(fd, path);
}

Directory::Directory(int fd, std::string label) : fd_(fd), label_(std::move(label)) {}

Directory::~Directory() {
  if (fd_ >= 0) close(fd_);
}

Directory::Directory(Directory&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), label_(std::move(other.label_)) {}

Directory& Directory::operator=(Directory&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    label_ = std::move(other.label_);
  }
  return *this;
}

Directory Directory::duplicate() const {
  const int fd = fcntl(fd_, F_DUPFD_CLOEXEC, 0);
  if (fd < 0) throw OutputError("cannot open directory '" + label_ + "': " + std::strerror(errno));
  return Directory(fd, label_);
}

Directory Directory::subdirectory(const std::string& name, bool create) const {
  const std::string label = path_of(name);
  if (create && mkdirat(fd_, name.c_str(), 0777) != 0 && errno != EEXIST) {
    throw OutputError("cannot create directory '" + label + "': " + std::strerror(errno));
  }
  // O_NOFOLLOW with O_PATH opens a symbolic link itself: fstat tells it from a directory.
  const int fd = openat(fd_, name.c_str(), O_PATH | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) throw OutputError("cannot open directory '" + label + "': " + std::strerror(errno));
  Directory dir(fd, label);
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw OutputError(
        "'" + label + "' is " +
        (S_ISLNK(st.st_mode) ? "a symbolic link (not followed here)" : "not a directory"));
  }
  return dir;
}

std::string Directory::path_of(const std::string& name) const {
  if (label_.empty() || label_ == ".") return name;
  return label_.back() == '/' ? label_ + name : label_ + "/" + name;
}

}  // namespace rotviz

#include "output/confinement.hpp"

#include "output/output_error.hpp"
#include "scene/user_text.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <deque>
#include <filesystem>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

// The kernel's own limit on the links one path may pass (MAXSYMLINKS, path_resolution(7)).
constexpr int kMaxLinks = 40;

std::string quoted(const std::string& path) {
  return "'" + scene::printable_text(path, scene::kQuotedChars * 4) + "'";
}

std::deque<std::string> components(const std::string& path) {
  std::deque<std::string> out;
  for (const fs::path& c : fs::path(path).relative_path()) out.push_back(c.string());
  return out;
}

std::string joined(const std::deque<std::string>& parts) {
  fs::path p;
  for (const std::string& c : parts) p /= c;
  return p.string();
}

bool only_dots(const std::deque<std::string>& parts) {
  return std::all_of(parts.begin(), parts.end(),
                     [](const std::string& c) { return c.empty() || c == "."; });
}

std::string read_link(int fd, const std::string& label) {
  std::string target(PATH_MAX, '\0');
  const ssize_t n = readlinkat(fd, "", target.data(), target.size());
  if (n <= 0) throw OutputError("cannot read the symbolic link " + quoted(label));
  target.resize(static_cast<std::size_t>(n));
  return target;
}

}  // namespace

Confinement::Confinement(const std::string& home, std::string home_role,
                         const std::vector<std::string>& allowed, std::string remedy)
    : home_role_(std::move(home_role)), remedy_(std::move(remedy)) {
  std::vector<std::string> folders = {home};
  folders.insert(folders.end(), allowed.begin(), allowed.end());
  for (const std::string& f : folders) {
    std::error_code ec;
    const fs::path absolute = fs::canonical(f, ec);
    if (ec) throw OutputError("cannot open the folder " + quoted(f) + ": " + ec.message());
    roots_.push_back({absolute.string(), f, Directory::open(f)});
  }
}

void Confinement::check_characters(const std::string& path) {
  if (path.empty()) throw OutputError("an empty path");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto c = static_cast<unsigned char>(path[i]);
    const auto next = i + 1 < path.size() ? static_cast<unsigned char>(path[i + 1]) : 0;
    if (c < 0x20 || c == 0x7F || (c == 0xC2 && next >= 0x80 && next <= 0x9F)) {
      throw OutputError(quoted(path) + " holds a control character at byte " + std::to_string(i) +
                        "; a path may not (no NUL, no U+0001..001F, U+007F..009F)");
    }
  }
}

Confinement::Found Confinement::walk(const std::string& path, Want want, bool create) const {
  check_characters(path);
  std::vector<Directory> stack;    // the root's directory, then each directory entered below it
  std::vector<std::string> names;  // the names of those below the root
  std::deque<std::string> pending;
  const Root* root = nullptr;
  // Continues the walk at `absolute` (lexically normal) from the permitted folder holding it.
  const auto enter = [&](const fs::path& absolute) {
    for (const Root& r : roots_) {
      const fs::path rel = absolute.lexically_relative(r.absolute);
      if (rel.empty() || *rel.begin() == "..") continue;
      root = &r;
      stack.clear();
      names.clear();
      stack.push_back(r.dir.duplicate());
      pending = components(rel.string());
      return;
    }
    std::string more;
    for (std::size_t i = 1; i < roots_.size(); ++i) more += " or " + quoted(roots_[i].label);
    throw OutputError(quoted(path) + " leads outside " + home_role_ + " " +
                      quoted(roots_.front().label) + more + " (to " + quoted(absolute.string()) +
                      ")" + (remedy_.empty() ? "" : "; " + remedy_));
  };
  if (fs::path(path).is_absolute()) {
    enter(fs::path(path).lexically_normal());
  } else {
    root = &roots_.front();
    stack.push_back(root->dir.duplicate());
    pending = components(path);
  }
  int links = 0;
  while (!pending.empty()) {
    const std::string c = pending.front();
    pending.pop_front();
    if (c.empty() || c == ".") continue;
    if (c == "..") {
      if (stack.size() > 1) {
        stack.pop_back();
        names.pop_back();
      } else {
        enter((fs::path(root->absolute).parent_path() / joined(pending)).lexically_normal());
      }
      continue;
    }
    const bool last = only_dots(pending);
    const Directory& here = stack.back();
    if (last && want == Want::parent) return Found{here.duplicate(), c};
    // O_PATH | O_NOFOLLOW opens a symbolic link itself (fstat tells), never what it points to.
    int fd = openat(here.fd(), c.c_str(), O_PATH | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0 && errno == ENOENT && create && (!last || want == Want::directory)) {
      if (mkdirat(here.fd(), c.c_str(), 0777) != 0 && errno != EEXIST) {
        throw OutputError("cannot create directory " + quoted(here.path_of(c)) + ": " +
                          std::strerror(errno));
      }
      fd = openat(here.fd(), c.c_str(), O_PATH | O_NOFOLLOW | O_CLOEXEC);
    }
    if (fd < 0) {
      if (errno == ENOENT && want == Want::check &&
          std::find(pending.begin(), pending.end(), "..") != pending.end()) {
        // "missing/../../x": what --update would make climbs back out; where it lands is checked
        // (lexically: nothing below the missing directory exists to be a link).
        fs::path at = root->absolute;
        for (const std::string& n : names) at /= n;
        enter((at / c / joined(pending)).lexically_normal());
        continue;
      }
      if (errno == ENOENT && (want == Want::file || want == Want::check)) {
        return Found{here.duplicate(), c};
      }
      throw OutputError("cannot open " + quoted(path) + ": " + std::strerror(errno));
    }
    Directory entry(fd, here.path_of(c));
    struct stat st {};
    if (fstat(fd, &st) != 0) {
      throw OutputError("cannot open " + quoted(path) + ": " + std::strerror(errno));
    }
    if (S_ISLNK(st.st_mode)) {
      if (++links > kMaxLinks) {
        throw OutputError(quoted(path) + " passes more than " + std::to_string(kMaxLinks) +
                          " symbolic links");
      }
      const std::string target = read_link(fd, entry.label());
      if (target.front() == '/') {
        enter((fs::path(target) / joined(pending)).lexically_normal());
      } else {
        std::deque<std::string> parts = components(target);
        pending.insert(pending.begin(), parts.begin(), parts.end());
      }
      continue;
    }
    if (last && want == Want::directory) {
      if (!S_ISDIR(st.st_mode)) throw OutputError(quoted(path) + " is not a directory");
      return Found{std::move(entry), ""};
    }
    if (last) {
      if (!S_ISREG(st.st_mode)) throw OutputError(quoted(path) + " is not a regular file");
      if (want == Want::check) return Found{here.duplicate(), c};
      // O_NONBLOCK: a FIFO swapped in meanwhile cannot block the open; fstat checks it is the
      // file the walk found.
      const int file = openat(here.fd(), c.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
      struct stat now {};
      if (file < 0 || fstat(file, &now) != 0 || now.st_ino != st.st_ino ||
          now.st_dev != st.st_dev) {
        const int err = file < 0 ? errno : ESTALE;
        if (file >= 0) close(file);
        throw OutputError("cannot open " + quoted(path) + ": " + std::strerror(err));
      }
      fcntl(file, F_SETFL, fcntl(file, F_GETFL) & ~O_NONBLOCK);
      return Found{here.duplicate(), c, file};
    }
    if (!S_ISDIR(st.st_mode)) {
      throw OutputError("cannot open " + quoted(path) + ": " + quoted(entry.label()) +
                        " is not a directory");
    }
    stack.push_back(std::move(entry));
    names.push_back(c);
  }
  if (want == Want::directory || want == Want::check) return Found{stack.back().duplicate(), ""};
  throw OutputError(quoted(path) + " names a directory, not a file");
}

int Confinement::open_file(const std::string& path) const {
  return walk(path, Want::file, false).fd;
}

Directory Confinement::open_directory(const std::string& path, bool create) const {
  return std::move(walk(path, Want::directory, create).dir);
}

std::pair<Directory, std::string> Confinement::parent_of(const std::string& path,
                                                         bool create) const {
  Found f = walk(path, Want::parent, create);
  return {std::move(f.dir), f.name};
}

void Confinement::check(const std::string& path) const {
  walk(path, Want::check, false);
}

}  // namespace rotviz

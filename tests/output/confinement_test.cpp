// Confinement (issue 31, items 4, 5, 7): paths walked component by component beneath the
// permitted folders, symbolic links resolved by the walk and refused where they leave them.
#include "output/confinement.hpp"
#include "output/output_error.hpp"
#include "output/temp_dir.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace rotviz {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;
using testing::TempDir;
using testing::write_bytes;

std::string read_fd(int fd) {
  std::string out;
  char buffer[256];
  ssize_t n;
  while ((n = read(fd, buffer, sizeof buffer)) > 0) out.append(buffer, static_cast<std::size_t>(n));
  close(fd);
  return out;
}

// home/ with a file, a subdirectory, links inside and out; outside/ beside it with a secret.
struct Tree {
  TempDir dir;
  std::string home = dir / "home", outside = dir / "outside";
  Tree() {
    fs::create_directories(home + "/sub");
    fs::create_directories(outside);
    write_bytes(home + "/sub/a.txt", "inside");
    write_bytes(outside + "/secret.txt", "secret");
    fs::create_directory_symlink("sub", home + "/alias");             // inside, relative
    fs::create_directory_symlink(home + "/sub", home + "/absolute");  // inside, absolute
    fs::create_directory_symlink("../outside", home + "/out");        // leaves by ..
    fs::create_directory_symlink(outside, home + "/out_abs");         // leaves absolutely
    fs::create_symlink("../../outside/secret.txt", home + "/sub/s.txt");
    fs::create_symlink("loop2", home + "/loop1");
    fs::create_symlink("loop1", home + "/loop2");
  }
};

std::string refusal(const Confinement& c, const std::string& path) {
  try {
    const int fd = c.open_file(path);
    if (fd >= 0) close(fd);
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(Confinement, ReadsFilesInsideThroughLinksThatStayInside) {
  Tree t;
  const Confinement c(t.home, "the manifest's folder", {});
  for (const char* path : {"sub/a.txt", "alias/a.txt", "absolute/a.txt", "sub/../sub/a.txt",
                           "./alias/../sub/./a.txt"}) {
    const int fd = c.open_file(path);
    ASSERT_GE(fd, 0) << path;
    EXPECT_EQ(read_fd(fd), "inside") << path;
  }
  EXPECT_EQ(c.open_file("sub/missing.txt"), -1);
  EXPECT_EQ(c.open_file("missing/a.txt"), -1);
}

TEST(Confinement, RefusesEveryWayOut) {
  Tree t;
  const Confinement c(t.home, "the manifest's folder", {});
  for (const std::string& path : std::vector<std::string>{
           "../outside/secret.txt", "out/secret.txt", "out_abs/secret.txt", "sub/s.txt",
           "sub/../../outside/secret.txt", t.outside + "/secret.txt", "/etc/passwd",
           "alias/../../outside/secret.txt"}) {
    const std::string e = refusal(c, path);
    EXPECT_NE(e.find("leads outside the manifest's folder"), std::string::npos)
        << path << ": " << e;
    EXPECT_NE(e.find("--allow-outside DIR"), std::string::npos) << e;
  }
  EXPECT_NE(refusal(c, "loop1").find("more than 40 symbolic links"), std::string::npos);
  // A missing directory (that --update would make) does not hide a way out behind it.
  EXPECT_THROW(c.check("missing/../../outside/secret.txt"), OutputError);
  EXPECT_NO_THROW(c.check("missing/../sub/a.txt"));
  EXPECT_NO_THROW(c.check("missing/deeper/g.png"));
  EXPECT_NE(refusal(c, "sub").find("not a regular file"), std::string::npos);
}

TEST(Confinement, AllowedFoldersAreReachedThroughLinksAndAbsolutePaths) {
  Tree t;
  const Confinement c(t.home, "the manifest's folder", {t.outside});
  for (const std::string& path : std::vector<std::string>{"out/secret.txt", "out_abs/secret.txt",
                                                          "sub/s.txt", t.outside + "/secret.txt"}) {
    const int fd = c.open_file(path);
    ASSERT_GE(fd, 0) << path;
    EXPECT_EQ(read_fd(fd), "secret") << path;
  }
  EXPECT_NE(refusal(c, "/etc/passwd").find("leads outside"), std::string::npos);
}

TEST(Confinement, WritersGetTheDirectoryAndAPlainName) {
  Tree t;
  const Confinement c(t.home, "the manifest's folder", {});
  const auto [dir, name] = c.parent_of("new/deeper/g.png", true);
  EXPECT_EQ(name, "g.png");
  EXPECT_TRUE(fs::is_directory(t.home + "/new/deeper"));
  EXPECT_NE(
      [&] {
        try {
          c.parent_of("out/g.png", true);
        } catch (const OutputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }()
          .find("leads outside"),
      std::string::npos);
  EXPECT_FALSE(fs::exists(t.outside + "/g.png"));
  // A directory made beneath: a link that leaves is refused, nothing is made outside.
  EXPECT_THROW(c.open_directory("out/report", true), OutputError);
  EXPECT_FALSE(fs::exists(t.outside + "/report"));
  EXPECT_NO_THROW(c.open_directory("alias/report", true));
  EXPECT_TRUE(fs::is_directory(t.home + "/sub/report"));
}

TEST(Confinement, RefusesControlCharacters) {
  for (const std::string& path :
       {std::string("a\0.json", 7), std::string("a\x1b.png"), std::string("a\r.png"),
        std::string("a\x7f.png"), std::string("a\xc2\x9b.png"), std::string()}) {
    EXPECT_THROW(Confinement::check_characters(path), OutputError);
  }
  EXPECT_NO_THROW(Confinement::check_characters("goldens/été φ.png"));
}

}  // namespace
}  // namespace rotviz

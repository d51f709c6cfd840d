// Atomic writes: readers see the old file or the complete new one; no temporary is left behind.
#include "output/atomic_file.hpp"
#include "output/output_error.hpp"
#include "output/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace rotviz {
namespace {

using testing::read_bytes;
using testing::TempDir;
using testing::write_bytes;

void put(std::FILE* f, const std::string& s) {
  std::fwrite(s.data(), 1, s.size(), f);
}

TEST(AtomicFile, WritesTheFileAndNothingElse) {
  TempDir dir;
  write_atomically(dir / "out.txt", [](std::FILE* f) { put(f, "new contents"); });
  EXPECT_EQ(read_bytes(dir / "out.txt"), "new contents");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
  struct stat st {};
  ASSERT_EQ(stat((dir / "out.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);  // an ordinary file, not mkstemp's 0600
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  TempDir dir;
  write_bytes(dir / "out.txt", "old contents that are longer");
  write_atomically(dir / "out.txt", [](std::FILE* f) { put(f, "new"); });
  EXPECT_EQ(read_bytes(dir / "out.txt"), "new");
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST(AtomicFile, ExistingFileIsUnchangedWhenTheWriterThrows) {
  TempDir dir;
  write_bytes(dir / "out.txt", "old");
  EXPECT_THROW(write_atomically(dir / "out.txt",
                                [](std::FILE* f) {
                                  put(f, "half of the new");
                                  std::fflush(f);
                                  throw std::runtime_error("encoder failed");
                                }),
               std::runtime_error);
  EXPECT_EQ(read_bytes(dir / "out.txt"), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});  // no temporary left
  // A throwing writer and no previous file: no file at all.
  EXPECT_THROW(write_atomically(dir / "fresh.txt", [](std::FILE*) { throw OutputError("x"); }),
               OutputError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, UnwritableDirectoryIsAnOutputError) {
  TempDir dir;
  write_bytes(dir / "plain", "a regular file");
  // Root may write anywhere it has permission bits for, so use paths that cannot exist:
  // under a regular file (ENOTDIR), under a missing directory, and in /proc.
  for (const std::string& path :
       {dir / "plain/out.png", dir / "missing/out.png", std::string("/proc/rotviz-test-out.png")}) {
    bool called = false;
    try {
      write_atomically(path, [&](std::FILE*) { called = true; });
      ADD_FAILURE() << path << " was written";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    EXPECT_FALSE(called) << path;
  }
  EXPECT_EQ(read_bytes(dir / "plain"), "a regular file");
}

TEST(AtomicFile, TargetThatIsADirectoryIsRefusedAndCleanedUp) {
  TempDir dir;
  std::filesystem::create_directory(dir / "sub");
  write_bytes(dir / "sub/keep", "x");
  EXPECT_THROW(write_atomically(dir / "sub", [](std::FILE* f) { put(f, "data"); }), OutputError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"sub"});
  EXPECT_EQ(read_bytes(dir / "sub/keep"), "x");
}

}  // namespace
}  // namespace rotviz

// Atomic writes: readers see the old file or the complete new one; no temporary is left behind.
#include "output/atomic_file.hpp"
#include "output/output_error.hpp"
#include "output/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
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
  const mode_t mask = umask(0);
  umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666u & ~mask);  // as open(2) makes a file, not mkstemp's 0600
}

// Issue 31, item 11: the umask decides a new file's mode; a replaced file keeps its own.
TEST(AtomicFile, TheUmaskDecidesAndAReplacedFileKeepsItsMode) {
  TempDir dir;
  const mode_t saved = umask(0077);
  write_atomically(dir / "private.txt", [](std::FILE* f) { put(f, "x"); });
  umask(0002);
  write_atomically(dir / "shared.txt", [](std::FILE* f) { put(f, "x"); });
  write_bytes(dir / "kept.txt", "old");
  chmod((dir / "kept.txt").c_str(), 0640);
  write_atomically(dir / "kept.txt", [](std::FILE* f) { put(f, "new"); });
  umask(saved);
  struct stat st {};
  ASSERT_EQ(stat((dir / "private.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(stat((dir / "shared.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0664u);
  ASSERT_EQ(stat((dir / "kept.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(read_bytes(dir / "kept.txt"), "new");
}

// Issue 31, item 11: a name of NAME_MAX (255) bytes, and its temporary, fit in one component.
TEST(AtomicFile, NamesUpToTheLongestFileNameAreWritten) {
  TempDir dir;
  for (const std::size_t length : {246u, 247u, 248u, 255u}) {
    const std::string name(length, 'n');
    write_atomically(dir / name, [](std::FILE* f) { put(f, "x"); });
    EXPECT_EQ(read_bytes(dir / name), "x") << length;
    EXPECT_LE(temporary_prefix(name).size() + 6, 255u);
  }
  EXPECT_EQ(dir.entries().size(), 4u);
  // A cut never splits a UTF-8 character.
  const std::string greek = std::string(245, 'a') + "φφφ";  // 251 bytes
  EXPECT_EQ(temporary_prefix(greek), "." + std::string(245, 'a') + "φ.");
}

// Issue 31, item 11: --resume removes the temporaries killed writers of its files left, and
// nothing else.
TEST(AtomicFile, RemovesOnlyTheStaleTemporariesOfTheNamesGiven) {
  TempDir dir;
  for (const char* name : {".f1.png.Ab3xYz", ".f2.png.000000", ".f3.png.Ab3xYz", ".f1.png.Ab3xY",
                           ".f1.png.Ab-xYz", "f1.png", ".f1.png.Ab3xYzz"}) {
    write_bytes(dir / name, "x");
  }
  EXPECT_EQ(remove_stale_temporaries(Directory::open(dir.path().string()), {"f1.png", "f2.png"}),
            2);
  std::vector<std::string> left = dir.entries();
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".f1.png.Ab-xYz", ".f1.png.Ab3xY", ".f1.png.Ab3xYzz",
                                            ".f3.png.Ab3xYz", "f1.png"}));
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

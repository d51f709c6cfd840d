// Child processes fed on a pipe (ffmpeg's runner): input arrives, exit status and the last
// stderr line come back, a reader that has gone is a false return (no SIGPIPE), a missing
// program is ProgramNotFound, and a child still running is killed.
#include "output/child_process.hpp"
#include "output/temp_dir.hpp"

#include <gtest/gtest.h>

#include <sys/types.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

namespace rotviz {
namespace {

using testing::read_bytes;
using testing::TempDir;

TEST(ChildProcess, FeedsStdinAndReportsTheExitStatus) {
  TempDir dir;
  const std::string out = dir / "copy";
  ChildProcess child({"sh", "-c", "cat > '" + out + "'"});
  std::string data(3 << 20, 'x');  // larger than a pipe's buffer
  for (std::size_t i = 0; i < data.size(); i += 4097) data[i] = static_cast<char>(i % 251);
  ASSERT_TRUE(child.write_stdin(data.data(), data.size()));
  EXPECT_EQ(child.close_and_wait(), 0);
  EXPECT_EQ(read_bytes(out), data);
}

TEST(ChildProcess, KeepsTheLastStderrLine) {
  ChildProcess child({"sh", "-c", "echo first >&2; echo 'the last line  ' >&2; echo >&2; exit 3"});
  EXPECT_EQ(child.close_and_wait(), 3);
  EXPECT_EQ(child.last_error_line(), "the last line");
}

TEST(ChildProcess, AReaderThatHasGoneIsFalseNotSigpipe) {
  ChildProcess child({"sh", "-c", "exit 0"});  // reads nothing and exits
  const std::string data(4 << 20, 'y');
  bool written = true;
  for (int i = 0; i < 50 && written; ++i) written = child.write_stdin(data.data(), data.size());
  EXPECT_FALSE(written);  // and this process is still alive
  sigset_t pending;
  sigpending(&pending);
  EXPECT_EQ(sigismember(&pending, SIGPIPE), 0) << "the SIGPIPE was not consumed";
  EXPECT_EQ(child.close_and_wait(), 0);
}

TEST(ChildProcess, ReadsStdoutLineByLine) {
  ChildProcess child({"sh", "-c", "while read x; do echo \"got $x\"; done; printf partial"},
                     ChildOutput::lines);
  std::string line;
  for (const std::string word : {"one", "two"}) {
    const std::string input = word + "\n";
    ASSERT_TRUE(child.write_stdin(input.data(), input.size()));
    ASSERT_TRUE(child.read_line(line));  // an answer to each request, before the next one
    EXPECT_EQ(line, "got " + word);
  }
  EXPECT_EQ(child.close_and_wait(), 0);
  EXPECT_FALSE(child.read_line(line)) << "an unterminated last line is not a line";
}

TEST(ChildProcess, AMissingProgramIsProgramNotFound) {
  EXPECT_THROW(ChildProcess({"rotviz-test-no-such-program"}), ProgramNotFound);
}

TEST(ChildProcess, DestructionKillsARunningChild) {
  // A child that would run for a day: a destructor that waited instead of killing would hang
  // the test (ctest's timeout fails it). After destruction the process is gone (killed and
  // reaped). No clock is read.
  TempDir dir;
  const std::string pid_file = dir / "pid";
  pid_t pid = 0;
  {
    ChildProcess child({"sh", "-c",
                        "echo $$ > '" + pid_file + ".tmp' && mv '" + pid_file + ".tmp' '" +
                            pid_file + "' && exec sleep 86400"});
    while (!std::filesystem::exists(pid_file))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    pid = static_cast<pid_t>(std::stol(read_bytes(pid_file)));
    ASSERT_EQ(kill(pid, 0), 0) << "the child is not running";
  }
  EXPECT_EQ(kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH) << "process " << pid << " is still there after the destructor";
}

}  // namespace
}  // namespace rotviz

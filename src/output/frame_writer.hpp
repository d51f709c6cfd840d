#pragma once
// Encodes and writes PNG frames on worker threads while the caller renders the next frame.
#include "output/png.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace rotviz {

class FrameWriter {
 public:
  /// `threads` encoders; at most `queue_limit` frames wait, so memory stays bounded.
  FrameWriter(int threads, std::size_t queue_limit, PngWriteOptions options);
  ~FrameWriter();  // waits for the queued frames; errors are reported by finish()
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Queues `image` for `path` (written atomically); blocks while the queue is full. Rethrows
  /// the first error of a worker.
  void submit(Image image, std::string path);
  /// An image buffer to render the next frame into (recycled from written frames).
  Image take_buffer();
  /// Waits until every queued frame is written; rethrows the first worker error.
  void finish();

 private:
  struct Job {
    Image image;
    std::string path;
  };
  void work();
  void rethrow_locked();

  PngWriteOptions options_;
  std::size_t queue_limit_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  std::vector<Image> spare_;
  std::size_t busy_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace rotviz

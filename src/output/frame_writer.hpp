#pragma once
// Hands rendered frames to a FrameSink on worker threads while the caller renders the next one.
#include "output/frame_sink.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace rotviz {

class FrameWriter {
 public:
  /// `threads` workers calling `sink.write` (more than one only for a concurrent sink); at most
  /// `queue_limit` frames wait, so memory stays bounded. `sink` must outlive the writer.
  FrameWriter(FrameSink& sink, int threads, std::size_t queue_limit);
  ~FrameWriter();  // waits for the queued frames; errors are reported by finish()
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Queues `image` as frame `index`; blocks while the queue is full. Rethrows the first error
  /// of a worker.
  void submit(Image image, int index);
  /// An image buffer to render the next frame into (recycled from written frames).
  Image take_buffer();
  /// Waits until every queued frame is written; rethrows the first worker error. Does not
  /// commit the sink.
  void finish();

 private:
  struct Job {
    Image image;
    int index = 0;
  };
  void work();
  void rethrow_locked();

  FrameSink& sink_;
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

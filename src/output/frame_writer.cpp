#include "output/frame_writer.hpp"

#include <cassert>

namespace rotviz {

FrameWriter::FrameWriter(FrameSink& sink, int threads, std::size_t queue_limit)
    : sink_(sink), queue_limit_(queue_limit) {
  assert((threads == 1 || sink.concurrent()) && "this sink takes its frames in order");
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void FrameWriter::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

void FrameWriter::submit(Image image, int index) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < queue_limit_ || error_; });
  rethrow_locked();
  jobs_.push_back({std::move(image), index});
  changed_.notify_all();
}

Image FrameWriter::take_buffer() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (spare_.empty()) return Image();
  Image image = std::move(spare_.back());
  spare_.pop_back();
  return image;
}

void FrameWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (jobs_.empty() && busy_ == 0) || error_; });
  rethrow_locked();
}

void FrameWriter::work() {
  for (;;) {
    Job job;
    bool skip = false;  // after a failure the remaining frames are dropped
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !jobs_.empty() || stopping_; });
      if (jobs_.empty()) return;  // stopping and nothing left
      job = std::move(jobs_.front());
      jobs_.pop_front();
      ++busy_;
      skip = error_ != nullptr;
    }
    std::exception_ptr failure;
    if (!skip) {
      try {
        sink_.write(job.image, job.index);
      } catch (...) {
        failure = std::current_exception();
      }
    }
    {
      std::unique_lock<std::mutex> lock(mutex_);
      --busy_;
      if (failure && !error_) error_ = failure;
      spare_.push_back(std::move(job.image));
    }
    changed_.notify_all();
  }
}

}  // namespace rotviz

#include "app/test/worker_pool.hpp"

#include "output/child_process.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace rotviz {
namespace {

// What the serving threads share.
struct Shared {
  Shared(const std::vector<std::string>& a, const std::vector<std::size_t>& i,
         const std::function<void(std::size_t, const FigureResult&)>& r)
      : argv(a), indices(i), on_result(r), results(i.size()), done(i.size(), false) {}
  const std::vector<std::string>& argv;
  const std::vector<std::size_t>& indices;
  const std::function<void(std::size_t, const FigureResult&)>& on_result;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards everything below
  std::condition_variable finished_cv;
  int finished = 0;
  std::vector<FigureResult> results;
  std::vector<bool> done;
  std::size_t delivered = 0;
  std::string renderer, version, startup_error;
  std::vector<const ChildProcess*> running;  // workers with a figure: SIGTERM reaches them
};

// A worker busy with a figure, which a stop must reach (it may be in a long evaluation); it
// leaves `running` before it is reaped, so the main thread never signals a reaped process.
class Busy {
 public:
  Busy(Shared& s, const ChildProcess& child) : s_(s), child_(child) {
    std::lock_guard<std::mutex> lock(s_.mutex);
    s_.running.push_back(&child_);
    if (s_.stop) child_.terminate();  // the stop came before this figure started
  }
  ~Busy() {
    std::lock_guard<std::mutex> lock(s_.mutex);
    s_.running.erase(std::find(s_.running.begin(), s_.running.end(), &child_));
  }
  Busy(const Busy&) = delete;
  Busy& operator=(const Busy&) = delete;

 private:
  Shared& s_;
  const ChildProcess& child_;
};

void deliver(Shared& s, std::size_t pos, FigureResult r) {
  std::lock_guard<std::mutex> lock(s.mutex);
  s.results[pos] = std::move(r);
  s.done[pos] = true;
  while (s.delivered < s.done.size() && s.done[s.delivered]) {
    s.on_result(s.delivered, s.results[s.delivered]);
    ++s.delivered;
  }
}

std::string how_it_ended(ChildProcess& child) {
  const int status = child.close_and_wait();
  const std::string line = child.last_error_line();
  return "exit status " + std::to_string(status) + (line.empty() ? "" : ": " + line);
}

// Starts a worker and reads its first line; false (and the reason in s.startup_error) if it
// could not start.
bool start(Shared& s, std::unique_ptr<ChildProcess>& child) {
  child = std::make_unique<ChildProcess>(s.argv, ChildOutput::lines);
  std::string hello;
  nlohmann::json j;
  if (child->read_line(hello)) {
    try {
      j = scene::parse_json_text(hello, "a test worker's first line");
    } catch (const scene::SceneError&) {  // j stays null: the worker could not start
    }
  }
  if (!j.is_object() || !j.contains("renderer") || !j["renderer"].is_string()) {
    const std::string why = how_it_ended(*child);
    std::lock_guard<std::mutex> lock(s.mutex);
    s.startup_error = "a test worker could not start (" + why + ")";
    child.reset();
    return false;
  }
  std::lock_guard<std::mutex> lock(s.mutex);
  s.renderer = j["renderer"].get<std::string>();
  s.version = j.value("version", "");
  return true;
}

void serve(Shared& s) {
  std::unique_ptr<ChildProcess> child;
  try {
    while (!s.stop) {
      const std::size_t pos = s.next++;
      if (pos >= s.indices.size()) break;
      if (!child && !start(s, child)) {
        s.stop = true;
        break;
      }
      const std::string request = std::to_string(s.indices[pos]) + "\n";
      std::string answer;
      FigureResult r;
      bool answered = false;
      {
        const Busy busy(s, *child);
        answered = child->write_stdin(request.data(), request.size()) && child->read_line(answer);
      }
      if (s.stop) break;  // stopped: no more results (the worker was asked to stop)
      if (answered) {
        r = from_json_line(answer);
      } else {
        r.verdict = Verdict::error;
        r.message = "the test worker rendering it stopped (" + how_it_ended(*child) + ")";
        child.reset();  // the next figure gets a new worker
      }
      deliver(s, pos, std::move(r));
    }
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.startup_error = e.what();
    s.stop = true;
  }
  if (child) child->close_and_wait();
  std::lock_guard<std::mutex> lock(s.mutex);
  ++s.finished;
  s.finished_cv.notify_all();
}

}  // namespace

PoolRun run_worker_pool(const std::vector<std::string>& worker_argv,
                        const std::vector<std::size_t>& indices, int jobs,
                        const std::function<void(std::size_t, const FigureResult&)>& on_result,
                        InterruptSignals& signals) {
  Shared s(worker_argv, indices, on_result);
  const int workers = std::max(1, std::min(jobs, static_cast<int>(indices.size())));
  std::vector<std::thread> threads;
  for (int i = 0; i < workers; ++i) threads.emplace_back(serve, std::ref(s));
  PoolRun run;
  {
    // The main thread watches for Ctrl-C and SIGTERM: a stop ends every worker's figure.
    std::unique_lock<std::mutex> lock(s.mutex);
    while (s.finished < workers) {
      s.finished_cv.wait_for(lock, std::chrono::milliseconds(50));
      if (run.signal == 0) {
        lock.unlock();
        run.signal = signals.received();
        lock.lock();
        if (run.signal != 0) {
          // Every worker with a figure stops too: its evaluation polls SIGTERM (test_worker.cpp).
          s.stop = true;
          for (const ChildProcess* c : s.running) c->terminate();
        }
      }
    }
  }
  for (std::thread& t : threads) t.join();
  if (run.signal == 0 && s.delivered < indices.size()) throw std::runtime_error(s.startup_error);
  run.results = std::move(s.results);
  run.renderer = s.renderer;
  run.version = s.version;
  return run;
}

}  // namespace rotviz

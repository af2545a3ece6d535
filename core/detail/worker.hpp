#pragma once
// A kept second thread: the parallel bidirectional search's other direction
// (core/detail/search_step.hpp) and the other half of a batch cost fill
// (CostedRoadmap::evaluateAll).
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace strm::core::detail {

/// A kept second thread: starting a thread per search costs tens of microseconds, a hand-over
/// through a condition variable a few. run() hands `job` to the thread, once the job before it
/// has finished; wait() returns when the last job handed over has finished. One job at a time;
/// not copyable.
class Worker {
 public:
  Worker() = default;
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;
  ~Worker() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  void run(std::function<void()> job) {
    if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
    {
      // A job handed over while one runs would otherwise be dropped: the loop clears busy_
      // after the running job and sleeps.
      std::unique_lock lock(mutex_);
      done_.wait(lock, [&] { return !busy_; });
      job_ = std::move(job);
      busy_ = true;
    }
    wake_.notify_all();
  }
  void wait() {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return !busy_; });
  }

 private:
  void loop() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return quit_ || (busy_ && job_); });
      if (quit_) return;
      std::function<void()> job = std::move(job_);
      job_ = nullptr;
      lock.unlock();
      job();
      lock.lock();
      busy_ = false;
      done_.notify_all();
    }
  }
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::function<void()> job_;
  bool busy_ = false, quit_ = false;
  std::thread thread_;
};

}  // namespace strm::core::detail

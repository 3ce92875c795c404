#pragma once
// One thread that runs jobs in the order they were posted: the console's
// callbacks into the app (Stop on a worker of its own, goals and Start on
// another) and its slower replies run here, never on the thread that reads
// requests, so a callback that blocks (a robot round trip, a planner run)
// holds up no other request.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace cp::ui {

class SerialWorker {
 public:
  SerialWorker();
  /// Runs the jobs still queued, then joins.
  ~SerialWorker();
  SerialWorker(const SerialWorker&) = delete;
  SerialWorker& operator=(const SerialWorker&) = delete;

  /// Queues `job`; false after shutdown() (the job is dropped).
  bool post(std::function<void()> job);
  /// Takes no more jobs, runs the queued ones and joins; idempotent.
  void shutdown();

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> jobs_;
  bool closed_ = false;
  std::thread thread_;
};

}  // namespace cp::ui

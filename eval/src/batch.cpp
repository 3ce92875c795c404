#include "eval/batch.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace cp::eval {

void streamBatch(std::uint64_t count, const std::function<TrialSpec(std::uint64_t)>& spec_of,
                 const std::vector<sim::ObjectSpec>& objects, const TrialConfig& cfg, int jobs,
                 const ResultSink& sink, const ProgressFn& progress) {
  const int n = static_cast<int>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(std::max(jobs, 1), count)));
  const std::uint64_t window = static_cast<std::uint64_t>(n) * kTrialsInFlightPerJob;
  std::mutex mutex;
  std::condition_variable room;           // signalled when a result went to the sink, or on an error
  std::uint64_t next = 0;                 // the next trial to start
  std::uint64_t delivered = 0;            // trials handed to the sink
  std::map<std::uint64_t, TrialResult> ready;  // finished, waiting for an earlier trial
  std::exception_ptr error;
  const auto fail = [&] {
    if (!error) error = std::current_exception();
    room.notify_all();
  };
  auto worker = [&] {
    for (;;) {
      std::uint64_t i = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        // A slow trial holds the sink back; the others may run at most
        // `window` trials ahead of it.
        room.wait(lock, [&] { return error || next >= count || next < delivered + window; });
        if (error || next >= count) return;
        i = next++;
      }
      TrialResult result;
      try {
        const TrialSpec spec = spec_of(i);
        result = runTrial(spec, sim::findObject(objects, spec.object), cfg);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        fail();
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ready.emplace(i, std::move(result));
      for (auto it = ready.find(delivered); !error && it != ready.end(); it = ready.find(delivered)) {
        try {
          sink(it->second);
        } catch (...) {
          fail();
          return;
        }
        ready.erase(it);
        ++delivered;
        if (progress) progress(static_cast<std::size_t>(delivered), static_cast<std::size_t>(count));
      }
      room.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < n; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void streamBatch(const TrialPlan& plan, const std::vector<sim::ObjectSpec>& objects, const TrialConfig& cfg,
                 int jobs, const ResultSink& sink, const ProgressFn& progress) {
  streamBatch(
      plan.size(), [&plan](std::uint64_t i) { return plan.at(i); }, objects, cfg, jobs, sink, progress);
}

std::vector<TrialResult> runBatch(const std::vector<TrialSpec>& specs, const std::vector<sim::ObjectSpec>& objects,
                                  const TrialConfig& cfg, int jobs, const ProgressFn& progress) {
  // Resolve object names up front so a bad name fails before any work.
  for (const TrialSpec& s : specs) sim::findObject(objects, s.object);
  std::vector<TrialResult> results;
  results.reserve(specs.size());
  streamBatch(
      specs.size(), [&specs](std::uint64_t i) { return specs[static_cast<std::size_t>(i)]; }, objects, cfg, jobs,
      [&results](const TrialResult& r) { results.push_back(r); }, progress);
  return results;
}

ProgressFn stderrProgressBar() {
  // On a terminal: one bar redrawn in place, at most 10 times a second (and
  // at the end): short trials finish ~700 a second. Into a file or a pipe
  // (a log, Slurm's output) a "\r" redraw piles every update onto one line,
  // so there it writes one line per 10 % done instead.
  const bool terminal = isatty(fileno(stderr)) != 0;
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  auto last_tenth = std::make_shared<int>(-1);
  return [terminal, last, last_tenth](std::size_t done, std::size_t total) {
    const double fraction = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
    if (!terminal) {
      const int tenth = static_cast<int>(std::floor(fraction * 10.0 + 1e-9));
      if (tenth <= *last_tenth) return;
      *last_tenth = tenth;
      std::fprintf(stderr, "eval: %zu/%zu trials (%d %%)\n", done, total, tenth * 10);
      std::fflush(stderr);
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (done != total && done != 1 && now - *last < std::chrono::milliseconds(100)) return;
    *last = now;
    const int width = 40;
    const int filled = static_cast<int>(width * fraction);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu trials", bar.c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

}  // namespace cp::eval

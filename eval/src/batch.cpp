#include "eval/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

namespace cp::eval {

std::vector<TrialResult> runBatch(const std::vector<TrialSpec>& specs, const std::vector<sim::ObjectSpec>& objects,
                                  const TrialConfig& cfg, int jobs, const ProgressFn& progress) {
  std::vector<TrialResult> results(specs.size());
  // Resolve object names up front so a bad name fails before any work.
  std::vector<const sim::ObjectSpec*> object_of(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) object_of[i] = &sim::findObject(objects, specs[i].object);

  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= specs.size()) return;
      try {
        results[i] = runTrial(specs[i], *object_of[i], cfg);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = specs.size();
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(done, specs.size());
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(specs.size())));
  std::vector<std::thread> pool;
  for (int j = 1; j < n; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

ProgressFn stderrProgressBar() {
  return [](std::size_t done, std::size_t total) {
    const int width = 40;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu trials", bar.c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

}  // namespace cp::eval

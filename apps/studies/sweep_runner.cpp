#include "studies/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "capkit/capacity/checks.hpp"

namespace capkit::studies {

void run_sweep(const Sweep& sweep, const std::vector<const Posture*>& postures, const SweepRunOptions& options,
               const std::function<void(std::size_t, const SweepRow&, const std::string&)>& emit) {
  if (options.threads < 1)
    checks::fail("run_sweep", "options.threads", "is " + std::to_string(options.threads) + ", expected >= 1");
  if (options.chain < 1) checks::fail("run_sweep", "options.chain", "is 0, expected >= 1");
  if (options.first > postures.size())
    checks::fail("run_sweep", "options.first", "is " + std::to_string(options.first) + ", beyond the " +
                                                  std::to_string(postures.size()) + " postures");
  const std::size_t count = postures.size();
  const std::size_t chain = options.chain;
  const auto threads = static_cast<std::size_t>(options.threads);
  const std::size_t window = std::max(options.window > 0 ? options.window : 64 * threads, 2 * threads * chain);
  const std::size_t chains = (count + chain - 1) / chain;
  struct Done {
    SweepRow row;
    std::string line;
  };
  std::vector<std::optional<Done>> slots(window);  // row k waits in slots[k % window]
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next = options.first / chain, emitted = options.first;  // next: the next chain
  bool stop = false;
  std::exception_ptr failure;

  // The first exception of a worker or of the writer is kept and stops everyone.
  const auto record_failure = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    if (!failure) failure = std::current_exception();
    stop = true;
    changed.notify_all();
  };
  const auto work = [&] {
    try {
      musculoskeletal::Workspace workspace(sweep.evaluator());
      musculoskeletal::HumanWarmStarts warm;
      while (true) {
        std::size_t c = 0;
        {
          std::unique_lock<std::mutex> lock(mutex);
          if (stop || next >= chains) return;
          c = next++;
        }
        warm.clear();  // each chain starts cold
        for (std::size_t k = c * chain; k < std::min(count, (c + 1) * chain); ++k) {
          SweepRow row = sweep.row(workspace, *postures[k], chain > 1 ? &warm : nullptr);
          if (k < options.first) continue;  // written before: only its warm start was needed
          std::string line = sweep.csv_row(row);
          std::unique_lock<std::mutex> lock(mutex);
          changed.wait(lock, [&] { return stop || k < emitted + window; });
          if (stop) return;
          slots[k % window] = Done{std::move(row), std::move(line)};
          lock.unlock();
          changed.notify_all();
        }
      }
    } catch (...) {
      record_failure();
    }
  };
  std::vector<std::thread> workers;
  for (int t = 0; t < options.threads; ++t) workers.emplace_back(work);
  try {
    while (true) {
      std::optional<Done> done;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return stop || emitted >= count || slots[emitted % window].has_value(); });
        if (stop || emitted >= count) break;
        done = std::move(slots[emitted % window]);
        slots[emitted % window].reset();
      }
      emit(emitted, done->row, done->line);
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++emitted;
      }
      changed.notify_all();
    }
  } catch (...) {
    record_failure();
  }
  for (std::thread& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace capkit::studies

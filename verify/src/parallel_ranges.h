#pragma once
// Internal to verify/: runs work(begin, end, worker) over [0, n) in chunks taken in turn by
// `threads` workers (0: std::thread::hardware_concurrency()). Worker w = 0 .. workers(...) - 1 is
// one thread, so per-worker scratch and counters need no locks; which chunk a worker gets varies
// from run to run, so callers combine per-worker results in ways that do not depend on it (sums,
// union-find). The first exception thrown by any chunk is rethrown after every worker stopped.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tptd::verify::detail {

// The number of workers for_each_range uses for n items.
inline unsigned workers(std::size_t n, unsigned threads, std::size_t chunk) {
  const unsigned t = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t chunks = (n + chunk - 1) / chunk;
  return unsigned(std::max<std::size_t>(1, std::min<std::size_t>(t, chunks)));
}

template <class Work>
void for_each_range(std::size_t n, unsigned threads, std::size_t chunk, Work&& work) {
  const unsigned w = workers(n, threads, chunk);
  if (w == 1) {
    for (std::size_t b = 0; b < n; b += chunk) work(b, std::min(n, b + chunk), 0u);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto run = [&](unsigned worker) {
    try {
      for (std::size_t b; !failed.load(std::memory_order_relaxed) &&
                          (b = next.fetch_add(chunk, std::memory_order_relaxed)) < n;)
        work(b, std::min(n, b + chunk), worker);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(w - 1);
  try {
    for (unsigned k = 1; k < w; ++k) pool.emplace_back(run, k);
  } catch (...) {  // no thread: the ones started stop, then the error goes up
    failed = true;
    for (std::thread& t : pool) t.join();
    throw;
  }
  run(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace tptd::verify::detail

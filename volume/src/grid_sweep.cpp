#include "grid_sweep.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tptd::volume {

void sweep_chunks(const Volume& volume, LayerRange range,
                  const std::function<ChunkSweep()>& make_sweep, ChunkMerger& merger,
                  Parallel parallel, VolumeStats& s) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::size_t layers = range.end - range.begin;
  if (layers == 0) return;
  unsigned threads =
      parallel.threads ? parallel.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, layers));
  // Chunks of layers, taken in order; the result does not depend on the split.
  const std::size_t chunks = threads == 1 ? 1 : std::min<std::size_t>(layers, threads * 4);
  std::vector<ChunkMesh> meshes(chunks);
  // The first chunk becomes the output (ChunkMerger::add): reserved for the whole sweep.
  if (chunks > 1) meshes[0].reserve_layers = layers;
  std::vector<char> finished(chunks, 0);
  std::atomic<std::size_t> next{0};
  std::atomic<std::uint64_t> cells_done{0};
  std::atomic<std::uint64_t> layers_done{0}, points_done{0}, elements_done{0};
  unsigned running = threads;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable cv;
  auto work = [&] {
    try {
      ChunkSweep sweep = make_sweep();
      for (std::size_t c; (c = next.fetch_add(1)) < chunks;) {
        const LayerRange chunk{range.begin + layers * c / chunks,
                               range.begin + layers * (c + 1) / chunks};
        // Capacity from the sizes per layer of the chunks finished so far (capacity only: the
        // output does not depend on it).
        reserve_from_rate(meshes[c], merger.tets(), chunk.end - chunk.begin, layers_done.load(),
                          points_done.load(), elements_done.load());
        sweep(chunk, meshes[c], cells_done);
        points_done += meshes[c].points.size();
        elements_done += meshes[c].tets.size() + meshes[c].tris.size();
        layers_done += chunk.end - chunk.begin;
        std::lock_guard<std::mutex> lock(mutex);
        finished[c] = 1;
        cv.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      next = chunks;
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    cv.notify_all();
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);

  const std::uint64_t cells = std::uint64_t(volume.dims[0] - 1) * (volume.dims[1] - 1) * layers;
  s.cells += cells;
  s.threads = std::max(s.threads, threads);  // over the slabs of a streamed run: the most used
  merger.begin_sweep(chunks);
  const double total = double(cells);
  auto t1 = t0;
  bool extract_done = false;
  std::size_t merged = 0;
  try {
    std::unique_lock<std::mutex> lock(mutex);
    while (merged < chunks) {
      if (error) break;
      if (!extract_done && running == 0) {
        extract_done = true;
        t1 = Clock::now();
      }
      if (finished[merged] && chunks > 1) {
        lock.unlock();
        merger.add(merged, meshes[merged], s);
        meshes[merged] = ChunkMesh{};  // its memory back now (merged: no longer needed)
        ++merged;
        lock.lock();
        continue;
      }
      if (running == 0 && chunks == 1) break;
      cv.wait_for(lock, std::chrono::milliseconds(100));
      if (parallel.progress && *parallel.progress && running > 0) {
        lock.unlock();
        (*parallel.progress)(double(cells_done.load()) / total);
        lock.lock();
      }
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = std::current_exception();
    next = chunks;
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (!extract_done) t1 = Clock::now();
  if (chunks == 1) merger.add(0, meshes[0], s);  // (moved when nothing is below it)
  const auto t2 = Clock::now();
  s.seconds_extract += std::chrono::duration<double>(t1 - t0).count();
  s.seconds_merge += std::chrono::duration<double>(t2 - t1).count();
}

}  // namespace tptd::volume

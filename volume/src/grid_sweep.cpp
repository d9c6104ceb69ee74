#include "grid_sweep.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace tptd::volume {

std::size_t chunk_count(unsigned threads, std::size_t layers) {
  if (threads <= 1 || layers <= 1) return 1;
  // threads * 16 chunks of at least 6 layers, and never fewer than threads * 4 chunks. Small
  // chunks keep the finished, unmerged chunk meshes small (peak memory over the output on
  // ch2better at 2 threads: 8 chunks 0.65 GB, 32 chunks 0.3 GB, 64 chunks 0.2 GB) and the serial
  // tail short (the last chunk's sweep and merge), but each chunk finds its bottom plane's
  // vertices again (on ch2, 60 chunks of 3 layers cost ~0.15 s more CPU than 30 of 6).
  const std::size_t many = std::min<std::size_t>(threads * 16, layers / 6);
  return std::min<std::size_t>(layers, std::max<std::size_t>(threads * 4, many));
}

namespace {

using Clock = std::chrono::steady_clock;

// The shared state of one parallel sweep. Workers take chunks in order; the worker that finishes
// a chunk merges every finished chunk in front of the merge (in order), unless another worker is
// merging: no thread but the workers is busy, and a merged chunk's arrays go back to a pool for
// the next chunk (their pages are already touched, so they cost no page faults the second time).
class ChunkPipeline {
 public:
  ChunkPipeline(LayerRange range, std::size_t chunks, ChunkMerger& merger, VolumeStats& stats)
      : range_(range),
        layers_(range.end - range.begin),
        chunks_(chunks),
        merger_(merger),
        stats_(stats),
        meshes_(chunks),
        finished_(chunks, 0) {
    // The first chunk becomes the output (ChunkMerger::add): reserved for the whole sweep.
    if (chunks > 1) meshes_[0].reserve_layers = layers_;
  }

  // One worker's loop; catches everything (the first error is kept for the caller).
  void work(const std::function<ChunkSweep()>& make_sweep) {
    try {
      ChunkSweep sweep = make_sweep();
      for (std::size_t c; (c = next_.fetch_add(1)) < chunks_;) {
        const LayerRange chunk{range_.begin + layers_ * c / chunks_,
                               range_.begin + layers_ * (c + 1) / chunks_};
        MeshSizes densest;
        ChunkMesh& mesh = take_mesh(c, densest);
        // Capacity at the densest chunk's sizes per layer so far (capacity only: the output
        // does not depend on it).
        reserve_ahead(mesh, densest, chunk.end - chunk.begin);
        sweep(chunk, mesh, cells_done_);
        finish(c, chunk.end - chunk.begin);
      }
    } catch (...) {
      fail(std::current_exception());
    }
    std::vector<ChunkMesh> spare;  // no chunk is left to take: the pool's meshes are freed
    std::lock_guard<std::mutex> lock(mutex_);
    spare.swap(pool_);
    --running_;
    cv_.notify_all();
  }

  // Waits for the workers, reporting progress from this thread.
  void wait(const Parallel& parallel, double total_cells) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (running_ > 0) {
      cv_.wait_for(lock, std::chrono::milliseconds(100));
      if (parallel.progress && *parallel.progress && running_ > 0) {
        lock.unlock();
        (*parallel.progress)(double(cells_done_.load()) / total_cells);
        lock.lock();
      }
    }
  }

  void start(unsigned threads) { running_ = threads_ = threads; }
  std::exception_ptr error() const { return error_; }
  std::size_t merged() const { return merged_; }
  Clock::time_point last_sweep_end() const { return last_sweep_end_; }

 private:
  ChunkMesh& take_mesh(std::size_t c, MeshSizes& densest) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (c > 0 && !pool_.empty()) {
      meshes_[c] = std::move(pool_.back());
      pool_.pop_back();
    }
    densest = densest_;
    return meshes_[c];
  }

  // Chunk c (of `layers` layers) is swept: merges it and the finished chunks after it, unless
  // another worker is merging (that one takes them: it looks at finished_ again before it stops).
  void finish(std::size_t c, std::size_t layers) {
    const MeshSizes s = sizes_of(meshes_[c]);
    const double n = double(layers);
    std::unique_lock<std::mutex> lock(mutex_);
    densest_ = max_of(densest_, {s.points / n, s.tets / n, s.tris / n});
    finished_[c] = 1;
    last_sweep_end_ = Clock::now();
    if (merging_) return;
    merging_ = true;
    while (merged_ < chunks_ && finished_[merged_] && !error_) {
      const std::size_t m = merged_;
      lock.unlock();
      merger_.add(m, meshes_[m], stats_);  // on a throw, merging_ stays set: no one merges again
      ChunkMesh done = std::move(meshes_[m]);  // emptied by add (capacity kept when copied)
      meshes_[m] = ChunkMesh{};
      // Kept for another chunk if one is left to sweep, else freed now (outside the lock).
      const bool keep = next_.load() < chunks_;
      if (!keep) done = ChunkMesh{};
      lock.lock();
      if (keep && pool_.size() < threads_) pool_.push_back(std::move(done));
      ++merged_;
    }
    merging_ = false;
  }

  void fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = e;
    next_ = chunks_;
  }

  LayerRange range_;
  std::size_t layers_, chunks_;
  ChunkMerger& merger_;
  VolumeStats& stats_;  // written by the merging worker only
  std::atomic<std::size_t> next_{0};
  std::atomic<std::uint64_t> cells_done_{0};
  std::mutex mutex_;  // guards everything below
  std::condition_variable cv_;
  std::vector<ChunkMesh> meshes_;
  std::vector<char> finished_;
  std::vector<ChunkMesh> pool_;  // merged chunks' emptied meshes, for reuse (at most threads_)
  MeshSizes densest_;            // the largest sizes per layer of a finished chunk
  unsigned threads_ = 0;
  std::size_t merged_ = 0;  // chunks [0, merged_) are in the output
  bool merging_ = false;
  unsigned running_ = 0;
  std::exception_ptr error_;
  Clock::time_point last_sweep_end_;
};

}  // namespace

void sweep_chunks(const Volume& volume, LayerRange range,
                  const std::function<ChunkSweep()>& make_sweep, ChunkMerger& merger,
                  Parallel parallel, VolumeStats& s) {
  const auto t0 = Clock::now();
  const std::size_t layers = range.end - range.begin;
  if (layers == 0) return;
  unsigned threads =
      parallel.threads ? parallel.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, layers));
  // Chunks of layers, taken in order; the result does not depend on the split.
  const std::size_t chunks = std::min(
      layers,
      std::max<std::size_t>(parallel.chunks ? parallel.chunks : chunk_count(threads, layers), 1));
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, chunks));
  const std::uint64_t cells = std::uint64_t(volume.dims[0] - 1) * (volume.dims[1] - 1) * layers;
  s.cells += cells;
  s.threads = std::max(s.threads, threads);  // over the slabs of a streamed run: the most used
  merger.begin_sweep(layers, chunks);

  ChunkPipeline pipeline(range, chunks, merger, s);
  pipeline.start(threads);
  std::vector<std::thread> pool;
  try {
    for (unsigned t = 0; t < threads; ++t)
      pool.emplace_back([&pipeline, &make_sweep] { pipeline.work(make_sweep); });
  } catch (...) {  // no thread: the ones started finish their chunks, then the error is reported
    for (auto& t : pool) t.join();
    throw;
  }
  pipeline.wait(parallel, double(cells));
  for (auto& t : pool) t.join();
  if (pipeline.error()) std::rethrow_exception(pipeline.error());
  const auto t2 = Clock::now();
  // Extract: until the last chunk is swept (the merges of the chunks before it ran alongside);
  // merge: the rest, the merges that had to wait for the last sweep.
  const auto t1 = std::min(std::max(pipeline.last_sweep_end(), t0), t2);
  s.seconds_extract += std::chrono::duration<double>(t1 - t0).count();
  s.seconds_merge += std::chrono::duration<double>(t2 - t1).count();
}

}  // namespace tptd::volume

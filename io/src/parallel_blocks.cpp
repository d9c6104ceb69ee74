#include "parallel_blocks.h"

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace tptd::io::detail {

void encode_in_blocks(std::uint64_t count, std::uint64_t block_items, unsigned threads,
                      const EncodeItems& encode, const BlockSink& sink) {
  encode_in_windows(count, block_items, threads, encode,
                    [&](const std::vector<std::string>& blocks, std::size_t n) {
                      for (std::size_t i = 0; i < n; ++i) sink(blocks[i]);
                    });
}

void encode_in_windows(std::uint64_t count, std::uint64_t block_items, unsigned threads,
                       const EncodeItems& encode, const WindowSink& sink) {
  if (count == 0) return;
  const std::uint64_t blocks = (count + block_items - 1) / block_items;
  if (threads <= 1 || blocks == 1) {
    std::vector<std::string> out(1);
    for (std::uint64_t b = 0; b < blocks; ++b) {
      out[0].clear();
      encode(b * block_items, std::min(count, (b + 1) * block_items), out[0]);
      sink(out, 1);
    }
    return;
  }
  // A window of a few blocks per thread at a time: bounded memory, few thread starts.
  const std::uint64_t window = std::uint64_t(threads) * 4;
  std::vector<std::string> encoded(window);
  std::vector<std::exception_ptr> errors(threads);
  for (std::uint64_t first = 0; first < blocks; first += window) {
    const std::uint64_t n = std::min(window, blocks - first);
    auto work = [&](unsigned t) {
      try {
        for (std::uint64_t i = t; i < n; i += threads) {
          const std::uint64_t b = first + i;
          encoded[i].clear();
          encode(b * block_items, std::min(count, (b + 1) * block_items), encoded[i]);
        }
      } catch (...) {
        errors[t] = std::current_exception();
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads && t < n; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& th : pool) th.join();
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
    sink(encoded, static_cast<std::size_t>(n));
  }
}

}  // namespace tptd::io::detail

#pragma once
// Internal: encoding a long sequence in fixed blocks on several threads, handing the encoded
// blocks on in order. Blocks are fixed by the item count, never by the thread count, so the
// output is the same for any number of threads.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tptd::io::detail {

// encode(first, last, out): append the encoding of items [first, last) to out (out starts empty;
// called concurrently for different blocks, so it must only read shared data).
using EncodeItems = std::function<void(std::uint64_t first, std::uint64_t last, std::string& out)>;
// sink(block): consumes one encoded block; called on the calling thread, in block order.
using BlockSink = std::function<void(const std::string& block)>;
// sink(blocks, n): consumes the encoded blocks blocks[0, n), the next in block order; called on
// the calling thread.
using WindowSink = std::function<void(const std::vector<std::string>& blocks, std::size_t n)>;

// Items [0, count) in blocks of `block_items`; at most `threads` blocks are encoded at once per
// thread window (threads 0 or 1: everything on the calling thread). Exceptions from `encode` are
// rethrown on the calling thread.
void encode_in_blocks(std::uint64_t count, std::uint64_t block_items, unsigned threads,
                      const EncodeItems& encode, const BlockSink& sink);
// The same, handing on a window of blocks at a time (a few per thread; one with one thread), so
// the sink can write a window on several threads.
void encode_in_windows(std::uint64_t count, std::uint64_t block_items, unsigned threads,
                       const EncodeItems& encode, const WindowSink& sink);

}  // namespace tptd::io::detail

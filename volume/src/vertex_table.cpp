#include "vertex_table.h"

#include <algorithm>

namespace tptd::volume {

void VertexTable::take(std::uint8_t flags, KeyedIds& out) {
  out.clear();
  for (const Entry& e : entries_)
    if (e.key.hi != ~0ull && (e.flags & flags)) out.push_back({e.key, e.id});
  std::fill(entries_.begin(), entries_.end(), Entry{});
  size_ = 0;
}

void VertexTable::reset(std::size_t capacity) {
  entries_.assign(capacity, Entry{});
  mask_ = capacity - 1;
  size_ = 0;
}

void VertexTable::grow() {
  std::vector<Entry> old = std::move(entries_);
  reset(old.size() * 2);
  for (const Entry& e : old) {
    if (e.key.hi == ~0ull) continue;
    bool found;
    entries_[find(e.key, found)] = e;
    ++size_;
  }
}

}  // namespace tptd::volume

#include "vertex_table.h"

namespace tptd::volume {

void VertexTable::take(std::uint8_t flags, KeyedIds& out) {
  out.clear();
  for (const std::uint32_t slot : used_) {
    Entry& e = entries_[slot];
    if (e.flags & flags) out.push_back({e.key, e.id});
    e = Entry{};
  }
  used_.clear();
}

void VertexTable::clear() {
  for (const std::uint32_t slot : used_) entries_[slot] = Entry{};
  used_.clear();
}

void VertexTable::reset(std::size_t capacity) {
  entries_.assign(capacity, Entry{});
  mask_ = capacity - 1;
  used_.clear();
}

void VertexTable::grow() {
  std::vector<Entry> old = std::move(entries_);
  std::vector<std::uint32_t> order = std::move(used_);
  reset(old.size() * 2);
  for (const std::uint32_t slot : order) {
    const Entry& e = old[slot];
    bool found;
    const std::size_t to = find(e.key, found);
    entries_[to] = e;
    used_.push_back(static_cast<std::uint32_t>(to));
  }
}

}  // namespace tptd::volume

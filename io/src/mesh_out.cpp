#include "mesh_out.h"

#include <thread>

#include "region_file.h"
#include "spool_file.h"

namespace tptd::io::detail {

unsigned thread_count(const WriteOptions& o) {
  if (o.threads != 0) return o.threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

Out::Out(const std::string& path, const WriteOptions& options) {
  file_.emplace(path, thread_count(options), options.fsync);
}

void write_blocks(Out& out, std::uint64_t count, const WriteOptions& o, const EncodeItems& encode) {
  encode_in_windows(
      count, kBlockItems, thread_count(o), encode,
      [&](const std::vector<std::string>& blocks, std::size_t n) { out.blocks(blocks, n); });
}

void Out::blocks(const std::vector<std::string>& blocks, std::size_t n) {
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < n; ++i) total += blocks[i].size();
  if (!file_ || total <= kSize - used_) {
    for (std::size_t i = 0; i < n; ++i) bytes(blocks[i]);
    return;
  }
  flush();
  file_->write_all(blocks.data(), n);
  pos_ += total;
}

void Out::write_out(const char* data, std::size_t size) {
  if (file_)
    file_->write(data, size);
  else
    region_->write_at(pos_, data, size);
  pos_ += size;
}

void Out::spool(SpoolFile& file) {
  flush();
  if (file_)
    file.copy_into(*file_);
  else
    region_->copy_in(file, pos_);
  pos_ += file.size();
}

void Out::flush_and_move_to(std::uint64_t offset) {
  flush();
  pos_ = offset;
}

}  // namespace tptd::io::detail

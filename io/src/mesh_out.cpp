#include "mesh_out.h"

#include <thread>

#include "spool_file.h"

namespace tptd::io::detail {

unsigned thread_count(const WriteOptions& o) {
  if (o.threads != 0) return o.threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

void write_blocks(Out& out, std::uint64_t count, const WriteOptions& o, const EncodeItems& encode) {
  encode_in_blocks(count, kBlockItems, thread_count(o), encode,
                   [&](const std::string& block) { out.bytes(block); });
}

void Out::spool(SpoolFile& file) {
  flush();
  file.copy_into(file_);
}

}  // namespace tptd::io::detail

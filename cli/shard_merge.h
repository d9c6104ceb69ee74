#pragma once
// What tptd prove --merge and tptd fuzz --merge check of the shards they add up.
#include <string>
#include <vector>

#include "tptd/cell.h"
#include "tptd/text/json_reader.h"

namespace tptd::cli {

// That the runs, shard index[k] of count[k] each (names[k] where they came from), are exactly the
// shards that make up shard `shard` of `shards` (0 of 1: the whole campaign): every count the
// same multiple N of `shards`, and each index i + r * shards (r = 0..N/shards-1) exactly once.
// The options of the runs are compared by the caller. Throws std::runtime_error (one line).
void check_shard_set(const std::vector<int>& index, const std::vector<int>& count,
                     const std::vector<std::string>& names, int shard = 0, int shards = 1);

// The whole text of each file; throws std::runtime_error ("PATH: cannot read") when one cannot
// be read.
std::vector<std::string> read_shard_files(const std::vector<std::string>& paths);

// The 8 corner values of a cell as a shard's JSON lists them; throws std::runtime_error for
// another count.
Cell cell_from_json(const text::JsonValue& values);

}  // namespace tptd::cli

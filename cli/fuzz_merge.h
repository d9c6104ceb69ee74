#pragma once
// tptd fuzz --merge and the mpirun run: shards' --json outputs read back and added up
// (fuzz::merge_shards) into what the unsharded run reports.
#include <string>
#include <vector>

#include "tptd/fuzz/run.h"

namespace tptd::cli {

// @param[in] json  the text `tptd fuzz --json` printed (with or without --no-timing: times then 0)
// @return  the run; throws std::runtime_error (one line) on text that is not such an output
fuzz::RunSummary read_fuzz_json(const std::string& json);

// @param[in]  shards  shards of one campaign (same options and seed) that make up shard `shard`
//                     of `of` (check_shard_set, shard_merge.h; 0 of 1: all n shards)
// @param[in]  names   where each came from (for the error messages)
// @param[out] listing_exact  fuzz::merge_shards's
// @return  the run of shard `shard`/`of`, times apart; throws std::runtime_error (one line)
//          when the shards are not exactly that
fuzz::RunSummary merge_fuzz_shards(const std::vector<fuzz::RunSummary>& shards,
                                   const std::vector<std::string>& names, bool* listing_exact,
                                   int shard = 0, int of = 1);

}  // namespace tptd::cli

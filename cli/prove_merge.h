#pragma once
// tptd prove --merge and the mpirun run: shards' --json outputs read back and added up
// (cases::merge_shards) into what the unsharded run reports.
#include <string>
#include <vector>

#include "prove_report.h"
#include "tptd/cases/prove.h"

namespace tptd::cli {

// One run's --json output read back: what the reports need (the options, every count, the
// failures without their certificate rows) and each failure's lines.
struct ProveShard {
  cases::ProveResult result;
  FailureLines lines;
};

// @param[in] json  the text `tptd prove --json` printed
// @return  the run; throws std::runtime_error (one line) on text that is not such an output
ProveShard read_prove_json(const std::string& json);

// @param[in] shards  shards of one campaign (same options and seed) that make up shard
//                    `shard` of `of` (check_shard_set, shard_merge.h; 0 of 1: all n shards)
// @param[in] names   where each came from (for the error messages)
// @return  the run of shard `shard`/`of`, times apart; throws std::runtime_error (one line)
//          when the shards are not exactly that
ProveShard merge_prove_shards(const std::vector<ProveShard>& shards,
                              const std::vector<std::string>& names, int shard = 0, int of = 1);

}  // namespace tptd::cli

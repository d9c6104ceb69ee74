#include "prove_merge.h"

#include <map>
#include <stdexcept>
#include <utility>

#include "shard_merge.h"
#include "tptd/text/json_reader.h"

namespace tptd::cli {
namespace {

using text::JsonValue;

long count(const JsonValue& v, const char* key) {
  return long(v.at(key).as_int());
}

void read_stats(const JsonValue& v, cases::SchemeStats& st) {
  st.cells = count(v, "cells");
  st.intervals = count(v, "intervals");
  st.failed_cells = count(v, "failures");
  st.failing_intervals = count(v, "failing_intervals");
  st.undecided_cells = count(v, "undecided");
  st.undecided_intervals = count(v, "undecided_intervals");
  st.invalid_cells = count(v, "invalid");
  st.degenerate_cells = count(v, "degenerate");
  st.seconds = v.at("seconds").as_double();
}

ProveShard read(const JsonValue& j) {
  ProveShard sh;
  cases::ProveResult& r = sh.result;
  cases::ProveOptions& o = r.options;
  o.random = count(j, "random");
  o.seed = std::uint64_t(j.at("seed").as_int());
  o.shard = int(count(j, "shard"));
  o.shards = int(count(j, "shards"));
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    throw std::runtime_error("shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards));
  o.catalogue = j.at("catalogue").as_bool();
  o.known_gaps = j.at("known_gaps").as_bool();
  o.random_blocks = count(j, "random_blocks");
  o.std_single = j.at("std").as_bool();
  o.ctd = j.at("ctd").as_bool();
  o.shrink = j.at("shrink").as_bool();
  o.max_shrunk = int(count(j, "max_shrunk"));
  o.must_pass.clear();
  for (const auto& n : j.at("require").items()) o.must_pass.push_back(n.as_string());
  r.items = count(j, "cells");
  r.seconds = j.at("seconds").as_double();
  const auto& sch = cases::prove_schemes();
  const auto& schemes = j.at("schemes").items();
  if (schemes.size() != sch.size() + 3) throw std::runtime_error("unexpected \"schemes\"");
  r.schemes.resize(sch.size());
  for (size_t s = 0; s < sch.size(); ++s) {
    if (schemes[s].at("scheme").as_string() != sch[s].name)
      throw std::runtime_error("unexpected scheme " + schemes[s].at("scheme").as_string());
    read_stats(schemes[s], r.schemes[s]);
  }
  read_stats(schemes[sch.size()], r.std_stats);
  r.std_face_checks = count(schemes[sch.size()], "face_checks");
  r.std_faces_ambiguous = count(schemes[sch.size()], "faces_ambiguous");
  read_stats(schemes[sch.size() + 1], r.ctd_stats);
  read_stats(schemes[sch.size() + 2], r.ctd_block_stats);
  const auto& sc = j.at("std_configurations");
  for (size_t k = 0; k < sc.keys().size(); ++k)
    r.std_configurations[sc.keys()[k]] = {count(sc.values()[k], "sampled"),
                                          count(sc.values()[k], "failing")};
  const auto& conf = j.at("configurations");
  for (size_t k = 0; k < conf.keys().size(); ++k) {
    cases::ConfigStats& cs = r.configurations[conf.keys()[k]];
    cs.intervals = count(conf.values()[k], "intervals");
    const auto& failing = conf.values()[k].at("failing");
    for (const auto& s : sch) cs.failing.push_back(count(failing, s.name));
  }
  r.ctd_random_block_fixes = count(j, "random_block_fixes");
  r.ctd_random_blocks_skipped = count(j, "random_blocks_skipped");
  for (const auto& f : j.at("failures").items()) {
    cases::ProveFailure pf;
    pf.item = count(f, "item");
    pf.shrinkable = f.at("shrinkable").as_bool();
    pf.source = f.at("source").as_string();
    pf.scheme = f.at("scheme").as_string();
    pf.variant = f.at("variant").as_string();
    pf.known_gap = f.at("known_gap").as_bool();
    pf.cell = cell_from_json(f.at("values"));
    pf.shrunk = cell_from_json(f.at("shrunk"));
    std::vector<std::string> lines;
    for (const auto& l : f.at("intervals").items()) lines.push_back(l.as_string());
    r.failures.push_back(std::move(pf));
    sh.lines.push_back(std::move(lines));
  }
  r.mc_disagreements = count(j, "mc_disagreements");
  for (const auto& c : j.at("mc_disagreement_cells").items())
    r.mc_disagreement_cells.push_back(
        {c.at("source").as_string(), cell_from_json(c.at("values")), count(c, "item")});
  if (j.at("exit_status").as_int() != r.exit_status())
    throw std::runtime_error("\"exit_status\" does not match the counts");
  return sh;
}

}  // namespace

ProveShard read_prove_json(const std::string& json) {
  try {
    return read(text::parse_json(json));
  } catch (const text::JsonError& e) {
    throw std::runtime_error(std::string("not a tptd prove --json output: ") + e.what());
  }
}

ProveShard merge_prove_shards(const std::vector<ProveShard>& shards,
                              const std::vector<std::string>& names, int shard, int of) {
  std::vector<int> index, count;
  for (const auto& s : shards) {
    index.push_back(s.result.options.shard);
    count.push_back(s.result.options.shards);
  }
  check_shard_set(index, count, names, shard, of);
  std::vector<cases::ProveResult> results;
  // A failure's lines by (item, its rank among that item's failures): the merged list keeps the
  // failures of one item together and in order.
  std::map<std::pair<long, int>, const std::vector<std::string>*> lines;
  for (size_t k = 0; k < shards.size(); ++k) {
    if (!cases::same_campaign(shards[k].result.options, shards[0].result.options))
      throw std::runtime_error(names[k] + ": not a shard of the campaign of " + names[0] +
                               " (options or seed differ)");
    results.push_back(shards[k].result);
    std::map<long, int> rank;
    const auto& fs = shards[k].result.failures;
    for (size_t i = 0; i < fs.size(); ++i)
      lines[{fs[i].item, rank[fs[i].item]++}] = &shards[k].lines[i];
  }
  ProveShard out;
  out.result = cases::merge_shards(results);
  out.result.options.shard = shard;
  out.result.options.shards = of;
  std::map<long, int> rank;
  for (const auto& f : out.result.failures)
    out.lines.push_back(*lines.at({f.item, rank[f.item]++}));
  return out;
}

}  // namespace tptd::cli

#include "fuzz_merge.h"

#include <algorithm>
#include <stdexcept>

#include "args.h"
#include "shard_merge.h"
#include "tptd/text/json_reader.h"

namespace tptd::cli {
namespace {

using text::JsonValue;

long count(const JsonValue& v, const char* key) {
  return long(v.at(key).as_int());
}

double seconds_or_zero(const JsonValue& v, const char* key) {
  const JsonValue* x = v.find(key);
  return x ? x->as_double() : 0.0;
}

Scheme scheme_of(const std::string& name) {
  Scheme s;
  if (!parse_scheme(name, s)) throw std::runtime_error("unknown scheme '" + name + "'");
  return s;
}

fuzz::Dist dist_of(const std::string& name) {
  fuzz::Dist d;
  if (!fuzz::parse_distribution(name, d))
    throw std::runtime_error("unknown distribution '" + name + "'");
  return d;
}

cases::CheckKind kind_of(const std::string& name) {
  cases::CheckKind k;
  if (!cases::parse_check_kind(name, k)) throw std::runtime_error("unknown kind '" + name + "'");
  return k;
}

void read_outcome(const JsonValue& f, const char* intervals, const char* isovalues,
                  const char* detail, fuzz::Outcome& out) {
  for (const auto& k : f.at(intervals).items()) out.intervals.push_back(int(k.as_int()));
  for (const auto& w : f.at(isovalues).items()) out.isovalues.push_back(w.as_double());
  out.detail = f.at(detail).as_string();
}

fuzz::RunSummary read(const JsonValue& j) {
  fuzz::RunSummary s;
  fuzz::RunOptions& o = s.options;
  o.seed = std::uint64_t(j.at("seed").as_int());
  o.schemes.clear();
  for (const auto& n : split_commas_list(j.at("schemes").as_string()))
    o.schemes.push_back(scheme_of(n));
  const std::string& shard = j.at("shard").as_string();
  const auto slash = shard.find('/');
  if (slash == std::string::npos) throw std::runtime_error("\"shard\": " + shard);
  o.shard = std::stoi(shard.substr(0, slash));
  o.shards = std::stoi(shard.substr(slash + 1));
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    throw std::runtime_error("\"shard\": " + shard);
  o.dists.clear();
  for (const auto& n : split_commas_list(j.at("dists").as_string())) o.dists.push_back(dist_of(n));
  o.cells = count(j, "cells_limit");
  o.seconds = j.at("seconds_limit").as_double();
  o.max_shrink = int(count(j, "max_shrink"));
  o.max_listed = int(count(j, "max_listed"));
  o.start = count(j, "start");
  s.last_item = count(j, "last_item");
  s.cells = count(j, "cells");
  s.failures = count(j, "failures");
  s.shrunk = int(count(j, "shrunk"));
  s.seconds = seconds_or_zero(j, "seconds");
  s.shrink_seconds = seconds_or_zero(j, "shrink_seconds");
  for (const auto& dj : j.at("distributions").items()) {
    fuzz::DistCounts& dc = s.dists[dist_of(dj.at("name").as_string())];
    dc.cells = count(dj, "cells");
    dc.seconds = seconds_or_zero(dj, "seconds");
    for (const auto& cj : dj.at("schemes").items()) {
      fuzz::SchemeCounts& c = dc.schemes[scheme_of(cj.at("scheme").as_string())];
      c.checked = count(cj, "checked");
      c.certified = count(cj, "certified");
      c.failures = count(cj, "failures");
      c.disagreements = count(cj, "disagreements");
      c.disagreements_certified = count(cj, "disagreements_certified");
      c.skipped = count(cj, "skipped");
      // Only the rate was written: the time it stands for (0 with --no-timing).
      const JsonValue* rate = cj.find("checks_per_second");
      c.seconds = rate && rate->as_double() > 0 ? c.checked / rate->as_double() : 0.0;
    }
    const auto& kinds = dj.at("failure_kinds");
    for (size_t k = 0; k < kinds.keys().size(); ++k) {
      const std::string& name = kinds.keys()[k];
      const auto space = name.find(' ');
      if (space == std::string::npos) throw std::runtime_error("failure kind '" + name + "'");
      dc.failure_kinds[{scheme_of(name.substr(0, space)), kind_of(name.substr(space + 1))}] =
          long(kinds.values()[k].as_int());
    }
  }
  for (const auto& fj : j.at("listed").items()) {
    fuzz::Failure f;
    f.item = count(fj, "item");
    f.shrink_key = fj.at("shrink_key").as_string();
    f.shrunk = fj.at("shrink_done").as_bool();
    f.outcome.scheme = f.shrunk_outcome.scheme = scheme_of(fj.at("scheme").as_string());
    f.outcome.kind = kind_of(fj.at("kind").as_string());
    f.dist = dist_of(fj.at("dist").as_string());
    f.index = std::uint64_t(fj.at("index").as_int());
    f.variant = fj.at("variant").as_string();
    f.cell = cell_from_json(fj.at("values"));
    f.shrunk_cell = cell_from_json(fj.at("shrunk"));
    f.shrunk_outcome.kind = kind_of(fj.at("shrunk_kind").as_string());
    read_outcome(fj, "intervals", "isovalues", "detail", f.shrunk_outcome);
    read_outcome(fj, "found_intervals", "found_isovalues", "found_detail", f.outcome);
    f.file = fj.at("file").as_string();
    f.new_file = fj.at("new_file").as_bool();
    f.command = fj.at("command").as_string();
    s.listed.push_back(std::move(f));
  }
  const auto& texts = j.at("disagreement_examples").items();
  const auto& items = j.at("disagreement_items").items();
  if (texts.size() != items.size())
    throw std::runtime_error("\"disagreement_items\" and \"disagreement_examples\" differ");
  for (size_t k = 0; k < texts.size(); ++k)
    s.disagreement_examples.push_back({long(items[k].as_int()), texts[k].as_string()});
  return s;
}

}  // namespace

fuzz::RunSummary read_fuzz_json(const std::string& json) {
  try {
    return read(text::parse_json(json));
  } catch (const text::JsonError& e) {
    throw std::runtime_error(std::string("not a tptd fuzz --json output: ") + e.what());
  } catch (const std::logic_error& e) {  // std::stoi
    throw std::runtime_error(std::string("not a tptd fuzz --json output: ") + e.what());
  }
}

fuzz::RunSummary merge_fuzz_shards(const std::vector<fuzz::RunSummary>& shards,
                                   const std::vector<std::string>& names, bool* listing_exact,
                                   int shard, int of) {
  std::vector<int> index, count;
  for (const auto& s : shards) {
    index.push_back(s.options.shard);
    count.push_back(s.options.shards);
  }
  check_shard_set(index, count, names, shard, of);
  for (size_t k = 0; k < shards.size(); ++k)
    if (!fuzz::same_campaign(shards[k].options, shards[0].options))
      throw std::runtime_error(names[k] + ": not a shard of the campaign of " + names[0] +
                               " (options or seed differ)");
  fuzz::RunSummary out = fuzz::merge_shards(shards, listing_exact);
  out.options.shard = shard;
  out.options.shards = of;
  return out;
}

}  // namespace tptd::cli

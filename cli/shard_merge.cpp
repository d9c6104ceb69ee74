#include "shard_merge.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace tptd::cli {

void check_shard_set(const std::vector<int>& index, const std::vector<int>& count,
                     const std::vector<std::string>& names, int shard, int shards) {
  if (index.empty()) throw std::runtime_error("nothing to merge");
  const int n = count.front();
  auto name = [&](int k) { return std::to_string(k) + "/" + std::to_string(n); };
  if (n % shards != 0)
    throw std::runtime_error(names[0] + ": " + name(index[0]) + " is no part of shard " +
                             std::to_string(shard) + "/" + std::to_string(shards));
  std::vector<int> seen(size_t(n), -1);
  for (size_t k = 0; k < index.size(); ++k) {
    if (count[k] != n)
      throw std::runtime_error(names[k] + ": shard " + std::to_string(index[k]) + "/" +
                               std::to_string(count[k]) + ", but " + names[0] + " is " +
                               name(index[0]));
    if (index[k] % shards != shard)
      throw std::runtime_error(names[k] + ": shard " + name(index[k]) + " is no part of shard " +
                               std::to_string(shard) + "/" + std::to_string(shards));
    int& other = seen[size_t(index[k])];
    if (other >= 0)
      throw std::runtime_error(names[k] + ": shard " + name(index[k]) + " again (also " +
                               names[size_t(other)] + ")");
    other = int(k);
  }
  for (int i = shard; i < n; i += shards)
    if (seen[size_t(i)] < 0) throw std::runtime_error("shard " + name(i) + " missing");
}

std::vector<std::string> read_shard_files(const std::vector<std::string>& paths) {
  std::vector<std::string> texts;
  for (const auto& p : paths) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(p + ": cannot read");
    texts.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw std::runtime_error(p + ": cannot read");
  }
  return texts;
}

Cell cell_from_json(const text::JsonValue& values) {
  const auto& xs = values.items();
  if (xs.size() != 8)
    throw std::runtime_error("a cell of " + std::to_string(xs.size()) + " values");
  Cell c;
  for (std::size_t k = 0; k < 8; ++k) c.values[k] = xs[k].as_double();
  return c;
}

}  // namespace tptd::cli

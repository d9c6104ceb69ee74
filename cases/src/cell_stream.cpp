#include "tptd/cases/cell_stream.h"

namespace tptd::cases {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

CellStream::CellStream(std::uint64_t campaign, std::uint64_t index)
    : state_(splitmix64(campaign * 0x100000001b3ull ^ splitmix64(index))) {}

std::uint64_t CellStream::next() {
  return state_ = splitmix64(state_);
}

double CellStream::unit() {
  return double(next() >> 11) * 0x1.0p-53;
}

double CellStream::sym() {
  return 2 * unit() - 1;
}

long CellStream::range(long lo, long hi) {
  return lo + long(next() % std::uint64_t(hi - lo + 1));
}

bool CellStream::coin() {
  return next() & 1;
}

Cell random_cell(std::uint64_t campaign, std::uint64_t index) {
  CellStream draws(campaign, index);
  Cell c;
  for (double& v : c.values) v = draws.sym();
  return c;
}

}  // namespace tptd::cases

// libFuzzer harness: one trilinear cell from the input bytes, decomposed with every single-cell
// scheme by core and certified by the exact oracle (verify::certify).
//
// Input: byte 0 chooses how the eight corner values are read from the bytes after it:
//   mode 0 (byte 0 % 3 == 0): 8 raw little-endian doubles (64 bytes; any bit pattern, so also
//                             NaN, +-Inf, subnormals and values near DBL_MAX);
//   mode 1:                   8 signed bytes, values -128..127 (integer cells: exact ties, plateau
//                             edges, saddles exactly on faces and edges);
//   mode 2:                   8 little-endian int16 / 10 (short decimals: the near-ties of F5-F9).
// Short inputs are zero-padded.
//
// Crash criterion (docs/sanitizers-and-libfuzzer.md):
//  1. sanitizer reports, timeouts and memory limits (libFuzzer/ASan/UBSan);
//  2. a cell with a NaN or Inf value: decompose() and verify::certify() must throw
//     std::invalid_argument for every scheme (the documented rejection, as the CLI's "must be
//     finite"); returning or any other exception traps;
//  3. a finite cell: decompose() may throw only tptd::ImpossibleCaseError (the documented error
//     for counts the paper rules out, possible at double-precision near-ties); any other
//     exception traps;
//  4. a finite "tame" cell (every value 0 or of magnitude in [2^-20, 2^20]; the known extreme
//     magnitude limit F10 lies outside): traps when
//     - a decomposition of any scheme is invalid (combinatorics, exact orientation, volume 1);
//     - methods M and C of the oracle disagree on an interval (the oracle contradicts itself);
//     - TPTD fails on a decided interval that is not a sliver: an interval is a sliver when
//       its width is at most 2^-30 times the largest |value| (the open near-tie findings F5, F7,
//       F8, F9 live on slivers ~1e-17 wide). Sliver failures are counted, not fatal.
//     5-fold and 6-fold are not topology preserving, so only their validity is checked.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "tptd/cell.h"
#include "tptd/decompose.h"
#include "tptd/five_fold.h"
#include "tptd/tptd.h"
#include "tptd/verify/certificate.h"

namespace {

tptd::Cell cell_from(const std::uint8_t* data, std::size_t size) {
  std::uint8_t buf[1 + 64] = {};
  std::memcpy(buf, data, size < sizeof buf ? size : sizeof buf);
  tptd::Cell cell;
  const int mode = size ? buf[0] % 3 : 0;
  for (int k = 0; k < 8; ++k) {
    if (mode == 0) {
      std::uint64_t bits = 0;
      for (int b = 0; b < 8; ++b) bits |= std::uint64_t(buf[1 + 8 * k + b]) << (8 * b);
      std::memcpy(&cell.values[k], &bits, sizeof bits);
    } else if (mode == 1) {
      cell.values[k] = static_cast<std::int8_t>(buf[1 + k]);
    } else {
      const auto v = static_cast<std::int16_t>(buf[1 + 2 * k] | (buf[2 + 2 * k] << 8));
      cell.values[k] = v / 10.0;
    }
  }
  return cell;
}

bool tame(const tptd::Cell& cell) {
  for (double v : cell.values) {
    const double a = std::fabs(v);
    if (a != 0 && (a < 0x1p-20 || a > 0x1p20)) return false;
  }
  return true;
}

double largest_magnitude(const tptd::Cell& cell) {
  double m = 0;
  for (double v : cell.values) m = std::fmax(m, std::fabs(v));
  return m;
}

[[noreturn]] void fail(const tptd::Cell& cell, const char* scheme, const char* what) {
  std::fprintf(stderr, "fuzz_cell_oracle: %s: %s; cell:", scheme, what);
  for (double v : cell.values) std::fprintf(stderr, " %.17g", v);
  std::fprintf(stderr, "\n");
  __builtin_trap();
}

constexpr struct {
  tptd::Scheme scheme;
  int parity;
  const char* name;
} kSchemes[] = {{tptd::Scheme::five_fold, 0, "5fold/0"},
                {tptd::Scheme::five_fold, 1, "5fold/1"},
                {tptd::Scheme::six_fold, 0, "6fold"},
                {tptd::Scheme::tptd, 0, "tptd"}};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const tptd::Cell cell = cell_from(data, size);

  if (!tptd::all_finite(cell)) {
    for (const auto& s : kSchemes) {
      if (s.parity) continue;  // decompose() is 5-fold with parity 0
      try {
        (void)tptd::decompose(cell, s.scheme);
        fail(cell, s.name, "decompose() accepted a non-finite cell");
      } catch (const std::invalid_argument&) {
        // the documented rejection
      } catch (...) {
        fail(cell, s.name,
             "decompose() threw something other than std::invalid_argument on a non-finite cell");
      }
      try {
        (void)tptd::verify::certify(cell, s.scheme);
        fail(cell, s.name, "certify() accepted a non-finite cell");
      } catch (const std::invalid_argument&) {
      } catch (...) {
        fail(cell, s.name,
             "certify() threw something other than std::invalid_argument on a non-finite cell");
      }
    }
    return 0;
  }

  const bool is_tame = tame(cell);
  const double sliver = 0x1p-30 * largest_magnitude(cell);
  for (const auto& s : kSchemes) {
    tptd::Decomposition d;
    try {
      d = s.scheme == tptd::Scheme::five_fold ? tptd::decompose_five_fold(cell, s.parity)
                                              : tptd::decompose(cell, s.scheme);
    } catch (const tptd::ImpossibleCaseError&) {
      continue;  // documented; nothing to certify
    } catch (...) {
      fail(cell, s.name, "decompose() threw an undocumented exception on a finite cell");
    }
    tptd::verify::CertifyOptions options;
    options.five_fold_parity = s.parity;
    const auto c = tptd::verify::certify(cell, d, s.scheme, options);
    if (!is_tame) continue;
    if (!c.validity.ok()) fail(cell, s.name, "invalid decomposition");
    if (!c.mc33_agrees) fail(cell, s.name, "oracle methods M and C disagree");
    if (s.scheme != tptd::Scheme::tptd) continue;
    for (const auto& row : c.rows) {
      if (!row.decided || row.match) continue;
      if (row.upper - row.lower > sliver)
        fail(cell, s.name, "TPTD wrong on an interval wider than a sliver");
    }
  }
  return 0;
}

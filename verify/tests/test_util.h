#pragma once
#include <random>
#include <string>

#include "tptd/verify/certificate.h"

namespace tptd::verify::test {

// The row whose interval contains w (w must not be a level).
inline const IntervalRow* row_at(const Certificate& c, double w) {
  for (const auto& r : c.rows)
    if (r.lower < w && w < r.upper) return &r;
  return nullptr;
}

// What a failed expectation on a certificate prints: the cell, the problems, disagreements,
// degeneracies and notes, and every failing or undecided row. (The full report is the CLI's.)
inline std::string summary(const Certificate& c) {
  std::string s = "cell";
  for (double v : c.cell.values) s += " " + std::to_string(v);
  s += ", scheme " + std::string(to_string(c.scheme)) + ", exact case " + c.exact_case + "\n";
  for (const auto& p : c.validity.problems) s += "problem: " + p + "\n";
  for (const auto& d : c.disagreements) s += "disagreement: " + d + "\n";
  for (const auto& d : c.analysis.degeneracies) s += "degenerate: " + d.reason + "\n";
  for (const auto& n : c.analysis.notes) s += "note: " + n + "\n";
  for (const auto& r : c.rows)
    if (!r.decided || !r.match || !r.mc33_agrees)
      s += "row " + std::to_string(r.index) + " [" + r.mc33_configuration + "]: trilinear " +
           format_betti(r.trilinear.plus.betti) + format_betti(r.trilinear.minus.betti) + " pl " +
           format_betti(r.pl.plus.betti) + format_betti(r.pl.minus.betti) + " " + r.note + "\n";
  return s;
}

inline Cell random_cell(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Cell c;
  for (double& v : c.values) v = d(rng);
  return c;
}

// One decimal digit, distinct values (hand-built style cells with many near-ties).
inline Cell short_decimal_cell(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> d(-9, 9);
  for (;;) {
    Cell c;
    for (double& v : c.values) v = d(rng) / 10.0;
    bool distinct = true;
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j) distinct &= c.values[i] != c.values[j];
    if (distinct) return c;
  }
}

}  // namespace tptd::verify::test

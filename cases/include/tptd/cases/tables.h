#pragma once
// The generated tables: everything `tptd cases regenerate` writes, as (path, content) pairs, so
// that a test can compare them with the checked-in files. Deterministic: no time, no host, no
// threads. Start here: generate_tables, then write_file for each (what `tptd cases regenerate`
// does).
#include <cstdint>
#include <string>
#include <vector>

namespace tptd::cases {

struct GeneratedFile {
  std::string path;  // relative to the project's root
  std::string content;
};

// @return  the tables in cases/tables/, docs/cases.md and one picture per catalogue entry in
//          docs/cases/ (runs the catalogue's certificates and a census of 20000 cells a family)
std::vector<GeneratedFile> generate_tables();

// Writes atomically (temporary file + rename), creating directories. False on failure.
// @param[in] path     the destination; the temporary file is path + ".tmp"
// @param[in] content  the bytes to write
bool write_file(const std::string& path, const std::string& content);

// (s_f, s_b) counts over random cells, exact (oracle) and double (core).
struct Census {
  std::uint64_t seed = 1;
  long cells = 0;  // per family
  // [family][s_f][s_b]; family 0: uniform in [-1, 1]; 1: integers in [-9, 9]
  long exact[2][7][3] = {};
  long dbl[2][7][3] = {};
  long exact_nondegenerate[2][7][3] = {};  // exact counts of cells with no degeneracy
  long degenerate[2] = {};  // cells the oracle calls degenerate (counted by their exact counts too)
  long impossible_exact = 0, impossible_double = 0;
};
// @param[in] seed              the random stream of both families
// @param[in] cells_per_family  cells drawn in each family
Census census(std::uint64_t seed, long cells_per_family);
// The census as an aligned table for people / as CSV (cases/tables/census.csv); both list the
// (s_f, s_b) rows that occur or that the paper rules out.
std::string census_text(const Census& c);
std::string census_csv(const Census& c);
// True for the counts the paper says cannot occur: s_f = 5, or s_b = 2 with s_f < 6.
bool impossible_counts(int s_f, int s_b);

}  // namespace tptd::cases

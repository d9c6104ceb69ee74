#pragma once
// The failure corpus: one small text file per shrunk failure (fuzz/corpus/<scheme>-<hash>.cell),
// committed and replayed by the tests. Format (docs/fuzzing.md): "key value" lines, '#' comments,
//   scheme tptd|std|ctd
//   values v0 .. v7            shortest round-trip doubles
//   intervals j ...            tptd: the failing rows; std: the interval; ctd: the two intervals
//   isovalues w ...            std/ctd: the exact isovalues of those intervals (checked on replay)
//   kind <failure kind>        as check.h reports it
//   status open|fixed          open: must still fail exactly so; fixed: must certify
//   finding F5                 optional: the docs/verification.md finding it matches
//   from <dist> seed S index I the fuzz cell it was shrunk from
//   original v0 .. v7          that cell
//   note <one line>
//
// Start here: corpus_files, read_entry and replay (what the tests do); write_entry for run.h.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/fuzz/check.h"

namespace tptd::fuzz {

struct CorpusEntry {
  Scheme scheme = Scheme::tptd;
  Cell cell;
  std::vector<int> intervals;
  std::vector<double> isovalues;
  cases::CheckKind kind = cases::CheckKind::certified;
  std::string status = "open";
  std::string finding;
  std::string from;
  std::optional<Cell> original;
  std::string note;
};

// @return  the entry in the format above (parse_entry reads it back)
std::string to_text(const CorpusEntry& e);
// Parses a corpus file's text; throws std::runtime_error naming the line on anything malformed.
// @param[in] text  the file's contents; scheme, values and kind lines are required (std: one
//                  interval, ctd: two)
CorpusEntry parse_entry(const std::string& text);
// @param[in] path  a .cell file
// @throws std::runtime_error  "<path>: ..." when unreadable or malformed
CorpusEntry read_entry(const std::string& path);
// "<scheme>-<8 hex digits>.cell": FNV-1a of scheme, values and intervals (stable across runs).
std::string entry_file_name(const CorpusEntry& e);
// Writes dir/entry_file_name(e) atomically unless a file of that name exists. Returns its path;
// *created says whether it was written now.
// @param[in]  dir      the corpus directory, created if missing
// @param[in]  e        the entry
// @param[out] created  null, or whether the file was written now
// @throws io::OutputError, std::filesystem::filesystem_error  when it cannot be written
std::string write_entry(const std::string& dir, const CorpusEntry& e, bool* created = nullptr);
// The .cell files of a directory (sorted), or the file itself.
// @param[in] file_or_dir  any path; one that is not a directory is returned as it is
std::vector<std::string> corpus_files(const std::string& file_or_dir);

// Replays an entry: runs its check and compares with what the entry records. "" when it behaves
// as recorded (fixed: certifies; open: same kind, same intervals and isovalues), else why not.
// @param[in]  e    the entry
// @param[out] got  null, or the outcome of the check now
std::string replay(const CorpusEntry& e, Outcome* got = nullptr);

// The command that reproduces an entry: "tptd verify v0 .. v7 --scheme tptd" for tptd, else
// "tptd fuzz --replay <path>".
// @param[in] e     the entry
// @param[in] path  its file (unused for tptd)
std::string reproduce_command(const CorpusEntry& e, const std::string& path);

}  // namespace tptd::fuzz

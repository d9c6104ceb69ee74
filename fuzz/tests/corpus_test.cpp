// The failure corpus: file format, atomic writing, and the replay of the committed corpus
// (fuzz/corpus): "fixed" entries must certify, "open" ones must fail exactly as recorded, so this
// test fails whenever core's behaviour on a corpus cell changes, either way.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tptd/fuzz/corpus.h"

using namespace tptd;
using namespace tptd::fuzz;
namespace fs = std::filesystem;

namespace {

CorpusEntry sample() {
  CorpusEntry e;
  e.scheme = Scheme::ctd;
  e.cell.values = {0.1, -0.2, 0.30000000000000004,     1e-300,
                   5,   -6,   4.9406564584124654e-324, -1.7976931348623157e308};
  e.intervals = {1, 4};
  e.isovalues = {-0.125, 3};
  e.kind = cases::CheckKind::wrong_topology;
  e.status = "open";
  e.finding = "F7";
  e.from = "decimal seed 1 index 7";
  e.original = e.cell;
  e.original->values[0] = 0.15;
  e.note = "a note\nwith a newline";
  return e;
}

fs::path temp_dir(const char* name) {
  const fs::path p = fs::temp_directory_path() /
                     (std::string("tptd_fuzz_") + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

}  // namespace

TEST(Corpus, TextRoundTrips) {
  const CorpusEntry e = sample();
  const CorpusEntry r = parse_entry(to_text(e));
  EXPECT_EQ(r.scheme, e.scheme);
  EXPECT_EQ(r.cell.values, e.cell.values);
  EXPECT_EQ(r.intervals, e.intervals);
  EXPECT_EQ(r.isovalues, e.isovalues);
  EXPECT_EQ(r.kind, e.kind);
  EXPECT_EQ(r.status, e.status);
  EXPECT_EQ(r.finding, e.finding);
  EXPECT_EQ(r.from, e.from);
  ASSERT_TRUE(r.original.has_value());
  EXPECT_EQ(r.original->values, e.original->values);
  EXPECT_EQ(r.note, "a note with a newline");
  EXPECT_EQ(to_text(r), to_text(parse_entry(to_text(r))));
}

TEST(Corpus, MalformedEntriesAreRejected) {
  EXPECT_THROW(parse_entry("scheme tptd\nvalues 1 2 3\nkind invalid\n"), std::runtime_error);
  EXPECT_THROW(parse_entry("scheme 7fold\nvalues 1 2 3 4 5 6 7 8\nkind invalid\n"),
               std::runtime_error);
  EXPECT_THROW(parse_entry("scheme tptd\nvalues 1 2 3 4 5 6 7 x\nkind invalid\n"),
               std::runtime_error);
  EXPECT_THROW(parse_entry("scheme tptd\nvalues 1 2 3 4 5 6 7 8\n"), std::runtime_error);
  EXPECT_THROW(parse_entry("scheme tptd\nvalues 1 2 3 4 5 6 7 8\nkind invalid\nstatus maybe\n"),
               std::runtime_error);
  EXPECT_THROW(parse_entry("scheme std\nvalues 1 2 3 4 5 6 7 8\nkind invalid\n"),
               std::runtime_error);
  EXPECT_THROW(parse_entry("scheme tptd\nvalues 1 2 3 4 5 6 7 8\nkind invalid\ncolour red\n"),
               std::runtime_error);
  EXPECT_THROW(parse_entry("scheme tptd\nvalues 1 2 3 4 5 6 7 8\nkind wrong\n"),
               std::runtime_error);  // not a check kind
}

TEST(Corpus, WritesOnceAtomicallyWithAStableName) {
  const fs::path dir = temp_dir("write");
  const CorpusEntry e = sample();
  bool created = false;
  const std::string p = write_entry(dir.string(), e, &created);
  EXPECT_TRUE(created);
  EXPECT_EQ(fs::path(p).filename().string(), entry_file_name(e));
  EXPECT_EQ(entry_file_name(e).rfind("ctd-", 0), 0u);
  EXPECT_EQ(entry_file_name(e).size(), std::string("ctd-01234567.cell").size());
  CorpusEntry e2 = e;
  e2.note = "other note";  // same scheme, values and intervals: same file, not rewritten
  EXPECT_EQ(write_entry(dir.string(), e2, &created), p);
  EXPECT_FALSE(created);
  EXPECT_EQ(read_entry(p).note, "a note with a newline");
  int files = 0;
  for (const auto& f : fs::directory_iterator(dir)) files += f.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left behind
  fs::remove_all(dir);
}

TEST(Corpus, ReplayNoticesAChangeEitherWay) {
  CorpusEntry good;  // certifies
  good.scheme = Scheme::tptd;
  good.cell.values = {1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05};
  good.kind = cases::CheckKind::wrong_topology;
  good.status = "open";
  EXPECT_NE(replay(good).find("now certifies"), std::string::npos);
  good.status = "fixed";
  EXPECT_EQ(replay(good), "");
  CorpusEntry bad = good;  // an STD interval that does not exist
  bad.scheme = Scheme::std_single;
  bad.intervals = {99};
  bad.status = "fixed";
  EXPECT_NE(replay(bad), "");
}

TEST(Corpus, CommittedCorpusReplaysAsRecorded) {
  const fs::path dir = fs::path(TPTD_SOURCE_DIR) / "fuzz" / "corpus";
  ASSERT_TRUE(fs::is_directory(dir));
  const auto files = corpus_files(dir.string());
  int open = 0, fixed = 0;
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    CorpusEntry e;
    ASSERT_NO_THROW(e = read_entry(f));
    EXPECT_EQ(fs::path(f).filename().string(), entry_file_name(e))
        << "file name does not match its content";
    Outcome got;
    EXPECT_EQ(replay(e, &got), "") << "reproduce: " << reproduce_command(e, f);
    (e.status == "open" ? open : fixed) += 1;
  }
  std::printf("  %zu corpus entries: %d open, %d fixed\n", files.size(), open, fixed);
}

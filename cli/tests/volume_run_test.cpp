// The shared flow of the volume commands (cli/volume_run.h) and their stats report
// (cli/volume_stats.h). No finite volume is known to make decompose_tptd throw (docs/volumes.md),
// so the fallback warning is checked with a library call that reports fallbacks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "args.h"
#include "volume_run.h"
#include "volume_stats.h"

namespace {

using namespace tptd;
using namespace tptd::cli;

// A library call that counts three TPTD fallbacks and returns an empty mesh.
VolumeMesh three_fallbacks(const Volume&, const VolumeArgs&, const volume::VolumeOptions&,
                           volume::VolumeStats& s) {
  s.tptd_fallbacks = 3;
  return TetMesh{};
}

VolumeMesh no_fallback(const Volume&, const VolumeArgs&, const volume::VolumeOptions&,
                       volume::VolumeStats&) {
  return TriMesh{};
}

struct Captured {
  int status;
  std::string out, err;
};

Captured run_captured(const VolumeCommand& c, const std::vector<std::string>& args) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int status = run_volume_command(c, args);
  std::string out = testing::internal::GetCapturedStdout();
  return {status, out, testing::internal::GetCapturedStderr()};
}

const std::vector<std::string> kSmallSphere = {"--synthetic", "sphere", "--size", "4"};

TEST(VolumeRun, WarnsOnStderrWhenTheLibraryCountsTptdFallbacks) {
  const VolumeCommand c{"anycommand", "help\n",        {},      MeshKind::tets, false,
                        nullptr,      three_fallbacks, nullptr, nullptr};
  std::vector<std::string> args = kSmallSphere;
  args.insert(args.end(), {"--stats", "none"});
  const Captured r = run_captured(c, args);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "tptd anycommand: warning: TPTD failed in 3 cells (centre fallback)\n");
  EXPECT_EQ(r.out, "");
}

TEST(VolumeRun, TheStatsTableRepeatsTheWarning) {
  const VolumeCommand c{"anycommand", "help\n",        {},      MeshKind::tets, false,
                        nullptr,      three_fallbacks, nullptr, nullptr};
  const Captured r = run_captured(c, kSmallSphere);
  EXPECT_NE(r.out.find("\n  WARNING: 3 cells where TPTD failed, decomposed by the centre "
                       "fallback\n"),
            std::string::npos)
      << r.out;
}

TEST(VolumeRun, NoWarningWithoutFallbacks) {
  const VolumeCommand c{"anycommand", "help\n", {},     MeshKind::triangles, false, nullptr,
                        no_fallback,  nullptr,  nullptr};
  const Captured r = run_captured(c, kSmallSphere);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.find("WARNING"), std::string::npos) << r.out;
}

TEST(VolumeRun, HelpIsPrintedBeforeAnyArgumentIsChecked) {
  const VolumeCommand c{"anycommand", "the help\n",    {},      MeshKind::tets, false,
                        nullptr,      three_fallbacks, nullptr, nullptr};
  const Captured r = run_captured(c, {"--no-such-option", "--help"});
  EXPECT_EQ(r.status, 0);
  // The command's help, then the streaming options every volume command shares.
  EXPECT_EQ(r.out.rfind("the help\n\nLarge volumes: [--memory LIMIT] [--slab-layers N]", 0), 0u)
      << r.out;
  EXPECT_NE(r.out.find("-o OUT.pvtu: always streamed"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST(VolumeRun, AnOptionTheCommandDoesNotAcceptIsUnknown) {
  const VolumeCommand c{"anycommand",    "help\n", {.interval = false, .iso = true},
                        MeshKind::tets,  false,    nullptr,
                        three_fallbacks, nullptr,  nullptr};
  std::vector<std::string> args = kSmallSphere;
  args.insert(args.end(), {"--alpha", "0"});
  try {
    run_volume_command(c, args);
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "unknown option '--alpha' (tptd anycommand --help)");
  }
}

// The layout of `--stats json` since the volume commands were added (", " and ": ").
TEST(VolumeStatsJson, KeepsItsSpacedOneLineLayout) {
  VolumeArgs a;
  a.synthetic = "sphere";
  a.output = "out/m.vtu";
  a.alpha = -INFINITY;
  a.beta = 0.25;
  a.stats = StatsFormat::json;
  volume::VolumeStats s;
  s.threads = 2;
  s.cells = 24;
  s.cells_met = 5;
  s.cells_per_case[1] = 4;  // tptd i
  s.cells_per_case[3] = 1;  // tptd iii
  s.tets = 40;
  s.vertices = 17;
  s.seconds_extract = 0.5;
  s.seconds_merge = 0.125;
  const StatsReport r{"intervol", true, &a, {3, 4, 5}, &s, 0.25, 1e-05, {}};
  EXPECT_EQ(format_stats(r),
            "{\"command\": \"intervol\", \"input\": \"synthetic:sphere\", \"dims\": [3, 4, 5], "
            "\"scheme\": \"tptd\", \"alpha\": \"-inf\", \"beta\": 0.25, \"threads\": 2, "
            "\"cells\": 24, \"cells_met\": 5, \"cells_per_case\": {\"tptd i\": 4, "
            "\"tptd iii\": 1}, \"tets\": 40, \"triangles\": 0, \"vertices\": 17, "
            "\"tptd_fallbacks\": 0, \"std_unmatched\": 0, \"pyramid_fixes\": 0, "
            "\"cells_no_surface\": 0, \"std_forced_apex\": 0, \"seconds\": {\"read\": 0.25, "
            "\"extract\": 0.5, \"merge\": 0.125, \"write\": 1e-05}, \"output\": \"out/m.vtu\"}\n");
}

// A streamed run adds "stream": {slabs, slab_layers, ranks} after the seconds.
TEST(VolumeStatsJson, AStreamedRunSaysHowItWasStreamed) {
  VolumeArgs a;
  a.synthetic = "sphere";
  a.stats = StatsFormat::json;
  volume::VolumeStats s;
  const StatsReport r{"intervol", false, &a, {2, 2, 9}, &s, 0, 0, {true, 3, 3, 2}};
  const std::string j = format_stats(r);
  EXPECT_NE(j.find("\"write\": 0}, \"stream\": {\"slabs\": 3, \"slab_layers\": 3, "
                   "\"ranks\": 2}}\n"),
            std::string::npos)
      << j;
  a.stats = StatsFormat::table;
  EXPECT_NE(format_stats(r).find("  streamed: 3 slabs of 3 cell layers, 2 ranks\n"),
            std::string::npos);
}

TEST(VolumeStatsJson, NamesTheIsovalueAndNoIntervalWhenTheCommandHasNone) {
  VolumeArgs a;
  a.input = "dir/a \"b\".nii";
  a.iso = 0.5;
  a.have_iso = true;
  a.stats = StatsFormat::json;
  volume::VolumeStats s;
  const StatsReport r{"isosurface", false, &a, {2, 2, 2}, &s, 0, 0, {}};
  const std::string json = format_stats(r);
  EXPECT_EQ(json.rfind("{\"command\": \"isosurface\", \"input\": \"dir/a \\\"b\\\".nii\", "
                       "\"dims\": [2, 2, 2], \"scheme\": \"tptd\", \"iso\": 0.5, \"threads\": 1, ",
                       0),
            0u)
      << json;
  EXPECT_EQ(json.find("alpha"), std::string::npos) << json;
  EXPECT_NE(json.find("\"cells_per_case\": {}, "), std::string::npos) << json;
}

TEST(VolumeStats, NoneIsEmpty) {
  VolumeArgs a;
  a.synthetic = "sphere";
  a.stats = StatsFormat::none;
  Volume v;
  volume::VolumeStats s;
  EXPECT_EQ(format_stats({"decompose", false, &a, v.dims, &s, 0, 0, {}}), "");
}

}  // namespace

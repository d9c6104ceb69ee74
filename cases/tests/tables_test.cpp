// The checked-in generated files are exactly what `tptd cases regenerate` writes now.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "tptd/cases/tables.h"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

TEST(GeneratedTables, RegeneratedIntoATempDirEqualTheCheckedInFiles) {
  namespace fs = std::filesystem;
  const fs::path tmp =
      fs::temp_directory_path() / ("tptd_cases_regen_" + std::to_string(::getpid()));
  const auto files = tptd::cases::generate_tables();
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    ASSERT_TRUE(tptd::cases::write_file((tmp / f.path).string(), f.content));
    const std::string mine = slurp((tmp / f.path).string());
    const std::string checked_in = slurp(std::string(TPTD_SOURCE_DIR) + "/" + f.path);
    EXPECT_EQ(mine, checked_in)
        << f.path << " differs from the regenerated file: run `tptd cases regenerate`";
  }
  fs::remove_all(tmp);
}

TEST(GeneratedTables, Deterministic) {
  const auto a = tptd::cases::generate_tables();
  const auto b = tptd::cases::generate_tables();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].content, b[i].content) << a[i].path;
}

// `percept analyze` writes results.json, report.html and the CSV tables byte-identical to what it
// wrote before its results had a typed schema (formats/results.hpp), on the chapter-10 study and
// on a small study with every optional block present somewhere and absent elsewhere.
#include <random>

#include <gtest/gtest.h>

#include "process.hpp"
#include "results_golden.hpp"

namespace fs = std::filesystem;
using percept::test::golden_cases;
using percept::test::golden_files;
using percept::test::results_fixtures;
using percept::test::slurp;

TEST(ResultsGolden, AnalyzeWritesTheSameBytes) {
  std::random_device rd;
  const fs::path dir =
      fs::temp_directory_path() / ("percept-results-golden-" + std::to_string(rd()));
  for (const auto& c : golden_cases()) {
    auto args = c.args;
    args.insert(args.begin(), "analyze");
    args.insert(args.end(), {"--out", (dir / c.name).string()});
    const auto r = percept::test::run_percept(args);
    ASSERT_EQ(r.exit_code, 0) << c.name << ": " << r.err;
    for (const auto& file : golden_files()) {
      const std::string golden = slurp(results_fixtures() / "golden" / c.name / file);
      ASSERT_FALSE(golden.empty()) << c.name << "/" << file;
      EXPECT_TRUE(slurp(dir / c.name / file) == golden) << c.name << "/" << file << " differs";
    }
  }
  fs::remove_all(dir);
}

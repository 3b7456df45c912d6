// `percept analyze` writes results.json, report.html and the CSV tables byte-identical to the
// goldens (written before its results had a typed schema, formats/results.hpp, and re-baselined
// where said in generate_golden.sh), on the chapter-10 study and on a small study with every
// optional block present somewhere and absent elsewhere.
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

// The edge case's task E places E1 exactly in the middle; the mean-0 fit gives it rounding noise
// (2e-19 in results.json and scale.csv, which keep the fit's numbers), and its task D ranks
// every item tied. The report shows E1 as 0 and draws D's Q-Q axis with distinct ticks.
TEST(ResultsGolden, TheReportShowsNoRoundingNoise) {
  const std::string html = slurp(results_fixtures() / "golden" / "edge" / "report.html");
  EXPECT_NE(html.find("<title>E1: 0 (0 … 0)</title>"), std::string::npos);
  EXPECT_NE(html.find("<td>E1</td><td>2</td><td>0.5</td><td>0</td><td>0</td><td>0 … 0</td>"),
            std::string::npos);
  EXPECT_EQ(html.find("e-19"), std::string::npos);
  const std::string csv = slurp(results_fixtures() / "golden" / "edge" / "scale.csv");
  EXPECT_NE(csv.find("e-19"), std::string::npos) << "the tables keep the fit's own numbers";
  // No two neighbouring y-axis labels of a figure read the same (task D's Q-Q axis had five
  // that read 0.5).
  const std::string label = R"(text-anchor="end" font-size="11.00">)";
  std::size_t svg = html.find("<svg");
  while (svg != std::string::npos) {
    const std::size_t end = html.find("</svg>", svg);
    std::string previous;
    for (std::size_t at = html.find(label, svg); at < end; at = html.find(label, at + 1)) {
      const std::size_t from = at + label.size();
      const std::string text = html.substr(from, html.find('<', from) - from);
      EXPECT_NE(text, previous) << "two neighbouring axis labels read " << text;
      previous = text;
    }
    svg = html.find("<svg", end);
  }
}

// The report and the CSV tables come from the typed results alone: read back from a golden
// results.json (formats::results::from_json), the results give the golden report.html and
// tables byte for byte, and results.json itself again. The task kinds' hooks are registered as
// percept-analysis registers them (their report sections read their results.json blocks).
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "percept/analysis/study.hpp"
#include "percept/server/task_kind.hpp"
#include "results_golden.hpp"

namespace fs = std::filesystem;
using percept::test::golden_cases;
using percept::test::golden_files;
using percept::test::results_fixtures;
using percept::test::slurp;

TEST(ResultsReport, RenderedFromTheReadResults) {
  percept::server::register_kind_analyses();
  std::random_device rd;
  const fs::path dir =
      fs::temp_directory_path() / ("percept-results-report-" + std::to_string(rd()));
  for (const auto& c : golden_cases()) {
    const fs::path golden = results_fixtures() / "golden" / c.name;
    const auto results = percept::formats::results::from_json(
        nlohmann::json::parse(slurp(golden / "results.json")), c.name);
    EXPECT_TRUE(percept::analysis::render_report_html(results) == slurp(golden / "report.html"))
        << c.name;
    percept::analysis::write_study_outputs(results, (dir / c.name).string());
    for (const auto& file : golden_files())
      EXPECT_TRUE(slurp(dir / c.name / file) == slurp(golden / file))
          << c.name << "/" << file << " differs";
  }
  fs::remove_all(dir);
}

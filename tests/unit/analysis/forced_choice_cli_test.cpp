// `percept analyze` on an export of forced choices only: percept-analysis registers the task
// kinds' hooks (cli/parts/analysis_main.cpp), so results.json has the kind's block and
// report.html its section, with no ranking task.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.hpp"

namespace fs = std::filesystem;

TEST(ForcedChoiceCli, AnalysesAStudyOfChoicesOnly) {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("percept-fc-cli-" + std::to_string(rd()));
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "responses.jsonl");
    for (int j = 0; j < 3; ++j)
      out << R"({"participant":"P)" << j << R"(","status":"completed","trials":[{"task":"pairs",)"
          << R"("type":"forced_choice","criterion":"flatness","position":1,"choices":[)"
          << R"({"left":"a","right":"b","chosen":"a"},{"left":"c","right":"a","chosen":"a"}]}]})"
          << "\n";
  }
  const auto r = percept::test::run_percept(
      {"analyze", (dir / "responses.jsonl").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The text summary names the kind's task (it listed only the ranking tasks before).
  EXPECT_NE(r.out.find("task pairs (forced choice): 3 judges, 2 pairs, 6 choices, 3 of them the "
                       "left item"),
            std::string::npos)
      << r.out;
  std::ifstream results_file(dir / "out" / "results.json");
  const auto results = nlohmann::json::parse(results_file);
  EXPECT_TRUE(results["tasks"].empty());
  ASSERT_EQ(results["forced_choice"]["tasks"].size(), 1u);
  const auto& t = results["forced_choice"]["tasks"][0];
  EXPECT_EQ(t["judges"], 3);
  EXPECT_EQ(t["pairs"][0]["a_chosen"], 3);  // a–b
  EXPECT_EQ(t["left"]["chosen"], 3);
  std::ifstream report_file(dir / "out" / "report.html");
  std::stringstream report;
  report << report_file.rdbuf();
  EXPECT_NE(report.str().find("<h2>Forced choice: flatness <small>(task pairs)</small></h2>"),
            std::string::npos);
  EXPECT_NE(report.str().find("3 judges, 2 pairs, 6 choices"), std::string::npos);
  fs::remove_all(dir);
}

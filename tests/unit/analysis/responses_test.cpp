// `percept analyze` reads the responses export through formats/responses.hpp: a missing or
// mistyped key fails naming the file, line and JSON path. The reader of string keys accepted the
// cases marked "Old:" silently (for `practice` it failed with the JSON library's message).
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "percept/analysis/responses.hpp"
#include "process.hpp"

namespace percept::analysis {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& text) {
  try {
    parse_responses(text, "r.jsonl");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(accepted)";
}

const std::string ranked = R"("ranking":[["a"],["b"]])";

TEST(AnalysisResponses, BadKeysFailNamingTheJsonPath) {
  const std::string ok = R"({"participant":"P1","trials":[{"task":"S1",)" + ranked + "}]}";
  EXPECT_EQ(error_of(ok), "(accepted)");
  // Old: the trial was dropped (no ranking), the participant kept.
  EXPECT_EQ(error_of(R"({"participant":"P1","trials":[{"task":"S1","type":"row_ranking"}]})"),
            "r.jsonl: line 1: trials[0].ranking: missing");
  EXPECT_EQ(error_of(R"({"participant":"P1","trials":[{"task":"S1"}]})"),
            "r.jsonl: line 1: trials[0].ranking: missing (a trial without a type is a ranking)");
  // Another kind's fields are its analysis hook's to check (forced_choice_test.cpp).
  EXPECT_EQ(error_of(R"({"participant":"P1","trials":[{"task":"S1","type":"forced_choice"}]})"),
            "(accepted)");
  // Old: not excluded.
  EXPECT_EQ(error_of(R"({"participant":"P1","exclude":"yes"})"),
            "r.jsonl: line 1: exclude: expected true or false, got \"yes\"");
  // Old: "[json.exception.type_error.302] type must be boolean, but is string".
  EXPECT_EQ(
      error_of(R"({"participant":"P1","trials":[{"task":"S1","practice":"true",)" + ranked + "}]}"),
      "r.jsonl: line 1: trials[0].practice: expected true or false, got \"true\"");
  // Old: position 0.
  EXPECT_EQ(
      error_of(R"({"participant":"P1","trials":[{"task":"S1","position":"2",)" + ranked + "}]}"),
      "r.jsonl: line 1: trials[0].position: expected an integer, got \"2\"");
  // Old: the check box left out.
  EXPECT_EQ(error_of(R"({"participant":"P1","criteria":{"a":{"contrast":"yes"}}})"),
            "r.jsonl: line 1: criteria.a.contrast: expected true or false, got \"yes\"");
  // These two the old reader refused too, without the full path.
  EXPECT_EQ(error_of(R"({"participant":"P1","assignment":{"condition":1}})"),
            "r.jsonl: line 1: assignment.condition: expected a string, got 1");
  EXPECT_EQ(error_of(R"({"participant":"P1","trials":[{"task":"S1","ranking":[["a"],[2]]}]})"),
            "r.jsonl: line 1: trials[0].ranking[1][0]: expected a string, got 2");
}

// What the reader takes from the export: the kind's fields, the criteria, the practice trials
// left out.
TEST(AnalysisResponses, ReadsTheKindsFieldsAndSkipsPractice) {
  const auto people = parse_responses(
      R"({"participant":"P1","status":"completed","recruitment":{"SIMULATED_OBSERVER":"1"},)"
      R"("assignment":{"condition":"A","task_order":["P","S1"]},"trials":[)"
      R"({"task":"P","practice":true,"type":"row_ranking"},)"
      R"({"task":"S1","type":"row_ranking","criterion":"flatness","position":2,)"
      R"("client_duration_ms":1500,"server_duration_ms":null,)" +
          ranked + R"(}],"criteria":{"a":{"contrast":true,"text":"dense"}}})",
      "r.jsonl");
  ASSERT_EQ(people.size(), 1u);
  const Participant& p = people[0];
  EXPECT_EQ(p.condition, "A");
  EXPECT_EQ(p.task_order, (std::vector<std::string>{"P", "S1"}));
  EXPECT_EQ(p.recruitment.at("SIMULATED_OBSERVER"), "1");
  ASSERT_EQ(p.trials.size(), 1u);  // the practice trial is never read further
  EXPECT_EQ(p.trials[0].criterion, "flatness");
  EXPECT_EQ(p.trials[0].position, 2);
  EXPECT_EQ(p.trials[0].ranking.size(), 2u);
  EXPECT_EQ(p.trials[0].client_ms, 1500.0);
  EXPECT_FALSE(p.trials[0].server_ms);
  EXPECT_TRUE(p.criteria.at("a").at("contrast"));
  EXPECT_EQ(p.criteria_text.at("a"), "dense");
}

TEST(AnalysisResponses, AnalyzeRefusesAMissingKeyNamingItsPath) {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("percept-responses-" + std::to_string(rd()));
  fs::create_directories(dir);
  const auto file = (dir / "r.jsonl").string();
  std::ofstream(file) << R"({"participant":"P1","trials":[{"task":"S1",)" << ranked << "}]}\n"
                      << R"({"participant":"P2","trials":[{"task":"S1","type":"column_ranking"}]})"
                      << "\n";
  const auto r = test::run_percept({"analyze", file, "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("r.jsonl: line 2: trials[0].ranking: missing"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace percept::analysis

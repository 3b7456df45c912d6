// The responses export schema (formats/responses.hpp): the pinned export reads back and writes
// the same bytes, and a bad line fails naming the file, line and JSON path.
#include "percept/formats/responses.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace percept::formats::responses {
namespace {

std::string golden() {
  std::ifstream in(std::string(PERCEPT_FIXTURE_DIR) + "/server/export/responses.jsonl",
                   std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The golden export (every kind and optional field, tests/unit/server/export_golden_test.cpp)
// read and written again is the same bytes.
TEST(ResponsesSchema, RoundTripsTheExportByteForByte) {
  const std::string text = golden();
  ASSERT_FALSE(text.empty());
  const auto lines = parse_lines(text, "responses.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  std::ostringstream out;
  for (const auto& line : lines) write_line(out, line.participant);
  EXPECT_EQ(out.str(), text);

  const Participant& p = lines[0].participant;
  EXPECT_EQ(lines[0].where, "responses.jsonl: line 1");
  EXPECT_EQ(p.participant, "P0007");
  EXPECT_EQ(p.recruitment.at("PROLIFIC_PID"), "=cmd|x");
  EXPECT_TRUE(p.exclude);
  EXPECT_EQ(p.assignment.task_order.size(), 6u);
  ASSERT_EQ(p.trials.size(), 4u);
  EXPECT_TRUE(p.trials[0].practice);
  EXPECT_EQ(p.trials[1].fields["ends"]["first"], "least distorted");  // the kind's own key
  EXPECT_FALSE(p.trials[1].fields.contains("task"));                  // the envelope's
  EXPECT_EQ(p.trials[1].first_move_ms, nlohmann::json(2311));
  EXPECT_FALSE(p.trials[2].server_duration_ms);
  EXPECT_EQ(p.forms.size(), 2u);
  EXPECT_EQ(p.criteria.at("b1")["text"], "dense");
  EXPECT_FALSE(lines[1].participant.finished_at);
  EXPECT_FALSE(lines[1].participant.last_seen_at);
}

std::string error_of(const std::string& line) {
  try {
    parse_lines(line, "r.jsonl");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ResponsesSchema, ErrorsNameTheLineAndJsonPath) {
  const std::string ok = R"({"participant":"P1","trials":[{"task":"S1","position":1}]})";
  EXPECT_EQ(error_of(ok), "(accepted)");
  EXPECT_EQ(error_of("\n{\"status\":\"completed\"}"), "r.jsonl: line 2: participant: missing");
  EXPECT_EQ(error_of(R"({"participant":"P1","trials":[{"type":"row_ranking"}]})"),
            "r.jsonl: line 1: trials[0].task: missing");
  EXPECT_EQ(error_of(R"({"participant":"P1","trials":[{"task":"S1","position":"1"}]})"),
            "r.jsonl: line 1: trials[0].position: expected an integer, got \"1\"");
  EXPECT_EQ(error_of(R"({"participant":"P1","exclude":"yes"})"),
            "r.jsonl: line 1: exclude: expected true or false, got \"yes\"");
  EXPECT_EQ(error_of(R"({"participant":"P1","trials":[{"task":"S1","practice":1}]})"),
            "r.jsonl: line 1: trials[0].practice: expected true or false, got 1");
  EXPECT_EQ(error_of(R"({"participant":"P1","assignment":{"task_order":["S1",2]}})"),
            "r.jsonl: line 1: assignment.task_order[1]: expected a string, got 2");
  EXPECT_EQ(error_of(R"({"participant":"P1","recruitment":{"PROLIFIC_PID":7}})"),
            "r.jsonl: line 1: recruitment.PROLIFIC_PID: expected a string, got 7");
  EXPECT_EQ(error_of(R"({"participant":"P1","criteria":{"a":true}})"),
            "r.jsonl: line 1: criteria.a: expected an object, got true");
  EXPECT_EQ(error_of(R"({"participant":"P1","forms":{}})"),
            "r.jsonl: line 1: forms: expected a list, got {}");
  EXPECT_EQ(error_of(R"({"participant":"P1","finished_at":0})"),
            "r.jsonl: line 1: finished_at: expected a string or null, got 0");
  EXPECT_EQ(error_of(R"({"participant":"P1","exlude":true})"),
            "r.jsonl: line 1: exlude: is not a key of percept-responses/1");
  EXPECT_EQ(error_of(R"({"format":"percept-responses/2","participant":"P1"})"),
            "r.jsonl: line 1: format: expected \"percept-responses/1\", got "
            "\"percept-responses/2\"");
  EXPECT_EQ(error_of("[1]"), "r.jsonl: line 1: expected a JSON object (one participant)");
  EXPECT_EQ(error_of("{\"participant\":"), "r.jsonl: line 1 is not valid JSON (at column 16)");
}

}  // namespace
}  // namespace percept::formats::responses

// The results schema (formats/results.hpp) on the golden results.json files that `percept
// analyze` wrote before the schema was typed (tests/fixtures/analysis/results): reading one and
// writing it again gives the same bytes, and a document with a missing key, a wrong type or
// another format fails naming the JSON pointer.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "percept/core/errors.hpp"
#include "percept/formats/results.hpp"

using nlohmann::json;
namespace res = percept::formats::results;

namespace {

const char* const cases[] = {"chapter10", "edge", "edge_options"};

std::string golden_text(const std::string& name) {
  std::ifstream in(std::string(PERCEPT_FIXTURE_DIR) + "/analysis/results/golden/" + name +
                   "/results.json");
  std::ostringstream s;
  s << in.rdbuf();
  EXPECT_FALSE(s.str().empty()) << name;
  return s.str();
}

// The message of the error from_json throws on `doc` (empty when it throws none).
std::string error_of(const json& doc) {
  try {
    res::from_json(doc, "results.json");
  } catch (const percept::RuntimeError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ResultsSchema, RoundTripIsByteIdentical) {
  for (const std::string name : cases) {
    const std::string text = golden_text(name);
    const json doc = json::parse(text);
    const json again = res::to_json(res::from_json(doc, name));
    EXPECT_EQ(again, doc) << name;
    EXPECT_EQ(again.dump(1) + "\n", text) << name;
  }
}

TEST(ResultsSchema, ReadsTheBlocksTyped) {
  const auto r = res::from_json(json::parse(golden_text("edge")));
  ASSERT_EQ(r.tasks.size(), 5u);
  EXPECT_EQ(r.options.task_order, "study");
  EXPECT_EQ(r.participants.simulated, 1u);
  // The one-item task has no scale; the all-tied task has an undefined W.
  const auto& one = r.tasks[3];
  EXPECT_EQ(one.task, "C");
  EXPECT_FALSE(one.scale);
  ASSERT_TRUE(one.kendall_w.error);
  EXPECT_EQ(r.tasks[4].kendall_w.error.value_or(""),
            "Kendall's W is undefined: every judge tied every item");
  // A NaN written as null reads back as NaN.
  EXPECT_TRUE(std::isnan(r.tasks[4].scale.value().thesis.z.at(0)));
  // Criteria: null for an item nobody gave criteria for.
  const auto& crit = r.tasks[1].scale.value().criteria.value();
  EXPECT_FALSE(crit.per_item.at("a3").at("contrast"));
  EXPECT_TRUE(crit.per_item.at("a1").at("contrast"));
  // The forced-choice kind's block is kept as it was written.
  ASSERT_EQ(r.kind_blocks.count("forced_choice"), 1u);
  EXPECT_EQ(r.kind_blocks.at("forced_choice")["tasks"][0]["task"], "FC");
}

TEST(ResultsSchema, MissingKeyNamesThePath) {
  json doc = json::parse(golden_text("edge"));
  doc["tasks"][1]["kendall_w"]["merged"].erase("chi2");
  EXPECT_EQ(error_of(doc), "results.json: /tasks/1/kendall_w/merged/chi2 is missing");
  doc = json::parse(golden_text("chapter10"));
  doc["tasks"][0].erase("judges");
  EXPECT_EQ(error_of(doc), "results.json: /tasks/0/judges is missing");
  doc = json::parse(golden_text("chapter10"));
  doc["tasks"][1]["pairwise"]["signed_rank"][3].erase("p_adjusted");
  EXPECT_EQ(error_of(doc), "results.json: /tasks/1/pairwise/signed_rank/3/p_adjusted is missing");
  doc = json::parse(golden_text("chapter10"));
  doc.erase("options");
  EXPECT_EQ(error_of(doc), "results.json: /options is missing");
}

TEST(ResultsSchema, WrongTypeNamesThePath) {
  json doc = json::parse(golden_text("edge"));
  doc["tasks"][1]["thesis"]["z"][2] = "0.5";
  EXPECT_EQ(error_of(doc),
            "results.json: /tasks/1/thesis/z/2 must be a number or null, not a string");
  doc = json::parse(golden_text("edge"));
  doc["tasks"][0]["case_v"]["bootstrap"] = -1;
  EXPECT_EQ(error_of(doc),
            "results.json: /tasks/0/case_v/bootstrap must be a non-negative integer, not the "
            "number -1");
  doc = json::parse(golden_text("chapter10"));
  doc["options"]["holm"] = "no";
  EXPECT_EQ(error_of(doc), "results.json: /options/holm must be true or false, not a string");
  doc = json::parse(golden_text("chapter10"));
  doc["tasks"][0]["durations"]["by_position"]["1"]["seconds"] = json::array();
  EXPECT_EQ(error_of(doc),
            "results.json: /tasks/0/durations/by_position/1/seconds must be an object, not an "
            "array");
  doc = json::parse(golden_text("chapter10"));
  doc["tasks"][0]["labels"].erase(0);
  EXPECT_EQ(error_of(doc), "results.json: /tasks/0/labels must hold one entry per item (10)");
  doc = json::parse(golden_text("edge"));
  doc["forced_choice"] = 3;
  EXPECT_EQ(error_of(doc), "results.json: /forced_choice must be an object, not the number 3");
}

// What the report indexes by item must hold an entry per item: a shorter array from another
// writer is an error naming it, not a read past its end.
TEST(ResultsSchema, ArraysTheReportIndexesMustFit) {
  json doc = json::parse(golden_text("edge"));
  doc["tasks"][1]["thesis"]["z"].erase(3);
  EXPECT_EQ(error_of(doc), "results.json: /tasks/1/thesis/z must hold one entry per item (4)");
  doc = json::parse(golden_text("edge"));
  doc["tasks"][1]["case_v"]["ci_high_z"].erase(0);
  EXPECT_EQ(error_of(doc),
            "results.json: /tasks/1/case_v/ci_high_z must hold one entry per item (4)");
  doc = json::parse(golden_text("edge_options"));  // no bootstrap: no intervals
  doc["tasks"][0]["case_v"]["ci_low"] = {0.1, 0.2, 0.3, 0.4};
  EXPECT_EQ(error_of(doc),
            "results.json: /tasks/0/case_v/ci_high must hold one entry per item (4)");
  doc = json::parse(golden_text("edge"));
  doc["tasks"][1]["correlations"][0]["z"].erase(0);
  EXPECT_EQ(error_of(doc), "results.json: /tasks/1/correlations/0/z must hold one entry per x (4)");
  doc = json::parse(golden_text("edge"));
  doc["tasks"][1]["criteria"]["per_item"]["a2"].erase("sharpness");
  EXPECT_EQ(error_of(doc), "results.json: /tasks/1/criteria/per_item/a2/sharpness is missing");
  doc = json::parse(golden_text("edge"));
  doc["tasks"][1]["post_hoc_power"]["separated"].push_back(0.5);
  EXPECT_EQ(error_of(doc),
            "results.json: /tasks/1/post_hoc_power/separated must hold one entry per pair (3)");
}

TEST(ResultsSchema, ItemIdsMustBeTheTasks) {
  json doc = json::parse(golden_text("chapter10"));
  doc["tasks"][0]["scale_order"][2] = "S9-none";
  EXPECT_EQ(error_of(doc),
            "results.json: /tasks/0/scale_order/2 is not one of the task's items ('S9-none')");
  doc = json::parse(golden_text("edge"));
  doc["tasks"][1]["similarity_groups"][0][0] = "b1";
  EXPECT_EQ(error_of(doc),
            "results.json: /tasks/1/similarity_groups/0/0 is not one of the task's items ('b1')");
}

TEST(ResultsSchema, OtherFormatIsRefused) {
  json doc = json::parse(golden_text("chapter10"));
  doc["format"] = "percept-analysis/0";
  EXPECT_EQ(error_of(doc),
            "results.json: /format must be \"percept-analysis/1\", not \"percept-analysis/0\"");
  EXPECT_EQ(error_of(json::array()), "results.json: the document must be an object, not an array");
}

// The forced-choice analysis: the exact binomial test against scipy.stats.binomtest
// (tests/fixtures/analysis/generate_forced_choice.py; 1e-9 relative, the same sum), and the
// per-pair counts, side bias and Case V scale of a small set of choices.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "percept/analysis/forced_choice.hpp"

namespace percept::analysis {
namespace {

TEST(ForcedChoiceAnalysis, BinomialTestMatchesScipy) {
  std::ifstream in(std::string(PERCEPT_FIXTURE_DIR) + "/analysis/forced_choice.json");
  ASSERT_TRUE(in) << "missing fixture";
  const auto fixture = nlohmann::json::parse(in);
  ASSERT_EQ(fixture["cases"].size(), 51u);
  for (const auto& c : fixture["cases"]) {
    const double want = c["p"], got = binomial_two_sided_p(c["k"], c["n"], c["p0"]);
    EXPECT_NEAR(got, want, 1e-9 * std::abs(want)) << c;
  }
}

TEST(ForcedChoiceAnalysis, CountsEachPairTheSideAndScalesTheItems) {
  // Four judges; x beats y 4-0, y beats z 3-1, x beats z 4-0; judges 2 and 4 see every pair
  // flipped.
  std::vector<Participant> people(4);
  for (std::size_t j = 0; j < people.size(); ++j) {
    Trial t;
    t.task = "pairs";
    t.criterion = "flatness";
    const bool flip = j % 2 == 1;
    const auto pair = [&](std::string a, std::string b, const std::string& chosen) {
      if (flip) std::swap(a, b);
      t.choices.push_back({a, b, chosen});
    };
    pair("x", "y", "x");
    pair("y", "z", j == 3 ? "z" : "y");
    pair("x", "z", "x");
    people[j].trials.push_back(t);
    people[j].trials.push_back(
        Trial{"rank", "row_ranking", "flatness", "", 2, {{"x"}, {"y"}}, {}, {}, {}});
  }
  std::vector<const Participant*> all;
  for (const auto& p : people) all.push_back(&p);
  const auto s = forced_choice_summary(all);
  ASSERT_EQ(s["tasks"].size(), 1u) << "the ranking trials are not choices";
  const auto& t = s["tasks"][0];
  EXPECT_EQ(t["judges"], 4);
  ASSERT_EQ(t["pairs"].size(), 3u);
  // Pairs keyed a < b: (x, y), (x, z), (y, z).
  EXPECT_EQ(t["pairs"][0],
            (nlohmann::json{
                {"a", "x"}, {"b", "y"}, {"n", 4}, {"a_chosen", 4}, {"b_chosen", 0}, {"p", 0.125}}));
  EXPECT_EQ(t["pairs"][2]["a_chosen"], 3);
  EXPECT_EQ(t["pairs"][2]["b_chosen"], 1);
  EXPECT_DOUBLE_EQ(t["pairs"][2]["p"].get<double>(), 0.625);
  EXPECT_EQ(t["left"]["n"], 12);
  EXPECT_EQ(t["left"]["chosen"], 7);  // 3 + 3 unflipped, judge 4 chose z on the left
  const auto& scale = t["case_v"];
  ASSERT_EQ(scale["items"], (nlohmann::json{"x", "y", "z"}));
  EXPECT_GT(scale["scale_z"][0].get<double>(), scale["scale_z"][1].get<double>());
  EXPECT_GT(scale["scale_z"][1].get<double>(), scale["scale_z"][2].get<double>());
  EXPECT_TRUE(forced_choice_summary({})["tasks"].empty());
}

// The export's forced-choice trials are read with their choices; a bad one names its place.
TEST(ForcedChoiceAnalysis, ResponsesReadTheChoices) {
  const std::string line =
      R"({"participant":"P0001","status":"completed","trials":[{"task":"pairs","type":"forced_choice",)"
      R"("criterion":"flatness","choices":[{"left":"x","right":"y","chosen":"y"}]}]})";
  const auto people = parse_responses(line, "r.jsonl");
  ASSERT_EQ(people.size(), 1u);
  ASSERT_EQ(people[0].trials.size(), 1u);
  ASSERT_EQ(people[0].trials[0].choices.size(), 1u);
  EXPECT_EQ(people[0].trials[0].choices[0].chosen, "y");
  EXPECT_TRUE(people[0].trials[0].ranking.empty());
  std::string bad = line;
  bad.replace(bad.find(R"("chosen":"y")"), 12, R"("chosen":"z")");
  try {
    parse_responses(bad, "r.jsonl");
    ADD_FAILURE() << "a choice of neither item must be refused";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("r.jsonl: line 1: trials[0].choices[0]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace percept::analysis

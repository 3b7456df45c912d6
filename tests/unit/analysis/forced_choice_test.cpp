// The forced-choice analysis: the exact binomial test against scipy.stats.binomtest
// (tests/fixtures/analysis/generate_forced_choice.py; 1e-9 relative, the same sum), and the
// kind's hook (study_server/src/study/kinds/forced_choice.cpp, reached through the registration
// percept-analysis makes): the per-pair counts, side bias and Case V scale of a small set of
// choices, and its report section.
#include <cmath>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "percept/analysis/binomial.hpp"
#include "percept/analysis/kind_analysis.hpp"
#include "percept/analysis/study.hpp"
#include "percept/server/task_kind.hpp"

namespace percept::analysis {
namespace {

// The forced-choice kind's hook, as `percept analyze` finds it.
const KindAnalysis& forced_choice_hook() {
  server::register_kind_analyses();
  for (const auto& hook : kind_analyses())
    if (hook.kind == "forced_choice") return hook;
  throw std::runtime_error("the forced_choice kind registered no analysis hook");
}

// A pair of a forced-choice trial as the export writes it.
void add_choice(Trial& t, const std::string& left, const std::string& right,
                const std::string& chosen) {
  t.fields["choices"].push_back({{"left", left}, {"right", right}, {"chosen", chosen}});
}

nlohmann::json forced_choice_summary(const std::vector<const Participant*>& participants) {
  return forced_choice_hook().summarise(
      {participants, [](const std::string& id) { return "label of " + id; }});
}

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
    t.type = "forced_choice";
    t.criterion = "flatness";
    const bool flip = j % 2 == 1;
    const auto pair = [&](std::string a, std::string b, const std::string& chosen) {
      if (flip) std::swap(a, b);
      add_choice(t, a, b, chosen);
    };
    pair("x", "y", "x");
    pair("y", "z", j == 3 ? "z" : "y");
    pair("x", "z", "x");
    people[j].trials.push_back(t);
    Trial ranking;
    ranking.task = "rank";
    ranking.type = "row_ranking";
    ranking.criterion = "flatness";
    ranking.position = 2;
    ranking.ranking = {{"x"}, {"y"}};
    people[j].trials.push_back(ranking);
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
  EXPECT_EQ(t["items"], (nlohmann::json{"x", "y", "z"}));
  EXPECT_EQ(t["labels"], (nlohmann::json{"label of x", "label of y", "label of z"}));
  EXPECT_TRUE(forced_choice_summary({}).is_null()) << "no choices: no results.json block";
}

// `n` completed judges with one forced-choice trial each (task "pairs"), whose choices
// `choose(trial, judge)` adds.
std::vector<Participant> judges(std::size_t n, const std::string& criterion,
                                const std::function<void(Trial&, std::size_t)>& choose) {
  std::vector<Participant> people(n);
  for (std::size_t j = 0; j < n; ++j) {
    people[j].id = "P" + std::to_string(j);
    people[j].status = "completed";
    Trial t;
    t.task = "pairs";
    t.type = "forced_choice";
    t.criterion = criterion;
    t.position = 1;
    choose(t, j);
    people[j].trials.push_back(t);
  }
  return people;
}

// Twelve judges of the pairs x–y, x–z and y–z: x beats y 10-2, x beats z 12-0, y beats z 7-5;
// the left item is chosen 9 times of 36 (2 + 0 + 2 + 5: a side bias).
std::vector<Participant> choices_only() {
  return judges(12, "temporal_coherence", [](Trial& t, std::size_t j) {
    // The right item is the one chosen, except where y beats z on the left (judges 0 and 1).
    add_choice(t, "y", "x", j < 10 ? "x" : "y");
    add_choice(t, "z", "x", "x");
    if (j < 2)
      add_choice(t, "y", "z", "y");
    else
      add_choice(t, "z", "y", j < 7 ? "y" : "z");
  });
}

// A study of forced choices only is analysed: its block, no ranking task, and the report shows
// the kind's numbers and no ranking section.
TEST(ForcedChoiceAnalysis, AStudyOfChoicesOnlyIsAnalysedAndReported) {
  forced_choice_hook();  // registers the hooks, as percept-analysis does
  const auto people = choices_only();
  std::map<std::string, ManifestItem> manifest;
  manifest["x"] = {"x", "Ours & co", "ours", "video", "", false};
  const auto results = analyze_study(people, manifest, {}, {});
  EXPECT_TRUE(results.tasks.empty());
  ASSERT_TRUE(results.kind_blocks.count("forced_choice"));
  const auto& t = results.kind_blocks.at("forced_choice")["tasks"][0];
  EXPECT_EQ(t["judges"], 12);
  EXPECT_EQ(t["labels"][0], "y");
  EXPECT_EQ(t["labels"][1], "Ours & co") << "the manifest's label";
  EXPECT_EQ(t["pairs"][0], (nlohmann::json{{"a", "x"},
                                           {"b", "y"},
                                           {"n", 12},
                                           {"a_chosen", 10},
                                           {"b_chosen", 2},
                                           {"p", binomial_two_sided_p(10, 12)}}));
  EXPECT_EQ(t["pairs"][2]["a_chosen"], 7);
  EXPECT_EQ(t["left"]["chosen"], 9);

  const std::string html = render_report_html(results);
  const auto has = [&html](const std::string& text) {
    EXPECT_NE(html.find(text), std::string::npos) << "the report lacks: " << text;
  };
  has("<h2>Forced choice: temporal coherence <small>(task pairs)</small></h2>");
  has("12 judges, 3 pairs, 36 choices");
  // The pair x–y: its label escaped, its counts, its share and its binomial p (bold, < 0.05).
  has("<tr><td>Ours &amp; co</td><td style=\"text-align:left\">y</td><td>12</td><td>10</td>"
      "<td>2</td><td>83.3 %</td><td><b>0.03857</b></td></tr>");
  // x–z 12-0: p = 2/4096.
  has("<td>12</td><td>0</td><td>100 %</td><td><b>0.0004883</b></td>");
  // The side bias: the left item 9 times of 36.
  has("<tr><td>36</td><td>9</td><td>25 %</td><td><b>" + html_number(binomial_two_sided_p(9, 36)) +
      "</b></td></tr>");
  // The Case V scale, first the item chosen most.
  has("<h3>Thurstone Case V scale from the pair counts</h3>");
  const auto& cv = t["case_v"];
  ASSERT_EQ(cv["items"][1], "x");
  has("<tr><td>Ours &amp; co</td><td>" + html_number(cv["scale_jod"][1]) + "</td><td>" +
      html_number(cv["scale_z"][1]) + "</td>");
  EXPECT_LT(html.find("Ours &amp; co</td><td>" + html_number(cv["scale_jod"][1])),
            html.find("<tr><td>y</td><td>" + html_number(cv["scale_jod"][0])))
      << "the scale lists the item chosen most first";
  for (const char* ranking : {"Concordance", "<h2>Methods</h2>", "ranking task", "Similarity"})
    EXPECT_EQ(html.find(ranking), std::string::npos) << "a ranking section: " << ranking;
}

// What `percept analyze` prints for the kind: a line per task after the ranking tasks' lines.
TEST(ForcedChoiceAnalysis, TheTextSummaryHasALinePerTask) {
  const KindAnalysis& hook = forced_choice_hook();
  ASSERT_TRUE(hook.text_summary);
  const auto results = analyze_study(choices_only(), {}, {}, {});
  EXPECT_EQ(hook.text_summary(results.kind_blocks.at("forced_choice")),
            "task pairs (forced choice): 12 judges, 3 pairs, 36 choices, 9 of them the left item "
            "(side bias p = " +
                html_number(binomial_two_sided_p(9, 36)) + ")\n");
}

// x beats y, y beats z and x beats z, each 8-4: by symmetry y sits at 0 on the scale, which
// the fit gives as rounding noise (about 1e-17); the report shows 0, not "2.016e-17".
TEST(ForcedChoiceAnalysis, TheMiddleOfASymmetricScaleReadsAsZero) {
  forced_choice_hook();
  const auto people = judges(12, "", [](Trial& t, std::size_t j) {
    const bool first_wins = j < 8;
    add_choice(t, "x", "y", first_wins ? "x" : "y");
    add_choice(t, "y", "z", first_wins ? "y" : "z");
    add_choice(t, "x", "z", first_wins ? "x" : "z");
  });
  const auto results = analyze_study(people, {}, {}, {});
  const auto& cv = results.kind_blocks.at("forced_choice")["tasks"][0]["case_v"];
  ASSERT_EQ(cv["items"][1], "y");
  EXPECT_LT(std::abs(cv["scale_jod"][1].get<double>()), 1e-9);
  const std::string html = render_report_html(results);
  EXPECT_NE(html.find("<tr><td>y</td><td>0</td><td>0</td>"), std::string::npos);
  EXPECT_EQ(html.find("e-1"), std::string::npos) << "no rounding noise is shown";
}

// The hook reads its own fields (the responses reader keeps them): a bad one names the file, line
// and JSON path.
TEST(ForcedChoiceAnalysis, BadChoicesFailNamingTheJsonPath) {
  forced_choice_hook();
  const auto error_of = [](const std::string& line) {
    try {
      analyze_study(parse_responses(line + "\n", "r.jsonl"), {}, {}, {});
      return std::string("(accepted)");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
  };
  const std::string head =
      R"({"participant":"P1","status":"completed","trials":[{"task":"c","type":"forced_choice")";
  EXPECT_EQ(error_of(head + "}]}"), "r.jsonl: line 1: trials[0].choices: missing");
  EXPECT_EQ(error_of(head + R"(,"choices":[{"left":"a","right":"b"}]}]})"),
            "r.jsonl: line 1: trials[0].choices[0].chosen: missing");
  EXPECT_EQ(error_of(head + R"(,"choices":[{"left":"a","right":"b","chosen":"c"}]}]})"),
            "r.jsonl: line 1: trials[0].choices[0].chosen: must be its left or right item");
  EXPECT_EQ(error_of(head + R"(,"choices":[{"left":"a","right":"b","chosen":"a"}]}]})"),
            "(accepted)");
}

// Without a trial of any kind the analysis says what it looked for.
TEST(ForcedChoiceAnalysis, NoTrialToAnalyseNamesWhatItReads) {
  forced_choice_hook();
  std::vector<Participant> people(1);
  people[0].status = "completed";
  try {
    analyze_study(people, {}, {}, {});
    ADD_FAILURE() << "nothing to analyse must be refused";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()),
              "the responses hold no ranking or forced_choice trial to analyse");
  }
}

// The responses reader keeps a forced choice's fields for the hook, with where they came from.
TEST(ForcedChoiceAnalysis, ResponsesKeepTheChoicesForTheHook) {
  const std::string line =
      R"({"participant":"P0001","status":"completed","trials":[{"task":"pairs","type":"forced_choice",)"
      R"("criterion":"flatness","choices":[{"left":"x","right":"y","chosen":"y"}]}]})";
  const auto people = parse_responses(line, "r.jsonl");
  ASSERT_EQ(people.size(), 1u);
  ASSERT_EQ(people[0].trials.size(), 1u);
  const Trial& t = people[0].trials[0];
  EXPECT_EQ(t.fields["choices"][0]["chosen"], "y");
  EXPECT_EQ(t.source, "r.jsonl: line 1");
  EXPECT_EQ(t.path, "trials[0]");
  EXPECT_TRUE(t.ranking.empty());
}

}  // namespace
}  // namespace percept::analysis

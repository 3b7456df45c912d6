// `percept stats`: the JSON keys (docs/analysis.md), exit codes and error sentences.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using percept::test::run_percept;

namespace {

class StatsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("percept-stats-" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  static json run_json(const std::vector<std::string>& args) {
    auto a = args;
    a.push_back("--json");
    const auto r = run_percept(a);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
  }
  fs::path dir_;
};

const char* ranks = "a,b,c,d\n1,2,3,4\n1,3,2,4\n2,1,3,3\n1,2,4,3\n";

}  // namespace

TEST_F(StatsCli, KendallWKeysAndValues) {
  const auto j = run_json({"stats", "kendall-w", file("r.csv", ranks)});
  for (const char* k : {"W", "chi2", "df", "p", "m", "n"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["m"], 4);
  EXPECT_EQ(j["n"], 4);
  EXPECT_EQ(j["df"], 3.0);
  // Rank sums 5, 8, 12.5, 14.5; S = 55.5, ΣT = 6.
  EXPECT_NEAR(j["W"].get<double>(), 12 * 55.5 / (16 * 60 - 4 * 6), 1e-15);
  const auto u = run_json({"stats", "kendall-w", file("r.csv", ranks), "--no-tie-correction"});
  EXPECT_NEAR(u["W"].get<double>(), 12 * 55.5 / (16 * 60), 1e-15);
}

// The ranking CSV is RFC 4180 (docs/formats.md "CSV"): an item name may hold a comma or a line
// break inside quotes, the file may start with a byte-order mark and end lines with CRLF. A
// line-by-line splitter reads the header below as one item and fails.
TEST_F(StatsCli, RankingCsvIsRfc4180) {
  const auto plain = run_json({"stats", "kendall-w", file("r.csv", ranks)});
  const auto quoted = run_json({"stats", "kendall-w",
                                file("q.csv",
                                     "\xEF\xBB\xBF\"item\none\",\"b, "
                                     "big\",c,d\r\n1,2,3,4\r\n1,3,2,4\r\n2,1,3,3\r\n1,2,4,3\r\n")});
  EXPECT_EQ(quoted["W"], plain["W"]);
  EXPECT_EQ(quoted["m"], 4);
  EXPECT_EQ(quoted["n"], 4);
}

TEST_F(StatsCli, ThurstoneThesisAndCaseV) {
  const auto t = run_json({"stats", "thurstone", file("r.csv", ranks), "--method", "thesis"});
  ASSERT_EQ(t["items"].size(), 4u);
  EXPECT_EQ(t["items"][0], "a");
  EXPECT_EQ(t["z"].size(), 4u);
  EXPECT_NEAR(t["p"][0].get<double>(), (4 - 1.25) / 3, 1e-15);
  const auto c = run_json({"stats", "thurstone", file("r.csv", ranks), "--method", "case-v",
                           "--bootstrap", "30", "--seed", "5"});
  for (const char* k : {"items", "scale", "ci_low", "ci_high"}) EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_EQ(c["ci_low"].size(), 4u);
  EXPECT_GT(c["scale"][0].get<double>(), c["scale"][3].get<double>());
  const auto again = run_json({"stats", "thurstone", file("r.csv", ranks), "--method", "case-v",
                               "--bootstrap", "30", "--seed", "5"});
  EXPECT_EQ(c.dump(), again.dump());
}

TEST_F(StatsCli, MannWhitneyAndWilcoxon) {
  const auto x = file("x.txt", "1 2 3 4 5\n6 7"), y = file("y.txt", "3,4,8,9,10,11,12.5");
  const auto m = run_json({"stats", "mann-whitney", x, y});
  for (const char* k : {"U", "p", "method"}) EXPECT_TRUE(m.contains(k)) << k;
  EXPECT_EQ(m["U"], 8.0);  // mid-ranks of x: 1 2 3.5 5.5 7 8 9 → R1 = 36, U1 = 36 − 28
  const auto e = run_json({"stats", "mann-whitney", x, y, "--method", "exact"});
  EXPECT_EQ(e["method"], "exact-ties");
  const auto g = run_json({"stats", "mann-whitney", x, y, "--alternative", "less", "--method",
                           "asymptotic", "--no-continuity"});
  EXPECT_EQ(g["method"], "asymptotic");
  EXPECT_LT(g["p"].get<double>(), 0.05);
  const auto w = run_json({"stats", "wilcoxon", x, y});
  for (const char* k : {"statistic", "p", "method"}) EXPECT_TRUE(w.contains(k)) << k;
}

TEST_F(StatsCli, ShapiroPearsonKendallTau) {
  const auto x = file("x.txt", "2.1 3.4 1.9 5.6 4.4 3.3 2.8 4.9");
  const auto y = file("y.txt", "1 2 1.5 4 3.5 2.5 2 3.9");
  const auto s = run_json({"stats", "shapiro", x});
  EXPECT_TRUE(s.contains("W"));
  EXPECT_TRUE(s.contains("p"));
  const auto p = run_json({"stats", "pearson", x, y});
  for (const char* k : {"r", "p", "slope", "intercept", "r2"}) EXPECT_TRUE(p.contains(k)) << k;
  EXPECT_NEAR(p["r2"].get<double>(), p["r"].get<double>() * p["r"].get<double>(), 1e-12);
  const auto t = run_json({"stats", "kendall-tau", x, y, "--method", "asymptotic"});
  EXPECT_TRUE(t.contains("tau"));
  EXPECT_TRUE(t.contains("p"));
}

TEST_F(StatsCli, ConstantPearsonIsNullWithWarning) {
  const auto j = run_json({"stats", "pearson", file("c.txt", "3 3 3 3"), file("y.txt", "1 2 3 4")});
  EXPECT_TRUE(j["r"].is_null());
  EXPECT_TRUE(j["p"].is_null());
  ASSERT_TRUE(j["warnings"].is_array());
  EXPECT_NE(j["warnings"][0].get<std::string>().find("constant"), std::string::npos);
}

TEST_F(StatsCli, BadInputNamesRowAndColumn) {
  struct Case {
    const char* text;
    const char* expect;
  };
  for (const Case& c : {Case{"a,b,c\n1,2,3\n1,,2\n", "row 3, column 2"},
                        Case{"a,b,c\n1,2,3\n1,nan,2\n", "row 3, column 2 (b) is NaN"},
                        Case{"a,b,c\n1,2,inf\n", "row 2, column 3 (c) is infinite"},
                        Case{"a,b,c\n1,2,3\n1,2\n", "row 3 has 2 cells"},
                        Case{"a,b,c\n1,x,3\n", "is not a number"}}) {
    const auto r = run_percept({"stats", "kendall-w", file("bad.csv", c.text)});
    EXPECT_EQ(r.exit_code, 1) << c.text;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
  const auto all_tied = run_percept({"stats", "kendall-w", file("t.csv", "a,b\n1,1\n2,2\n")});
  EXPECT_EQ(all_tied.exit_code, 1);
  EXPECT_NE(all_tied.err.find("every judge tied every item"), std::string::npos);
  const auto nan = run_percept({"stats", "shapiro", file("n.txt", "1 2 NaN 4")});
  EXPECT_EQ(nan.exit_code, 1);
  EXPECT_NE(nan.err.find("value 3"), std::string::npos) << nan.err;
  const auto small = run_percept({"stats", "shapiro", file("s.txt", "1 2")});
  EXPECT_NE(small.err.find("between 3 and 5000"), std::string::npos) << small.err;
}

TEST_F(StatsCli, UsageErrorsExitTwo) {
  const auto x = file("x.txt", "1 2 3");
  EXPECT_EQ(run_percept({"stats", "mann-whitney", x, x, "--alternative", "bigger"}).exit_code, 2);
  EXPECT_EQ(run_percept({"stats", "thurstone", file("r.csv", ranks), "--method", "x"}).exit_code,
            2);
  EXPECT_EQ(run_percept({"stats", "kendall-w"}).exit_code, 2);
  EXPECT_EQ(run_percept({"stats", "kendall-w", "--help"}).exit_code, 0);
}

TEST_F(StatsCli, PearsonAtExtremeMagnitudesGivesScipysValues) {
  // Issue #20: both exited 1 with Boost's "x argument is nan" / a students_t NaN.
  const auto a =
      run_json({"stats", "pearson",
                file("x.txt", "0.004434375 0.004756007 0.003911996 0.0038005 0.003409971"),
                file("y.txt", "2.48e-188 7.41e-181 4.09e-208 2.08e-223 2.66e-245")});
  EXPECT_NEAR(a["r"].get<double>(), 0.7272930540750452, 1e-9 * 0.73);
  EXPECT_NEAR(a["p"].get<double>(), 0.16378054295332006, 1e-9 * 0.17);
  const auto b = run_json({"stats", "pearson", file("x.txt", "2.3e200 4.5e200 6.7e200 8e200"),
                           file("y.txt", "1.2e199 5.5e200 3.3e201 1.0e200")});
  EXPECT_NEAR(b["r"].get<double>(), 0.35131233210328905, 1e-9 * 0.36);
  EXPECT_NEAR(b["p"].get<double>(), 0.6486876678967111, 1e-9 * 0.65);
  // scipy's confidence_interval() of the second case (Fisher z, n = 4).
  EXPECT_NEAR(b["ci_low"].get<double>(), -0.9206116859514263, 1e-9);
  EXPECT_NEAR(b["ci_high"].get<double>(), 0.981129230026049, 1e-9);
  // A line beyond double precision: null with a warning, never a library message.
  const auto c = run_percept({"stats", "pearson", "--json", file("x.txt", "1e-300 2e-300 4e-300"),
                              file("y.txt", "1e300 3e300 2e300")});
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.err.find("boost"), std::string::npos) << c.err;
  EXPECT_TRUE(json::parse(c.out)["slope"].is_null());
}

TEST_F(StatsCli, CorrelationOptions) {
  const auto x = file("x.txt", "2.1 3.4 1.9 5.6 4.4 3.3 2.8 4.9");
  const auto y = file("y.txt", "1 2 1.5 4 3.5 2.5 2 3.9");
  const auto two = run_json({"stats", "pearson", x, y});
  const auto greater =
      run_json({"stats", "pearson", x, y, "--alternative", "greater", "--confidence", "0.9"});
  EXPECT_NEAR(greater["p"].get<double>(), two["p"].get<double>() / 2, 1e-15);
  EXPECT_EQ(greater["ci_high"], 1.0);
  EXPECT_EQ(greater["alternative"], "greater");
  const auto tc = run_json(
      {"stats", "kendall-tau", x, y, "--variant", "c", "--alternative", "less", "--continuity"});
  EXPECT_EQ(tc["variant"], "c");
  EXPECT_GT(tc["p"].get<double>(), 0.5);  // the association is positive
  const auto distinct = file("d.txt", "1 2 1.5 4 3.5 2.5 2.2 3.9");
  const auto s =
      run_json({"stats", "spearman", x, distinct, "--method", "exact", "--alternative", "greater"});
  EXPECT_EQ(s["method"], "exact");
  EXPECT_LT(s["p"].get<double>(), 0.05);
  const auto tied = run_percept({"stats", "spearman", y, y, "--method", "exact"});
  EXPECT_EQ(tied.exit_code, 1);
  EXPECT_NE(tied.err.find("ties"), std::string::npos) << tied.err;
  EXPECT_EQ(run_percept({"stats", "kendall-tau", x, y, "--variant", "a"}).exit_code, 2);
  const auto z = run_json({"stats", "wilcoxon", file("a.txt", "1 2 3 4 5 6 7 8 9 10 11"),
                           file("b.txt", "1 3 2 6 4 9 9 3 12 15 16"), "--zero-method", "zsplit"});
  EXPECT_EQ(z["zero_method"], "zsplit");
  EXPECT_EQ(run_percept({"stats", "wilcoxon", x, y, "--zero-method", "none"}).exit_code, 2);
}

TEST_F(StatsCli, PlackettLuceContract) {
  // PlackettLuce's test-ties R2: ties of orders 2 and 4, none of order 3; empty cell = unranked.
  const auto r2 = file("r2.csv",
                       "apple,banana,orange,pear\n1,2,,\n4,1,2,3\n2,1,1,0\n1,2,3,0\n2,1,3,0\n"
                       "1,0,3,2\n1,1,1,1\n");
  const auto j = run_json({"stats", "plackett-luce", r2, "--npseudo", "0"});
  for (const char* k : {"items", "log_worth", "tie", "tie_orders", "loglik", "iterations", "qse"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["items"][2], "orange");
  EXPECT_EQ(j["log_worth"][0], 0.0);
  EXPECT_EQ(j["tie_orders"], json::array({2, 4}));
  EXPECT_EQ(j["tie"].size(), 2u);
  EXPECT_NEAR(j["log_worth"][1].get<double>(), 0.49970579, 1e-7);  // the scipy fit's value
  EXPECT_GT(j["iterations"].get<int>(), 0);
  // Disconnected: a refusal with --npseudo 0, finite worths and null (not NaN) qse with it.
  const auto d = file("d.csv", "a,b,c,d\n1,2,0,0\n2,1,0,0\n0,0,1,2\n0,0,2,1\n");
  const auto refused = run_percept({"stats", "plackett-luce", d, "--npseudo", "0"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("not connect every item"), std::string::npos) << refused.err;
  const auto r = run_percept({"stats", "plackett-luce", d, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto pj = json::parse(r.out);  // NaN would not parse
  for (const auto& v : pj["log_worth"]) EXPECT_TRUE(v.is_number()) << r.out;
  EXPECT_TRUE(pj["qse"][1].is_null());
  EXPECT_TRUE(pj["warnings"].is_array());
}

TEST_F(StatsCli, PlanFromAssumedScaleOrPilotIsReproducibleAndRefusesNonsense) {
  const std::vector<std::string> args{
      "plan", "--items", "4", "--spacing", "0.8", "--judges", "10,20:40:20", "--simulations", "60"};
  auto a = run_json(args), b = run_json(args);
  ASSERT_EQ(a["rows"].size(), 3u);  // 10, 20, 40
  EXPECT_EQ(a["rows"][2]["judges"], 40);
  a.erase("seconds");
  b.erase("seconds");
  EXPECT_EQ(a, b);  // the same seed, the same numbers
  EXPECT_EQ(a["adjacent_pairs"].size(), 3u);
  EXPECT_EQ(a["options"]["holm"], true);
  EXPECT_GT(a["rows"][2]["separated"][0].get<double>(), a["rows"][0]["separated"][0].get<double>());

  // A pilot: its Case V scale becomes the truth, its tied columns the tie model.
  const auto p = run_json({"plan", "--pilot", file("pilot.csv", ranks), "--judges", "12",
                           "--simulations", "40", "--test", "rank-sum"});
  EXPECT_EQ(p["design"]["source"], "pilot");
  EXPECT_EQ(p["design"]["max_tie"], 2);  // judge 3 tied c and d
  EXPECT_GT(p["design"]["tie_threshold"].get<double>(), 0.0);
  EXPECT_EQ(p["order"][0], "a");

  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"plan", "--judges", "10"},                                       // no design
           {"plan", "--items", "4", "--spacing", "1", "--judges", "1:x"},    // bad counts
           {"plan", "--items", "4", "--spacing", "1", "--test", "t"},        // unknown test
           {"plan", "--items", "4", "--spacing", "1", "--max-tie", "2"}}) {  // no threshold
    const auto r = run_percept(bad);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("percept: "), std::string::npos) << r.err;
  }
  const auto r = run_percept({"plan", "--items", "4", "--spacing", "1", "--judges", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("every participant count must be ≥ 2"), std::string::npos) << r.err;
}

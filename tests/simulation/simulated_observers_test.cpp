// Simulated Thurstonian observers answer a served study through the HTTP API of a real
// `percept serve` process; `percept export` and `percept analyze` (or the library, for many
// panels) must recover what was put in: the latent scale, the expected Kendall's W, and under
// the null the nominal rejection rate of the paired signed-rank test.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "calibration.hpp"
#include "observer.hpp"
#include "percept/analysis/correlation.hpp"
#include "percept/analysis/responses.hpp"
#include "process.hpp"
#include "served_study.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace percept::sim;

namespace {

fs::path fresh_dir(const std::string& name) {
  std::random_device rd;
  const fs::path p =
      fs::temp_directory_path() / ("percept-sim-" + name + "-" + std::to_string(rd()));
  fs::create_directories(p);
  return p;
}

// Latent values of the three tasks: irregular spacing, as a real scale would have.
const std::vector<double> mu_s1 = {-1.4, -0.9, -0.8, -0.3, 0.0, 0.1, 0.5, 0.6, 1.0, 1.5};
const std::vector<double> mu_s2 = {0.9, -1.2, 0.3, -0.4, 1.3, -0.1, 0.6, -0.7, 0.0, 1.6};
const std::vector<double> mu_r = {-1.0, -0.5, 0.0, 0.2, 0.6, 1.1};
const char* methods[] = {"shower_door", "texture_mapping", "dynamic_2d",
                         "advection",   "solid_texture",   "npr_gabor"};

std::map<std::string, ObserverModel> scale_models(double sigma, double tie) {
  std::map<std::string, ObserverModel> m;
  for (int i = 0; i < 10; ++i) {
    m["S1"].latent["S1-t" + std::to_string(i)] = mu_s1[i];
    m["S2"].latent["S2-t" + std::to_string(i)] = mu_s2[i];
  }
  for (int i = 0; i < 6; ++i) m["R"].latent[std::string("R-") + methods[i]] = mu_r[i];
  for (auto& [task, model] : m) {
    model.sigma = sigma;
    model.tie_threshold = task == "R" ? 0.0 : tie;
  }
  return m;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(ObserverModel, TiesRespectTheColumnLimitAndStrictTasksNeverTie) {
  ObserverModel model;
  model.sigma = 0;  // every item at 0: all within the threshold
  model.tie_threshold = 0.5;
  std::mt19937_64 rng(3);
  const std::vector<std::string> items = {"a", "b", "c", "d", "e", "f", "g"};
  const Ranking r = rank_items(items, model, 3, rng);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].size(), 3u);
  EXPECT_EQ(r[1].size(), 3u);
  EXPECT_EQ(r[2].size(), 1u);
  EXPECT_EQ(rank_items(items, model, 1, rng).size(), items.size());
}

TEST(ObserverModel, ExactExpectedWMatchesAMonteCarloOfTheSameModel) {
  const auto models = scale_models(1.0, 0.0);
  std::vector<std::string> ids;
  for (const auto& [id, mu] : models.at("R").latent) ids.push_back(id);
  std::vector<double> mu;
  for (const auto& id : ids) mu.push_back(models.at("R").latent.at(id));
  const double exact = expected_kendall_w_strict(mu, 1.0, 50);
  const auto mc = monte_carlo_kendall_w(ids, models.at("R"), 1, 50, 4000, 11);
  // 4000 panels: the Monte Carlo mean has a standard error of sd/√4000.
  EXPECT_NEAR(mc.mean, exact, 4 * mc.sd / std::sqrt(4000.0)) << "sd " << mc.sd;
  // All μ equal: E W = 1/m exactly.
  EXPECT_NEAR(expected_kendall_w_strict(std::vector<double>(6, 0.0), 1.0, 50), 1.0 / 50, 1e-15);
}

// 50 observers through serve → export → `percept analyze`: the thesis z and Case V scales
// correlate with the latent μ at r ≥ 0.98, and each task's W is within 3.5 standard deviations
// (of W over panels of 50, from a Monte Carlo of the same model) of its expectation.
TEST(SimulatedObservers, RecoverTheLatentScaleThroughTheWholePipeline) {
  const fs::path work = fresh_dir("scale");
  // σ = 0.6 gives W ≈ 0.6–0.7, the concordance of the thesis (Table 10.1); there r ≥ 0.98 holds
  // in about 98 % of panels of 50 for the six-item task and in all for the ten-item ones
  // (bench/study/null_calibration); at σ = 1 only in about 67 % and 90 %.
  const double sigma = 0.6, tie = 0.2;
  const auto models = scale_models(sigma, tie);
  {
    ServedStudy study(work);
    RunOptions o;
    o.observers = 50;
    o.seed = 7;
    const auto stats = study.run_observers(models, o);
    EXPECT_EQ(stats.answers, 50u * 5);
    const fs::path responses = study.export_responses();
    study.stop();
    // Nothing in the export can pass for a real participant.
    const auto participants = percept::analysis::read_responses(responses.string());
    ASSERT_EQ(participants.size(), 50u);
    // The export holds exactly the rankings the observers sent, tied groups included.
    for (const auto& p : participants) {
      ASSERT_TRUE(stats.submitted.count(p.id)) << p.id;
      ASSERT_EQ(p.trials.size(), 3u);
      for (const auto& t : p.trials) EXPECT_EQ(t.ranking, stats.submitted.at(p.id).at(t.task));
    }
    std::istringstream lines(slurp(responses));
    for (std::string line; std::getline(lines, line);) {
      const json p = json::parse(line);
      EXPECT_EQ(p["study_id"], "simulated-observers");
      EXPECT_EQ(p["recruitment"]["SIMULATED_OBSERVER"], "thurstone");
    }
    const auto r =
        percept::test::run_percept({"analyze", responses.string(), "--out", (work / "out").string(),
                                    "--manifest", study.manifest().string(), "--bootstrap", "50"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const json res = json::parse(slurp(work / "out" / "results.json"));
  ASSERT_EQ(res["tasks"].size(), 3u);
  // The analysis and its report say that these are simulated observers.
  EXPECT_EQ(res["participants"]["simulated"], 50);
  EXPECT_EQ(res["study_ids"], json::array({"simulated-observers"}));
  EXPECT_NE(slurp(work / "out" / "report.html").find("class=\"simulated\""), std::string::npos);
  for (const auto& t : res["tasks"]) {
    const std::string task = t["task"].get<std::string>();
    SCOPED_TRACE(task);
    const auto& model = models.at(task);
    std::vector<double> mu, z, cv;
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < t["items"].size(); ++i) {
      ids.push_back(t["items"][i].get<std::string>());
      mu.push_back(model.latent.at(ids.back()));
      z.push_back(t["thesis"]["z"][i].get<double>());
      cv.push_back(t["case_v"]["scale_z"][i].get<double>());
    }
    EXPECT_EQ(t["judges"], 50);
    EXPECT_GE(percept::analysis::pearson(mu, z).r, 0.98);
    EXPECT_GE(percept::analysis::pearson(mu, cv).r, 0.98);
    const std::size_t k = task == "R" ? 1 : 3;
    const auto w = monte_carlo_kendall_w(ids, model, k, 50, 1500, 5);
    const double expected = task == "R" ? expected_kendall_w_strict(mu, sigma, 50) : w.mean;
    EXPECT_NEAR(t["kendall_w"]["merged"]["W"].get<double>(), expected, 3.5 * w.sd)
        << "expected " << expected << ", sd " << w.sd;
    if (task == "R") {
      // Strict rankings: Case V recovers the unit too, q_i − q_j = (μ_i − μ_j)/(σ√2), shrunk a
      // little by its prior (0.5 virtual tied comparisons per pair pull the nearly unanimous
      // pairs in: 0.89 of the unit with this seed).
      const double unit = 1 / (sigma * std::sqrt(2.0));
      const double slope = percept::analysis::pearson(mu, cv).slope;
      EXPECT_GT(slope, 0.8 * unit);
      EXPECT_LT(slope, 1.02 * unit);
    }
  }
  fs::remove_all(work);
}

// Under the null (all μ equal) the paired signed-rank test rejects at α = 0.05 close to 5 % of the
// pairs, and the mean W over panels is 1/m (exact for any tie pattern: E[12 S] = m(n³−n) − ΣT).
TEST(SimulatedObservers, NullStudiesAreCalibrated) {
  const fs::path work = fresh_dir("null");
  const std::size_t panels = 24, m = 50;
  std::map<std::string, ObserverModel> models;
  for (const char* task : {"S1", "S2"}) models[task].tie_threshold = 0.2;
  models["R"] = ObserverModel{};
  std::vector<PanelResult> results;
  {
    ServedStudy study(work);
    RunOptions o;
    o.observers = panels * m;
    o.seed = 21;
    o.tag = "thurstone-null";
    study.run_observers(models, o);
    const auto participants = percept::analysis::read_responses(study.export_responses().string());
    study.stop();
    results = analyse_panels(participants,
                             percept::analysis::read_manifest(study.manifest().string()), m);
  }
  ASSERT_EQ(results.size(), panels);
  const Rate sr = rejection_rate(results, Count::signed_rank);
  const Rate rs = rejection_rate(results, Count::rank_sum);
  std::printf("null: signed-rank %zu/%zu = %.4f (panel se %.4f), rank-sum %zu/%zu = %.4f\n", sr.k,
              sr.n, sr.rate, sr.panel_se, rs.k, rs.n, rs.rate);
  // 24 panels × 105 pairs: the rate's panel-level standard error is about 0.5 %.
  EXPECT_NEAR(sr.rate, 0.05, std::max(0.012, 4 * sr.panel_se));
  for (const char* task : {"S1", "S2", "R"}) {
    std::vector<double> w;
    for (const auto& p : results) w.push_back(p.W.at(task));
    const double mean = std::accumulate(w.begin(), w.end(), 0.0) / static_cast<double>(w.size());
    double ss = 0;
    for (double v : w) ss += (v - mean) * (v - mean);
    const double se =
        std::sqrt(ss / static_cast<double>(w.size() - 1) / static_cast<double>(w.size()));
    EXPECT_NEAR(mean, 1.0 / m, 4 * se) << task;
  }
  fs::remove_all(work);
}

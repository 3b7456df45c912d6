// The study server's dashboard and `percept analyze` count the same participants the same way:
// on one database with completed, active, abandoned participants and one who failed a catch
// trial, the dashboard's `completed` Kendall W equals the report's (default: completed, no
// failed catch) to the last bit, over the same number of judges; its live W counts the active
// participants too, and says so; each task says which sign of z is better.
#include <filesystem>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "api/dashboard_stats.hpp"
#include "percept/analysis/responses.hpp"
#include "percept/analysis/study.hpp"
#include "percept/server/assignment.hpp"
#include "percept/server/export.hpp"
#include "percept/server/kinds/ranking.hpp"
#include "percept/server/sqlite_store.hpp"
#include "percept/server/study.hpp"

namespace fs = std::filesystem;
using namespace percept;

namespace {

server::Study make_study() {
  server::Study s;
  s.id = "agreement";
  for (const char* id : {"coherence", "continuity"}) {
    server::Task t;
    t.id = id;
    t.kind = &server::task_kind("row_ranking");
    t.criterion = id;
    t.items = {std::string(id) + "-a", std::string(id) + "-b", std::string(id) + "-c",
               std::string(id) + "-d", std::string(id) + "-e"};
    t.spec = server::RankingSpec{.end_first = {{"en", "most coherent"}, {"fr", "le plus cohérent"}},
                                 .end_last = {{"en", "least coherent"}}};
    s.tasks.push_back(t);
  }
  s.conditions.push_back({"only", {"coherence", "continuity"}});
  return s;
}

// A ranking that mostly follows the items' order, with noise and sometimes a tie.
nlohmann::json ranking(const server::Task& t, std::mt19937_64& rng) {
  std::vector<std::pair<double, std::string>> x;
  std::normal_distribution<double> noise(0, 1.2);
  for (std::size_t i = 0; i < t.items.size(); ++i)
    x.emplace_back(-static_cast<double>(i) + noise(rng), t.items[i]);
  std::sort(x.rbegin(), x.rend());
  nlohmann::json groups = nlohmann::json::array();
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (k > 0 && x[k - 1].first - x[k].first < 0.15)
      groups.back().push_back(x[k].second);
    else
      groups.push_back({x[k].second});
  }
  return groups;
}

}  // namespace

TEST(DashboardAgreement, DashboardAndReportGiveTheSameWOnTheSameCompletedParticipants) {
  const fs::path dir =
      fs::temp_directory_path() / ("percept-agreement-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const server::Study study = make_study();
  std::size_t active = 0;
  {
    server::SqliteStore db(dir / "db.sqlite");
    const auto policy = server::balanced_assignment(study);
    std::mt19937_64 rng(5);
    // 14 completed, 3 active (first task only), 2 abandoned, 1 completed with a failed catch.
    for (int k = 0; k < 20; ++k) {
      server::NewSession session;
      session.token_hash = "token-" + std::to_string(k);
      session.study_id = study.id;
      session.language = "en";
      const auto p = *db.start_session(session, policy).participant;
      const bool partial = k >= 14 && k < 19, failed = k == 19;
      for (int pos = 0; pos < 2; ++pos) {
        if (partial && pos == 1) break;
        const auto& task = study.task(p.assignment["task_order"][pos].get<std::string>());
        server::StoredTrial t;
        t.trial_id = "t" + std::to_string(k) + "-" + std::to_string(pos);
        t.position = pos + 1;
        t.task = task.id;
        t.type = "row_ranking";
        t.criterion = task.criterion;
        t.answer = ranking(task, rng);
        t.client_duration_ms = 1000;
        t.task_info = {{"ends", {{"first", "most coherent"}, {"last", "least coherent"}}}};
        if (failed && pos == 0) t.task_info["catch"] = {{"passed", false}};
        ASSERT_EQ(db.submit(p.id, t, pos == 1), server::SubmitOutcome::stored);
      }
      if (k >= 17 && k < 19) db.set_status(p.id, "abandoned");
    }
    active = 3;
    const auto summary = server::dashboard_summary(study, db);
    std::ostringstream exported;
    ASSERT_EQ(server::export_responses(db, server::ExportFormat::json, exported), 20u);
    const auto participants = analysis::parse_responses(exported.str(), "export");
    const auto results = analysis::analyze_study(participants, {}, {}, [] {
      analysis::StudyOptions o;
      o.bootstrap = 0;
      o.power_simulations = 0;
      return o;
    }());
    EXPECT_EQ(results.participants.included, 14u);
    EXPECT_EQ(summary["completed_failed_catch"], 1);
    for (const auto& t : summary["tasks"]) {
      const percept::formats::results::Task* report = nullptr;
      for (const auto& r : results.tasks)
        if (r.task == t["task"]) report = &r;
      ASSERT_NE(report, nullptr) << t["task"];
      const auto& merged = report->kendall_w;
      ASSERT_TRUE(t["completed"].contains("W")) << t;
      ASSERT_FALSE(merged.error) << t["task"];
      EXPECT_EQ(t["completed"]["W"].get<double>(), merged.W) << t["task"];
      EXPECT_EQ(t["completed"]["m"], merged.m);
      EXPECT_EQ(t["completed"]["m"], 14);
      EXPECT_EQ(t["completed"]["counted"], "completed, no failed catch trial");
      // Live: the completed ones, the one who failed the catch trial, and the active ones who
      // answered this task; the W differs from the report's, and the dashboard says why.
      EXPECT_EQ(t["kendall_w"]["counted"], "active and completed");
      EXPECT_GT(t["kendall_w"]["m"].get<std::size_t>(), 14u);
      EXPECT_LE(t["kendall_w"]["m"].get<std::size_t>(), 15 + active);
      EXPECT_NE(t["kendall_w"]["W"].get<double>(), merged.W);
      EXPECT_EQ(t["direction"]["positive_z"], "ranked first");
      EXPECT_EQ(t["direction"]["first"], "most coherent");
      EXPECT_EQ(t["direction"]["last"], "least coherent");
      EXPECT_EQ(t["criterion"], t["task"]) << "the ranking kind gives the dashboard its words";
      // The same z-scores as the report on the completed set.
      for (std::size_t i = 0; i < t["completed"]["z_scores"].size(); ++i) {
        const auto& z = t["completed"]["z_scores"][i];
        const auto& items = report->items;
        const auto at =
            std::find(items.begin(), items.end(), z["item"].get<std::string>()) - items.begin();
        ASSERT_LT(at, static_cast<std::ptrdiff_t>(items.size())) << z["item"];
        EXPECT_NEAR(z["z"].get<double>(),
                    report->scale.value().thesis.z[static_cast<std::size_t>(at)], 1e-12);
      }
    }
  }
  fs::remove_all(dir);
}

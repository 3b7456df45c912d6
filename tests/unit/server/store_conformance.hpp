#pragma once
// The storage conformance suite: what every percept::server::Store must do (docs/study-server.md
// "Storage"). A store's test file includes this header and instantiates the suite with its
// factory:
//
//   INSTANTIATE_TEST_SUITE_P(Sqlite, StoreConformance, ::testing::Values(sqlite_factory()),
//                            percept::test::StoreConformanceName);
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "percept/server/assignment.hpp"
#include "percept/server/export.hpp"
#include "percept/server/kinds/criteria_form.hpp"
#include "percept/server/store.hpp"
#include "percept/server/study.hpp"

namespace percept::test {

struct StoreFactory {
  std::string name;
  // A new, empty database (a file path, a URL); called once per test.
  std::function<std::string()> fresh;
  // Opens the store at a location `fresh` made; called again to reopen, or twice at once for two
  // front ends on one database.
  std::function<std::unique_ptr<server::Store>(const std::string& location)> open;
  // Removes what `fresh` made.
  std::function<void(const std::string& location)> remove = [](const std::string&) {};
};

// GoogleTest prints a parameter in the test's listed name: the store's name, not its bytes.
inline void PrintTo(const StoreFactory& factory, std::ostream* out) { *out << factory.name; }

// "p" + 7 (GCC 12 warns falsely, -Wrestrict, on operator+ with a temporary).
inline std::string numbered(const char* prefix, int i) {
  std::string s = prefix;
  return s.append(std::to_string(i));
}

inline std::string StoreConformanceName(const ::testing::TestParamInfo<StoreFactory>& info) {
  return info.param.name;
}

class StoreConformance : public ::testing::TestWithParam<StoreFactory> {
 protected:
  void SetUp() override {
    location = GetParam().fresh();
    store = GetParam().open(location);
  }
  void TearDown() override {
    store.reset();
    GetParam().remove(location);
  }

  static server::Study study() {
    server::Study s;
    s.id = "conformance";
    server::Task a;
    a.id = "S1";
    a.kind = &server::task_kind("column_ranking");
    a.criterion = "distortion";
    a.items = {"a1", "a2", "a3", "a4"};
    server::Task b = a;
    b.id = "S2";
    b.items = {"b1", "b2", "b3", "b4"};
    server::Task c;
    c.id = "criteria-S2";
    c.kind = &server::task_kind("criteria_form");
    c.spec = server::CriteriaFormSpec{.criteria_for = "S2"};
    c.items = b.items;
    s.tasks = {a, b, c};
    s.conditions = {{"S1-S2", {"S1", "S2", "criteria-S2"}}, {"S2-S1", {"S2", "S1"}}};
    return s;
  }

  server::SessionStart start(server::Store& db, const std::string& token,
                             const std::string& recruitment_id = "", std::int64_t now = 0,
                             std::int64_t stale_before = 0, std::int64_t cap = 0) {
    server::NewSession s;
    s.token_hash = token;
    s.study_id = the_study.id;
    s.language = "en";
    s.recruitment = {{"PROLIFIC_PID", recruitment_id}};
    s.environment = {{"viewport", {1366, 768}}};
    s.recruitment_id = recruitment_id;
    s.now_ms = now ? now : server::now_ms();
    s.stale_before_ms = stale_before;
    return db.start_session(s, server::balanced_assignment(the_study, cap));
  }
  server::Participant participant(const std::string& token) {
    auto start_result = start(*store, token);
    EXPECT_EQ(start_result.kind, server::SessionStart::Kind::created);
    return *start_result.participant;
  }

  static server::StoredTrial trial(const std::string& id, int position) {
    server::StoredTrial t;
    t.trial_id = id;
    t.position = position;
    t.task = position == 1 ? "S1" : "S2";
    t.type = "column_ranking";
    t.criterion = "distortion";
    t.answer = nlohmann::json::parse(R"([["a2"], ["a1", "a3"], ["a4"]])");
    t.client_duration_ms = 1234.5;
    t.client = {{"display", {{"layout", "columns"}}}, {"first_move_ms", 12}};
    t.task_info = {{"practice", false}, {"ends", {{"first", "least"}, {"last", "most"}}}};
    return t;
  }

  // Conditions of the participants that count (completed, or active and not stale).
  std::map<std::string, int> counting(std::int64_t stale_before = 0) {
    std::map<std::string, int> n;
    store->for_each_participant([&](const server::Participant& p) {
      if (p.status == "completed" || (p.status == "active" && p.last_seen_ms >= stale_before))
        ++n[p.condition];
    });
    return n;
  }

  const server::Study the_study = study();
  std::string location;
  std::unique_ptr<server::Store> store;
};

using server::SessionStart;
using server::SubmitOutcome;

TEST_P(StoreConformance, AnswersMetaAndSessionsSurviveAReopen) {
  const auto p = participant("token-a");
  EXPECT_EQ(store->submit(p.id, trial("trial-0001", 1), false), SubmitOutcome::stored);
  EXPECT_EQ(store->submit(p.id, trial("trial-0002", 2), true), SubmitOutcome::stored);
  store->set_meta("k", "v");
  store.reset();
  store = GetParam().open(location);
  const auto again = store->find_participant("token-a");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id, p.id);
  EXPECT_EQ(again->status, "completed");
  EXPECT_FALSE(again->finished_at.empty());
  EXPECT_EQ(again->answered, 2);
  EXPECT_EQ(again->assignment, p.assignment);
  EXPECT_EQ(again->environment, p.environment);
  EXPECT_EQ(store->meta("k"), "v");
  EXPECT_FALSE(store->meta("missing"));
  EXPECT_EQ(store->count_trials(), 2);
}

TEST_P(StoreConformance, RetriesAreIdempotent) {
  const auto p = participant("token-a");
  EXPECT_EQ(store->submit(p.id, trial("trial-0001", 1), false), SubmitOutcome::stored);
  auto changed = trial("trial-0001", 1);
  changed.answer = nlohmann::json::parse(R"([["a1"], ["a2"], ["a3"], ["a4"]])");
  EXPECT_EQ(store->submit(p.id, changed, false), SubmitOutcome::duplicate);
  EXPECT_EQ(store->count_trials(), 1);
  const auto stored = store->trials(p.id);
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].answer, trial("x", 1).answer);  // the first answer stays
}

TEST_P(StoreConformance, ConflictsAreRefused) {
  const auto a = participant("token-a");
  const auto b = participant("token-b");
  EXPECT_EQ(store->submit(a.id, trial("trial-0001", 1), false), SubmitOutcome::stored);
  EXPECT_EQ(store->submit(a.id, trial("trial-0002", 1), false), SubmitOutcome::conflict);
  EXPECT_EQ(store->submit(b.id, trial("trial-0001", 1), false), SubmitOutcome::conflict);
  EXPECT_EQ(store->submit(a.id, trial("trial-0001", 2), false), SubmitOutcome::conflict);
  EXPECT_EQ(store->count_trials(), 1);
  EXPECT_EQ(store->find_participant("token-b")->answered, 0);
}

TEST_P(StoreConformance, OutOfOrderAnswersAreRefused) {
  const auto p = participant("token-a");
  EXPECT_EQ(store->submit(p.id, trial("trial-0002", 2), false), SubmitOutcome::out_of_order);
  EXPECT_EQ(store->count_trials(), 0);
  EXPECT_EQ(store->submit(p.id, trial("trial-0001", 1), false), SubmitOutcome::stored);
  EXPECT_EQ(store->submit(p.id, trial("trial-0002", 2), false), SubmitOutcome::stored);
  EXPECT_EQ(store->find_participant("token-a")->status, "active");
}

// Checked in the answer's transaction: a front end that caches participants cannot store an
// answer of one that the researcher (on any front end) has abandoned.
TEST_P(StoreConformance, AnAbandonedParticipantCannotAnswer) {
  const auto p = participant("token-a");
  EXPECT_EQ(store->submit(p.id, trial("trial-0001", 1), false), SubmitOutcome::stored);
  EXPECT_TRUE(store->set_status(p.id, "abandoned", true));
  EXPECT_EQ(store->submit(p.id, trial("trial-0002", 2), false), SubmitOutcome::abandoned);
  EXPECT_EQ(store->count_trials(), 1);
  EXPECT_TRUE(store->set_status(p.id, "active", true));  // back: answers again
  EXPECT_EQ(store->submit(p.id, trial("trial-0002", 2), false), SubmitOutcome::stored);
}

TEST_P(StoreConformance, CompletionIsInTheAnswersTransaction) {
  const auto p = participant("token-a");
  EXPECT_EQ(store->submit(p.id, trial("trial-0001", 1), true), SubmitOutcome::stored);
  const auto done = store->find_participant("token-a");
  EXPECT_EQ(done->status, "completed");
  EXPECT_EQ(done->answered, 1);
  // A completed participant cannot be set back; an unfinished one can be abandoned.
  EXPECT_FALSE(store->set_status(p.id, "abandoned", /*only_unfinished=*/true));
  const auto other = participant("token-b");
  EXPECT_TRUE(store->set_status(other.id, "abandoned", true));
  EXPECT_EQ(store->find_participant("token-b")->status, "abandoned");
  EXPECT_FALSE(store->set_status(999999, "abandoned", true));
}

TEST_P(StoreConformance, BalanceCountsCompletedAndActiveButNotAbandonedOrStale) {
  std::map<std::string, int> n;
  std::vector<server::Participant> ps;
  for (int i = 0; i < 10; ++i) {
    ps.push_back(participant(numbered("t", i)));
    ++n[ps.back().condition];
  }
  EXPECT_EQ(n["S1-S2"], 5);
  EXPECT_EQ(n["S2-S1"], 5);
  // Two of S1-S2 abandoned: the next two go to S1-S2.
  int abandoned = 0;
  for (const auto& p : ps)
    if (p.condition == "S1-S2" && abandoned < 2) abandoned += store->set_status(p.id, "abandoned");
  EXPECT_EQ(participant("t-a").condition, "S1-S2");
  EXPECT_EQ(participant("t-b").condition, "S1-S2");
  // Three more, last seen long ago (S1-S2, S2-S1, S1-S2: 7 and 6 if they counted).
  const std::int64_t now = server::now_ms();
  std::vector<server::Participant> old;
  for (int i = 0; i < 3; ++i)
    old.push_back(*start(*store, numbered("old", i), "", 1000).participant);
  EXPECT_EQ(old[1].condition, "S2-S1");
  // With a threshold after that they are stale: 5 and 5 count, the tie goes to the first.
  EXPECT_EQ(start(*store, "new0", "", now, now - 60000).participant->condition, "S1-S2");
  EXPECT_EQ(start(*store, "new1", "", now, now - 60000).participant->condition, "S2-S1");
  // A stale participant who answers counts again (last seen is the commit time).
  EXPECT_EQ(store->submit(old[0].id, trial("trial-old-1", 1), false), SubmitOutcome::stored);
  EXPECT_GE(store->find_participant("old0")->last_seen_ms, now);
  EXPECT_EQ(counting(now - 60000).at("S1-S2"), 7);
  EXPECT_EQ(counting(now - 60000).at("S2-S1"), 6);
}

TEST_P(StoreConformance, TwoFrontEndsOnOneDatabaseKeepTheBalance) {
  auto second = GetParam().open(location);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      server::Store& db = t % 2 ? *second : *store;
      for (int i = 0; i < 15; ++i) start(db, numbered("fe", t) + numbered("-", i));
    });
  for (auto& t : threads) t.join();
  const auto n = counting();
  EXPECT_EQ(n.at("S1-S2") + n.at("S2-S1"), 60);
  // Balanced at every step, in id (commit) order: a count read outside the inserting
  // transaction would give two front ends the same condition, and later ones would only hide it.
  std::map<std::string, int> prefix;
  int worst = 0;
  store->for_each_participant([&](const server::Participant& p) {
    ++prefix[p.condition];
    worst = std::max(worst, std::abs(prefix["S1-S2"] - prefix["S2-S1"]));
  });
  EXPECT_LE(worst, 1);
}

TEST_P(StoreConformance, ARecruitmentIdResumesItsParticipant) {
  const auto first = start(*store, "token-1", "PID-1");
  ASSERT_EQ(first.kind, SessionStart::Kind::created);
  EXPECT_EQ(first.participant->recruitment_id, "PID-1");
  EXPECT_EQ(store->submit(first.participant->id, trial("trial-0001", 1), false),
            SubmitOutcome::stored);
  const auto again = start(*store, "token-2", "PID-1");  // another device
  ASSERT_EQ(again.kind, SessionStart::Kind::resumed);
  EXPECT_EQ(again.participant->id, first.participant->id);
  EXPECT_EQ(again.participant->answered, 1);
  EXPECT_EQ(again.participant->assignment, first.participant->assignment);
  EXPECT_EQ(store->find_participant("token-1")->id, first.participant->id);  // both tokens work
  EXPECT_EQ(store->find_participant("token-2")->id, first.participant->id);
  EXPECT_EQ(start(*store, "token-3", "PID-2").kind, SessionStart::Kind::created);
  EXPECT_EQ(start(*store, "token-4").kind, SessionStart::Kind::created);  // no id: always new
  EXPECT_EQ(start(*store, "token-5").kind, SessionStart::Kind::created);
  int n = 0;
  store->for_each_participant([&](const server::Participant&) { ++n; });
  EXPECT_EQ(n, 4);
}

TEST_P(StoreConformance, TheCapRefusesNewParticipantsButNotResumes) {
  EXPECT_EQ(start(*store, "a", "PID-a", 0, 0, 2).kind, SessionStart::Kind::created);
  EXPECT_EQ(start(*store, "b", "PID-b", 0, 0, 2).kind, SessionStart::Kind::created);
  const auto full = start(*store, "c", "PID-c", 0, 0, 2);
  EXPECT_EQ(full.kind, SessionStart::Kind::full);
  EXPECT_FALSE(full.participant);
  EXPECT_FALSE(store->find_participant("c"));  // nothing written
  EXPECT_EQ(start(*store, "a2", "PID-a", 0, 0, 2).kind, SessionStart::Kind::resumed);
  // An abandoned participant frees a place.
  store->set_status(store->find_participant("b")->id, "abandoned");
  EXPECT_EQ(start(*store, "c", "PID-c", 0, 0, 2).kind, SessionStart::Kind::created);
}

TEST_P(StoreConformance, ExportIteratesInIdOrderWithEveryField) {
  const auto a = participant("token-a");
  const auto b = participant("token-b");
  store->submit(b.id, trial("trial-b1", 1), false);
  store->submit(a.id, trial("trial-a1", 1), false);
  store->submit(a.id, trial("trial-a2", 2), false);
  std::vector<std::int64_t> ids;
  store->for_each_participant([&](const server::Participant& p) {
    ids.push_back(p.id);
    EXPECT_EQ(p.study_id, "conformance");
    EXPECT_EQ(p.language, "en");
    EXPECT_FALSE(p.started_at.empty());
    EXPECT_EQ(p.recruitment, nlohmann::json({{"PROLIFIC_PID", ""}}));
    const auto ts = store->trials(p.id);  // allowed inside the visit
    EXPECT_EQ(static_cast<int>(ts.size()), p.answered);
  });
  EXPECT_EQ(ids, (std::vector<std::int64_t>{a.id, b.id}));
  EXPECT_LT(a.id, b.id);
  const auto ts = store->trials(a.id);
  ASSERT_EQ(ts.size(), 2u);
  EXPECT_EQ(ts[0].trial_id, "trial-a1");
  EXPECT_EQ(ts[1].position, 2);
  EXPECT_EQ(ts[1].task, "S2");
  EXPECT_EQ(ts[0].answer, trial("x", 1).answer);
  EXPECT_EQ(ts[0].client, trial("x", 1).client);
  EXPECT_EQ(ts[0].task_info, trial("x", 1).task_info);
  EXPECT_DOUBLE_EQ(ts[0].client_duration_ms, 1234.5);
  ASSERT_TRUE(ts[0].server_duration_ms);  // the first task's view is recorded at the start
  EXPECT_GE(*ts[0].server_duration_ms, 0);
  ASSERT_TRUE(ts[1].server_duration_ms);  // the next task's view at the previous answer
  EXPECT_FALSE(ts[0].received_at.empty());
  std::ostringstream json;
  EXPECT_EQ(server::export_responses(*store, server::ExportFormat::json, json), 2u);
  std::istringstream lines(json.str());
  std::string line;
  std::getline(lines, line);
  const auto first = nlohmann::json::parse(line);
  EXPECT_EQ(first["participant"], server::participant_label(a.id));
  EXPECT_EQ(first["trials"].size(), 2u);
}

TEST_P(StoreConformance, SubmitsCompleteAsynchronouslyAndOnlyOnceCommitted) {
  auto observer = GetParam().open(location);  // another front end sees it once confirmed
  std::vector<server::Participant> ps;
  for (int i = 0; i < 8; ++i) ps.push_back(participant(numbered("p", i)));
  std::mutex m;
  std::map<std::string, int> calls;
  std::atomic<int> not_visible{0};
  std::atomic<int> pending{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([&, i] {
      for (int pos = 1; pos <= 2; ++pos) {
        std::promise<void> done;
        ++pending;
        const std::string token = numbered("p", i);
        const std::string id = numbered("trial-", i) + numbered("-", pos);
        store->submit_async(ps[i].id, trial(id, pos), pos == 2,
                            [&, token, pos, id](SubmitOutcome o, std::exception_ptr e) {
                              if (e || o != SubmitOutcome::stored) ++not_visible;
                              // Committed: another connection reads it.
                              else if (observer->find_participant(token)->answered < pos)
                                ++not_visible;
                              {
                                std::lock_guard lock(m);
                                ++calls[id];
                              }
                              --pending;
                              done.set_value();
                            });
        done.get_future().wait();  // in order per participant, as a page sends them
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(pending.load(), 0);
  EXPECT_EQ(not_visible.load(), 0);
  EXPECT_EQ(calls.size(), 16u);
  for (const auto& [id, n] : calls) EXPECT_EQ(n, 1) << id;
  EXPECT_EQ(observer->count_trials(), 16);
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(observer->find_participant(numbered("p", i))->status, "completed");
}

TEST_P(StoreConformance, AFailedTrialIsReportedAndDoesNotUndoOthers) {
  const auto p = participant("token-a");
  std::promise<std::exception_ptr> failed;
  store->submit_async(987654321, trial("trial-nobody", 1), false,
                      [&](SubmitOutcome, std::exception_ptr e) { failed.set_value(e); });
  EXPECT_EQ(store->submit(p.id, trial("trial-0001", 1), false), SubmitOutcome::stored);
  EXPECT_TRUE(failed.get_future().get());  // no such participant: an error, not a crash
  EXPECT_EQ(store->count_trials(), 1);
}

TEST_P(StoreConformance, MetaOrSetKeepsTheFirstValue) {
  EXPECT_EQ(store->meta_or_set("secret", "one"), "one");
  EXPECT_EQ(store->meta_or_set("secret", "two"), "one");
  auto second = GetParam().open(location);
  EXPECT_EQ(second->meta_or_set("secret", "three"), "one");
  store->set_meta("secret", "four");  // rotation replaces it
  EXPECT_EQ(second->meta("secret"), "four");
}

}  // namespace percept::test

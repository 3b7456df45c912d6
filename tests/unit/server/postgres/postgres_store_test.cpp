// The PostgreSQL store against a real, throw-away PostgreSQL server: schema creation and
// migration, balanced assignment from two stores at once (two front ends), idempotent and
// ordered submits, asynchronous commits, meta shared by front ends, clear connection errors.
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <map>
#include <thread>

#include "percept/core/errors.hpp"
#include "percept/server/sqlite_store.hpp"
#include "postgres_cluster.hpp"
#include "postgres_store.hpp"

namespace percept::test {
namespace {

using server::PostgresStore;
using server::StoredTrial;
using server::SubmitOutcome;

std::string fresh_database() { return percept::test::fresh_database("store"); }

// numbered("t", i) without GCC 12's false -Wrestrict on a one-letter literal.
std::string numbered(std::string prefix, int i) { return prefix.append(std::to_string(i)); }

#define REQUIRE_POSTGRES() \
  if (const auto why = postgres_missing()) GTEST_SKIP() << *why

// The balance rule of the study server: the first condition with the fewest participants.
std::optional<server::Assignment> least_used(const server::BalanceCounts& counts) {
  std::string best;
  std::int64_t fewest = 0;
  for (const char* c : {"A", "B", "C"}) {
    const auto it = counts.per_condition.find(c);
    const std::int64_t n = it == counts.per_condition.end() ? 0 : it->second;
    if (best.empty() || n < fewest) best = c, fewest = n;
  }
  return server::Assignment{best,
                            {{"condition", best},
                             {"task_order", {"t1", "t2"}},
                             {"item_orders", nlohmann::json::object()}}};
}

server::Participant new_participant(PostgresStore& store, const std::string& token,
                                    const std::string& recruitment_id = "") {
  server::NewSession s;
  s.token_hash = token;
  s.study_id = "study";
  s.language = "en";
  s.recruitment = {{"PROLIFIC_PID", recruitment_id}};
  s.environment = {{"screen", {1920, 1080}}};
  s.recruitment_id = recruitment_id;
  s.now_ms = server::now_ms();
  return *store.start_session(s, least_used).participant;
}

StoredTrial trial(const std::string& id, int position) {
  StoredTrial t;
  t.trial_id = id;
  t.position = position;
  t.task = numbered("t", position);
  t.type = "column_ranking";
  t.criterion = "flatness";
  t.answer = {{"ranking", {{"a"}, {"b"}}}};
  t.client_duration_ms = 1234.5678901234567;
  t.client = {{"display", {{"dpr", 2}}}};
  t.task_info = {{"practice", false}};
  return t;
}

TEST(PostgresStore, CreatesTheSchemaOnceAndRefusesANewerOne) {
  REQUIRE_POSTGRES();
  const std::string url = fresh_database();
  EXPECT_THROW(PostgresStore(url, /*read_only=*/true), RuntimeError);  // no tables yet
  {
    PostgresStore store(url);
    EXPECT_EQ(store.version(), server::schema_version);
  }
  {
    PostgresStore store(url);  // a second start migrates nothing
    EXPECT_EQ(store.version(), server::schema_version);
    EXPECT_EQ(store.integrity_check(), "ok");
  }
  query_column(url, "UPDATE percept_schema SET version = 99 RETURNING version");
  try {
    PostgresStore store(url);
    FAIL() << "a newer schema was accepted";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 99"), std::string::npos) << e.what();
  }
}

TEST(PostgresStore, FrontEndsStartingTogetherMigrateOnceAndAgreeOnSecrets) {
  REQUIRE_POSTGRES();
  const std::string url = fresh_database();
  std::vector<std::future<std::string>> starts;
  for (int i = 0; i < 4; ++i)
    starts.push_back(std::async(std::launch::async, [&url, i] {
      PostgresStore store(url);
      return store.meta_or_set("admin_secret_sha256", "secret-" + std::to_string(i));
    }));
  std::set<std::string> secrets;
  for (auto& s : starts) secrets.insert(s.get());
  EXPECT_EQ(secrets.size(), 1u) << "front ends disagree on the stored secret";
}

TEST(PostgresStore, TwoFrontEndsKeepTheBalance) {
  REQUIRE_POSTGRES();
  const std::string url = fresh_database();
  PostgresStore a(url), b(url);
  std::vector<std::thread> threads;
  constexpr int per_thread = 15, threads_per_store = 4;
  for (int t = 0; t < 2 * threads_per_store; ++t)
    threads.emplace_back([&, t] {
      PostgresStore& store = t % 2 ? a : b;
      for (int i = 0; i < per_thread; ++i)
        new_participant(store, "tok-" + std::to_string(t) + "-" + std::to_string(i));
    });
  for (auto& t : threads) t.join();
  // Assignments are serialised, so ids follow commit order and every prefix is balanced too
  // (the final counts alone would hide a race: later participants even it out).
  const auto conditions = query_column(url, "SELECT condition FROM participants ORDER BY id");
  ASSERT_EQ(conditions.size(), 2u * threads_per_store * per_thread);
  std::map<std::string, int> n = {{"A", 0}, {"B", 0}, {"C", 0}};
  int worst = 0;
  for (const auto& c : conditions) {
    ++n.at(c);
    const auto [lo, hi] = std::minmax({n["A"], n["B"], n["C"]});
    worst = std::max(worst, hi - lo);
  }
  EXPECT_LE(worst, 1) << "final counts " << n["A"] << " " << n["B"] << " " << n["C"];
}

TEST(PostgresStore, OneRecruitmentIdIsOneParticipantAcrossFrontEnds) {
  REQUIRE_POSTGRES();
  const std::string url = fresh_database();
  PostgresStore a(url), b(url);
  std::vector<std::future<std::int64_t>> starts;
  for (int i = 0; i < 8; ++i)
    starts.push_back(std::async(std::launch::async, [&, i] {
      return new_participant(i % 2 ? a : b, numbered("tok", i), "PID-1").id;
    }));
  std::set<std::int64_t> ids;
  for (auto& s : starts) ids.insert(s.get());
  EXPECT_EQ(ids.size(), 1u);
  EXPECT_EQ(query_column(url, "SELECT COUNT(*) FROM participants")[0], "1");
  EXPECT_EQ(query_column(url, "SELECT COUNT(*) FROM sessions")[0], "8");
  EXPECT_EQ(a.find_participant("tok7")->id, *ids.begin());  // every token finds it
}

TEST(PostgresStore, SubmitIsIdempotentOrderedAndCompletes) {
  REQUIRE_POSTGRES();
  PostgresStore store(fresh_database());
  const auto p = new_participant(store, "tok");
  EXPECT_EQ(p.status, "active");
  EXPECT_EQ(p.environment["screen"][0], 1920);
  EXPECT_EQ(store.find_participant("tok")->condition, p.condition);
  EXPECT_FALSE(store.find_participant("nope"));
  EXPECT_EQ(store.submit(p.id, trial("x2", 2), false), SubmitOutcome::out_of_order);
  EXPECT_EQ(store.submit(p.id, trial("x1", 1), false), SubmitOutcome::stored);
  EXPECT_EQ(store.submit(p.id, trial("x1", 1), false), SubmitOutcome::duplicate);
  EXPECT_EQ(store.submit(p.id, trial("other", 1), false), SubmitOutcome::conflict);
  const auto q = new_participant(store, "tok2");
  EXPECT_EQ(store.submit(q.id, trial("x1", 1), false), SubmitOutcome::conflict);  // not theirs
  EXPECT_EQ(store.submit(p.id, trial("x2", 2), true), SubmitOutcome::stored);
  const auto done = *store.find_participant("tok");
  EXPECT_EQ(done.status, "completed");
  EXPECT_EQ(done.answered, 2);
  EXPECT_FALSE(done.finished_at.empty());
  const auto stored = store.trials(p.id);
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[0].client_duration_ms, 1234.5678901234567);  // exact round trip
  EXPECT_EQ(stored[0].answer, trial("x1", 1).answer);
  EXPECT_EQ(stored[0].client, trial("x1", 1).client);
  EXPECT_EQ(stored[1].task_info, trial("x2", 2).task_info);
  EXPECT_TRUE(stored[0].server_duration_ms.has_value());
  EXPECT_EQ(store.count_trials(), 2);
  EXPECT_FALSE(store.set_status(p.id, "abandoned", /*only_unfinished=*/true));
  EXPECT_TRUE(store.set_status(q.id, "abandoned", /*only_unfinished=*/true));
}

TEST(PostgresStore, AsyncCallbacksComeAfterTheCommitAndBatch) {
  REQUIRE_POSTGRES();
  const std::string url = fresh_database();
  PostgresStore store(url);
  std::vector<server::Participant> people;
  for (int i = 0; i < 20; ++i) people.push_back(new_participant(store, numbered("t", i)));
  std::atomic<int> visible{0}, stored{0};
  std::vector<std::promise<void>> done(people.size());
  for (std::size_t i = 0; i < people.size(); ++i) {
    const std::string id = numbered("a", i);
    store.submit_async(people[i].id, trial(id, 1), false,
                       [&, i, id](SubmitOutcome o, std::exception_ptr e) {
                         if (!e && o == SubmitOutcome::stored) ++stored;
                         // Another connection sees it: the callback comes after COMMIT.
                         visible += query_column(url,
                                                 "SELECT COUNT(*) FROM trials WHERE "
                                                 "trial_id = '" +
                                                     id + "'")[0] == "1";
                         done[i].set_value();
                       });
  }
  for (auto& d : done) d.get_future().wait();
  EXPECT_EQ(stored.load(), 20);
  EXPECT_EQ(visible.load(), 20);
}

TEST(PostgresStore, TheSameAnswerThroughTwoFrontEndsIsStoredOnce) {
  REQUIRE_POSTGRES();
  const std::string url = fresh_database();
  PostgresStore a(url), b(url);
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 30; ++i) ids.push_back(new_participant(a, numbered("t", i)).id);
  std::map<SubmitOutcome, int> outcomes;
  std::mutex m;
  std::vector<std::thread> threads;
  for (auto* store : {&a, &b})
    threads.emplace_back([&, store] {
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto o = store->submit(ids[i], trial("same-" + std::to_string(i), 1), false);
        std::lock_guard lock(m);
        ++outcomes[o];
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(outcomes[SubmitOutcome::stored], 30);
  EXPECT_EQ(outcomes[SubmitOutcome::duplicate], 30);
  EXPECT_EQ(query_column(url, "SELECT COUNT(*) FROM trials")[0], "30");
}

TEST(PostgresStore, ConnectionErrorsAreClearAndKeepThePasswordOut) {
  REQUIRE_POSTGRES();
  const std::string url =
      "postgresql://percept:hunter2@127.0.0.1:" + std::to_string(free_port()) + "/nothing";
  try {
    PostgresStore store(url);
    FAIL() << "connected to a closed port";
  } catch (const RuntimeError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot connect to PostgreSQL"), std::string::npos) << m;
    EXPECT_EQ(m.find("hunter2"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace percept::test

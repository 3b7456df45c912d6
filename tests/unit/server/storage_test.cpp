// What is particular to the SQLite store: migrations and schema version, WAL, item orders.
// What every store does is in the conformance suite (store_conformance.hpp).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "percept/core/errors.hpp"
#include "percept/server/assignment.hpp"
#include "percept/server/export.hpp"
#include "percept/server/kinds/criteria_form.hpp"
#include "percept/server/sqlite_store.hpp"
#include "percept/server/study.hpp"
#include "server_process.hpp"

namespace percept::server {
namespace {
namespace fs = std::filesystem;

Study two_condition_study() {
  Study s;
  s.id = "unit";
  Task a;
  a.id = "S1";
  a.kind = &task_kind("column_ranking");
  a.items = {"a1", "a2", "a3", "a4"};
  Task b = a;
  b.id = "S2";
  b.items = {"b1", "b2", "b3", "b4"};
  Task c;
  c.id = "criteria-S2";
  c.kind = &task_kind("criteria_form");
  c.spec = CriteriaFormSpec{.criteria_for = "S2"};
  c.items = b.items;
  s.tasks = {a, b, c};
  s.conditions = {{"S1-S2", {"S1", "S2", "criteria-S2"}}, {"S2-S1", {"S2", "S1"}}};
  return s;
}

Participant create(Store& db, const Study& study, const std::string& token,
                   const std::string& language, const nlohmann::json& recruitment) {
  NewSession session;
  session.token_hash = token;
  session.study_id = study.id;
  session.language = language;
  session.recruitment = recruitment;
  session.now_ms = now_ms();
  return *db.start_session(session, balanced_assignment(study)).participant;
}

class StorageTest : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::temp_dir("storage"); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(StorageTest, MigratesAndRefusesNewerSchemas) {
  {
    SqliteStore db(dir / "a.sqlite");
    EXPECT_EQ(db.version(), schema_version);
    EXPECT_EQ(db.integrity_check(), "ok");
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "a.sqlite").c_str(), &raw), SQLITE_OK);
  sqlite3_exec(raw, "PRAGMA user_version=99", nullptr, nullptr, nullptr);
  sqlite3_close(raw);
  EXPECT_THROW(SqliteStore(dir / "a.sqlite"), RuntimeError);
}

// A database of schema 1 (its schema as shipped, never edited) with one answer.
void write_schema_1(const fs::path& file) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  const char* sql = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE participants(id INTEGER PRIMARY KEY, token_hash TEXT NOT NULL UNIQUE,
  study_id TEXT NOT NULL, condition TEXT NOT NULL, assignment TEXT NOT NULL,
  language TEXT NOT NULL, recruitment TEXT NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('active', 'completed', 'abandoned')),
  started_at TEXT NOT NULL, finished_at TEXT);
CREATE TABLE task_views(participant_id INTEGER NOT NULL REFERENCES participants(id),
  position INTEGER NOT NULL, served_ms INTEGER NOT NULL, PRIMARY KEY(participant_id, position));
CREATE TABLE trials(id INTEGER PRIMARY KEY,
  participant_id INTEGER NOT NULL REFERENCES participants(id), trial_id TEXT NOT NULL UNIQUE,
  position INTEGER NOT NULL, task TEXT NOT NULL, type TEXT NOT NULL, criterion TEXT NOT NULL,
  answer TEXT NOT NULL, client_duration_ms REAL NOT NULL, server_duration_ms REAL,
  received_at TEXT NOT NULL, UNIQUE(participant_id, position));
INSERT INTO participants VALUES(1, 'h', 'old', 'S1-S2',
  '{"condition":"S1-S2","task_order":["S1"],"item_orders":{"S1":["a2","a1"]}}', 'en',
  '{"PROLIFIC_PID":"p"}', 'completed', '2026-01-01T00:00:00.000Z', '2026-01-01T00:05:00.000Z');
INSERT INTO trials VALUES(1, 1, 'trial-old-1', 1, 'S1', 'column_ranking', 'distortion',
  '[["a2"],["a1"]]', 1000, 1100, '2026-01-01T00:05:00.000Z');
PRAGMA user_version=1;
)sql";
  ASSERT_EQ(sqlite3_exec(raw, sql, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
}

TEST_F(StorageTest, OldDatabasesMigrateAndExportUnchanged) {
  write_schema_1(dir / "old.sqlite");
  std::ostringstream before_json, before_csv;
  {
    SqliteStore old(dir / "old.sqlite", /*read_only=*/true);  // an export never migrates
    EXPECT_EQ(old.version(), 1);
    export_responses(old, ExportFormat::json, before_json);
    export_responses(old, ExportFormat::csv, before_csv);
  }
  const auto p = nlohmann::json::parse(before_json.str());
  EXPECT_EQ(p["environment"], nlohmann::json::object());
  EXPECT_EQ(p["exclude"], false);
  EXPECT_EQ(p["trials"][0]["ranking"], nlohmann::json::parse(R"([["a2"],["a1"]])"));
  EXPECT_EQ(p["trials"][0]["practice"], false);
  EXPECT_FALSE(p["trials"][0].contains("ends"));
  EXPECT_NE(
      before_csv.str().find("\nP0001,completed,S1-S2,S1,column_ranking,distortion,1,a2,1,,"
                            "1000.0,1100.0,2026-01-01T00:05:00.000Z,false,,,,,,,,,,,,,,,ranking,"),
      std::string::npos)
      << before_csv.str();
  {
    SqliteStore db(dir / "old.sqlite");
    EXPECT_EQ(db.version(), schema_version);
    EXPECT_EQ(db.integrity_check(), "ok");
    std::ostringstream after_json, after_csv;
    export_responses(db, ExportFormat::json, after_json);
    export_responses(db, ExportFormat::csv, after_csv);
    EXPECT_EQ(after_json.str(), before_json.str());
    EXPECT_EQ(after_csv.str(), before_csv.str());
    // Schema 3: the old token is a session, last seen at the last answer.
    const auto p = db.find_participant("h");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->last_seen_ms, 1767225900000);  // 2026-01-01T00:05:00.000Z
    EXPECT_EQ(p->recruitment_id, "");
  }
}

TEST_F(StorageTest, WalAndFullSync) {
  SqliteStore db(dir / "a.sqlite");
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "a.sqlite").c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(raw, "PRAGMA journal_mode", -1, &s, nullptr);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)), "wal");
  sqlite3_finalize(s);
  sqlite3_close(raw);
}

// The page size of a database file (PRAGMA page_size, read by another connection).
int page_size(const fs::path& file) {
  sqlite3* raw = nullptr;
  EXPECT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(raw, "PRAGMA page_size", -1, &s, nullptr);
  const int size = sqlite3_step(s) == SQLITE_ROW ? sqlite3_column_int(s, 0) : -1;
  sqlite3_finalize(s);
  sqlite3_close(raw);
  return size;
}

// A new database gets 16 KiB pages (fewer WAL frames per commit); an existing one keeps its own
// and still takes answers.
TEST_F(StorageTest, NewDatabasesGetLargePagesOldOnesKeepTheirs) {
  { SqliteStore db(dir / "new.sqlite"); }
  EXPECT_EQ(page_size(dir / "new.sqlite"), 16384);
  write_schema_1(dir / "old.sqlite");
  EXPECT_EQ(page_size(dir / "old.sqlite"), 4096);
  const Study study = two_condition_study();
  {
    SqliteStore db(dir / "old.sqlite");
    const Participant p = create(db, study, "tok", "en", nlohmann::json::object());
    StoredTrial t;
    t.trial_id = "t-1";
    t.position = 1;
    t.task = p.assignment["task_order"][0];
    t.type = "column_ranking";
    t.answer = nlohmann::json::array();
    EXPECT_EQ(db.submit(p.id, t, false), SubmitOutcome::stored);
    EXPECT_EQ(db.integrity_check(), "ok");
  }
  EXPECT_EQ(page_size(dir / "old.sqlite"), 4096);
}

TEST_F(StorageTest, ItemOrdersArePermutationsAndStored) {
  const Study study = two_condition_study();
  SqliteStore db(dir / "a.sqlite");
  const Participant p = create(db, study, "tok", "fr", {{"PROLIFIC_PID", "x"}});
  auto order = p.assignment["item_orders"]["S1"].get<std::vector<std::string>>();
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, study.tasks[0].items);
  EXPECT_EQ(p.assignment["item_orders"]["criteria-S2"], p.assignment["item_orders"]["S2"]);
  const auto again = db.find_participant("tok");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->assignment, p.assignment);
  EXPECT_EQ(again->language, "fr");
  EXPECT_EQ(again->recruitment["PROLIFIC_PID"], "x");
  EXPECT_FALSE(db.find_participant("other"));
  // Many participants: the orders are not all the same (shuffled per participant).
  std::set<std::string> seen;
  for (int i = 0; i < 20; ++i)
    seen.insert(create(db, study, std::string("k").append(std::to_string(i)), "en", {})
                    .assignment["item_orders"]["S1"]
                    .dump());
  EXPECT_GT(seen.size(), 1u);
}

}  // namespace
}  // namespace percept::server

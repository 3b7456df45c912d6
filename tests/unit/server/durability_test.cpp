// Durability: concurrent simulated participants submit answers while the server is killed with
// SIGKILL at a random moment, several times. After each restart every answer that got a 2xx is
// in the database, and the database passes PRAGMA integrity_check.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <random>
#include <set>

#include "answers_until_killed.hpp"

namespace percept::test {
namespace {

std::set<std::string> stored_trial_ids(const fs::path& db, std::string& integrity) {
  sqlite3* raw = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::set<std::string> ids;
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(raw, "SELECT trial_id FROM trials", -1, &s, nullptr);
  while (sqlite3_step(s) == SQLITE_ROW)
    ids.insert(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
  sqlite3_finalize(s);
  sqlite3_prepare_v2(raw, "PRAGMA integrity_check", -1, &s, nullptr);
  integrity.clear();
  while (sqlite3_step(s) == SQLITE_ROW)
    integrity += reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  sqlite3_finalize(s);
  sqlite3_close(raw);
  return ids;
}

TEST(Durability, EveryConfirmedAnswerSurvivesSigkill) {
  const fs::path work = temp_dir("durability");
  make_study(work / "study", "columns");
  const fs::path db = work / "db.sqlite";
  std::mt19937 rng(std::random_device{}());
  std::set<std::string> confirmed;
  constexpr int rounds = 4;
  for (int round = 0; round < rounds; ++round) {
    auto server = std::make_unique<ServerProcess>(work / "study", db, work);
    answer_until_killed(*server, {.round = round}, rng, confirmed);

    // Restart on the same database (recovery from the WAL), then check.
    server = std::make_unique<ServerProcess>(work / "study", db, work);
    EXPECT_EQ(request(server->port, "GET", "/api/health").status, 200);
    std::string integrity;
    const auto stored = stored_trial_ids(db, integrity);
    EXPECT_EQ(integrity, "ok");
    std::size_t missing = 0;
    for (const auto& id : confirmed) missing += stored.count(id) == 0;
    EXPECT_EQ(missing, 0u) << "of " << confirmed.size() << " confirmed answers, round " << round;
    EXPECT_EQ(server->stop(SIGTERM), 0);
  }
  fs::remove_all(work);
}

}  // namespace
}  // namespace percept::test

// Durability on PostgreSQL: concurrent simulated participants submit answers to
// `percept serve --db postgresql://…` while it is killed with SIGKILL at a random moment,
// several times. After each restart every answer that got a 200 is stored, once.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "answer_audit.hpp"
#include "answers_until_killed.hpp"
#include "postgres_cluster.hpp"
#include "shared_study.hpp"

namespace percept::test {
namespace {

TEST(PostgresDurability, EveryConfirmedAnswerSurvivesSigkill) {
  if (const auto why = postgres_missing()) GTEST_SKIP() << *why;
  const std::string url = fresh_database("durability");
  const fs::path work = temp_dir("pg-durability");
  const fs::path study = shared_study();
  std::mt19937 rng(std::random_device{}());
  std::set<std::string> confirmed;
  constexpr int rounds = 3;
  auto server = std::make_unique<ServerProcess>(study, url, work);
  for (int round = 0; round < rounds; ++round) {
    answer_until_killed(*server, {.round = round, .max_delay_ms = 300}, rng, confirmed);

    // A fresh front end on the same database (the next round's); the dead one's open
    // transaction was rolled back by PostgreSQL when its connection closed.
    server = std::make_unique<ServerProcess>(study, url, work);
    EXPECT_EQ(request(server->port, "GET", "/api/health").status, 200);
    const AnswerAudit a = audit_answers(url, confirmed, {"S1-S2", "S2-S1"});
    EXPECT_EQ(a.missing, 0u) << "of " << a.confirmed << " confirmed answers, round " << round;
    EXPECT_EQ(a.duplicated, 0u);
    EXPECT_EQ(a.gaps, 0u);
    EXPECT_LE(a.worst_imbalance, 1);
  }
  EXPECT_EQ(server->stop(SIGTERM), 0);
  fs::remove_all(work);
}

}  // namespace
}  // namespace percept::test

#pragma once
// The study database on a PostgreSQL server (`--db postgresql://…`), so that several
// `percept serve` front ends share one study (docs/study-server.md "Deployment beyond one
// machine"). The same tables and schema versions as the SQLite store, migrated under an
// advisory lock so that front ends starting together migrate once. A new session runs the
// assignment policy inside the store's transaction after `pg_advisory_xact_lock` on the
// assignment key, so concurrent front ends count each other's participants and keep the
// balance. Answers go through one commit thread that stores every waiting answer in one
// transaction (synchronous_commit = on) and then runs their callbacks.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "percept/server/store.hpp"

namespace percept::server {

namespace pg {
class Connection;
class Pool;
}  // namespace pg

class PostgresStore final : public Store {
 public:
  // `url`: a libpq URI (postgresql://USER@HOST:PORT/DB?…). Connects, creating the tables or
  // migrating them unless read_only; refuses a newer schema. `pool_size`: connections lent to
  // the request threads (the commit thread has its own).
  explicit PostgresStore(const std::string& url, bool read_only = false, std::size_t pool_size = 4);
  ~PostgresStore() override;  // stores what is queued, then stops the commit thread
  PostgresStore(const PostgresStore&) = delete;
  PostgresStore& operator=(const PostgresStore&) = delete;

  int version();
  std::string integrity_check();  // "ok" when the tables are there

  SessionStart start_session(const NewSession& session, const AssignmentPolicy& policy) override;
  std::optional<Participant> find_participant(const std::string& token_hash) override;
  void submit_async(std::int64_t participant, StoredTrial trial, bool completes,
                    SubmitCallback done) override;
  std::vector<StoredTrial> trials(std::int64_t participant) override;
  void for_each_participant(const std::function<void(const Participant&)>& visit) override;
  bool set_status(std::int64_t participant, const std::string& status,
                  bool only_unfinished = false) override;
  std::optional<std::string> meta(const std::string& key) override;
  void set_meta(const std::string& key, const std::string& value) override;
  std::string meta_or_set(const std::string& key, const std::string& value) override;
  std::int64_t count_trials() override;

 private:
  struct Job {
    std::int64_t participant;
    StoredTrial trial;
    bool completes;
    SubmitCallback done;
    SubmitOutcome outcome = SubmitOutcome::stored;
    std::exception_ptr error;
  };
  void commit_loop();
  void commit_batch(std::vector<Job>& batch);
  SubmitOutcome store_one(const Job& job);

  std::unique_ptr<pg::Pool> pool_;
  std::unique_ptr<pg::Connection> committer_;  // the commit thread's own connection
  std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::vector<Job> queue_;
  bool stopping_ = false;
  std::thread thread_;
};

// Makes open_store() open "postgresql://…" and "postgres://…" with PostgresStore.
void register_postgres_store();

}  // namespace percept::server

#pragma once
// The embedded store: SQLite in WAL mode with synchronous=FULL. One write connection owned by a
// commit thread that takes every waiting trial into one transaction (one fsync for the batch)
// and then runs their callbacks; one read connection for lookups (WAL lets it read while a
// batch commits). The export (another process) reads concurrently through WAL.
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "store.hpp"

namespace percept::server {

inline constexpr int schema_version = 3;

class SqliteStore final : public Store {
 public:
  // Opens (creating if needed) and migrates to schema_version; refuses a newer schema. Read
  // only, it also reads older schemas (the columns they lack read as their defaults).
  explicit SqliteStore(const std::filesystem::path& file, bool read_only = false);
  ~SqliteStore() override;
  SqliteStore(const SqliteStore&) = delete;
  SqliteStore& operator=(const SqliteStore&) = delete;

  int version();
  std::string integrity_check();  // "ok" when sound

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

  struct Connection;  // a sqlite3 handle with its cached statements

 private:
  struct Pending {
    std::int64_t participant;
    StoredTrial trial;
    bool completes;
    SubmitCallback done;
    std::string answer, client, task_info;  // the trial's JSON columns, serialised
  };
  void commit_loop();
  void commit_batch(std::vector<Pending>& batch);
  // One try at the batch's transaction; false (nothing stored) when a trial failed and there
  // were no savepoints to undo it alone.
  bool try_batch(std::vector<Pending>& batch, bool savepoints, std::vector<SubmitOutcome>& outcomes,
                 std::vector<std::exception_ptr>& errors);
  SubmitOutcome submit_locked(const Pending& job, std::int64_t now, const std::string& now_text);
  void migrate();

  std::unique_ptr<Connection> writer_, reader_;
  int version_ = 0;         // the schema this store reads
  std::mutex write_mutex_;  // the write connection (commit thread, sessions, status, meta)
  std::mutex read_mutex_;   // the read connection
  std::mutex queue_mutex_;  // the commit queue
  std::condition_variable queue_cv_;
  std::vector<Pending> queue_;
  bool stopping_ = false;
  std::thread committer_;
};

}  // namespace percept::server

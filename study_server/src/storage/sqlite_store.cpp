#include "percept/server/sqlite_store.hpp"

#include <sqlite3.h>

#include <map>
#include <unordered_map>

#include "percept/core/errors.hpp"

namespace percept::server {
namespace {

// Each migration takes the schema from version i to i + 1; never edit one that has shipped.
const char* const migrations[] = {
    R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE participants(
  id INTEGER PRIMARY KEY,
  token_hash TEXT NOT NULL UNIQUE,
  study_id TEXT NOT NULL,
  condition TEXT NOT NULL,
  assignment TEXT NOT NULL,
  language TEXT NOT NULL,
  recruitment TEXT NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('active', 'completed', 'abandoned')),
  started_at TEXT NOT NULL,
  finished_at TEXT);
CREATE TABLE task_views(
  participant_id INTEGER NOT NULL REFERENCES participants(id),
  position INTEGER NOT NULL,
  served_ms INTEGER NOT NULL,
  PRIMARY KEY(participant_id, position));
CREATE TABLE trials(
  id INTEGER PRIMARY KEY,
  participant_id INTEGER NOT NULL REFERENCES participants(id),
  trial_id TEXT NOT NULL UNIQUE,
  position INTEGER NOT NULL,
  task TEXT NOT NULL,
  type TEXT NOT NULL,
  criterion TEXT NOT NULL,
  answer TEXT NOT NULL,
  client_duration_ms REAL NOT NULL,
  server_duration_ms REAL,
  received_at TEXT NOT NULL,
  UNIQUE(participant_id, position));
)sql",
    // 2: what the page reports (issue #15): the session's environment, each answer's display,
    // playback and event log, and the task's facts at answer time (practice, ends, catch).
    R"sql(
ALTER TABLE participants ADD COLUMN environment TEXT NOT NULL DEFAULT '{}';
ALTER TABLE trials ADD COLUMN client TEXT NOT NULL DEFAULT '{}';
ALTER TABLE trials ADD COLUMN task_info TEXT NOT NULL DEFAULT '{}';
)sql",
    // 3: recruitment (issue #19): several sessions (tokens) per participant, one participant per
    // recruitment id, and the last activity (an active participant unseen for the inactivity
    // timeout stops counting for the balance). Existing participants were last seen at their
    // last answer, else at their start.
    R"sql(
CREATE TABLE sessions(
  token_hash TEXT PRIMARY KEY,
  participant_id INTEGER NOT NULL REFERENCES participants(id),
  started_ms INTEGER NOT NULL);
INSERT INTO sessions(token_hash, participant_id, started_ms)
  SELECT token_hash, id, 0 FROM participants;
ALTER TABLE participants ADD COLUMN recruitment_id TEXT;
ALTER TABLE participants ADD COLUMN last_seen_ms INTEGER NOT NULL DEFAULT 0;
UPDATE participants SET last_seen_ms = CAST(ROUND((julianday(COALESCE(
  (SELECT MAX(received_at) FROM trials t WHERE t.participant_id = participants.id),
  started_at)) - 2440587.5) * 86400000) AS INTEGER);
CREATE UNIQUE INDEX participants_recruitment_id ON participants(study_id, recruitment_id)
  WHERE recruitment_id IS NOT NULL;
)sql",
};

[[noreturn]] void fail(sqlite3* db) {
  throw RuntimeError(std::string("database: ") + sqlite3_errmsg(db));
}

// A cached prepared statement, reset and unbound when the scope ends.
class Statement {
 public:
  Statement(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
  ~Statement() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Statement& bind_null(int i) {
    sqlite3_bind_null(stmt_, i);
    return *this;
  }
  // True while there is a row.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(db_);
  }
  std::string text(int col) {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  std::int64_t integer(int col) { return sqlite3_column_int64(stmt_, col); }
  double real(int col) { return sqlite3_column_double(stmt_, col); }
  bool is_null(int col) { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_;
};

}  // namespace

struct SqliteStore::Connection {
  sqlite3* db = nullptr;
  std::map<std::string, sqlite3_stmt*> cache;
  // Statements from string literals, found by the literal's address: the answer path runs
  // eight per answer, and building and comparing the SQL text was a tenth of the commit thread.
  std::unordered_map<const char*, sqlite3_stmt*> literals;

  Connection(const std::filesystem::path& file, int flags) {
    if (sqlite3_open_v2(file.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
      const std::string message = db ? sqlite3_errmsg(db) : "out of memory";
      sqlite3_close(db);
      throw RuntimeError("cannot open the database " + file.string() + ": " + message);
    }
    sqlite3_busy_timeout(db, 10000);
  }
  ~Connection() {
    for (auto& [sql, stmt] : cache) sqlite3_finalize(stmt);
    for (auto& [sql, stmt] : literals) sqlite3_finalize(stmt);
    sqlite3_close(db);
  }
  Statement prepare(const std::string& sql) {
    auto it = cache.find(sql);
    if (it == cache.end()) it = cache.emplace(sql, compile(sql.c_str())).first;
    return Statement(db, it->second);
  }
  template <std::size_t N>
  Statement prepare(const char (&sql)[N]) {
    auto it = literals.find(sql);
    if (it == literals.end()) it = literals.emplace(sql, compile(sql)).first;
    return Statement(db, it->second);
  }
  sqlite3_stmt* compile(const char* sql) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt, nullptr) != SQLITE_OK)
      fail(db);
    return stmt;
  }
  void exec(const char* sql) {
    char* err = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
      std::string message = err ? err : "unknown error";
      sqlite3_free(err);
      throw RuntimeError("database: " + message);
    }
  }
  int user_version() {
    Statement s = prepare("PRAGMA user_version");
    s.step();
    return static_cast<int>(s.integer(0));
  }
};

namespace {

// BEGIN IMMEDIATE ... COMMIT, rolled back if an exception leaves the scope.
class Transaction {
 public:
  explicit Transaction(SqliteStore::Connection& c) : c_(c) { c_.exec("BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (!done_) sqlite3_exec(c_.db, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  void commit() {
    c_.exec("COMMIT");  // synchronous=FULL: durable once this returns
    done_ = true;
  }

 private:
  SqliteStore::Connection& c_;
  bool done_ = false;
};

std::string participant_columns(int version) {
  return std::string(
             "SELECT id, status, condition, assignment, language, recruitment, started_at,"
             " COALESCE(finished_at, ''),"
             " (SELECT COUNT(*) FROM trials t WHERE t.participant_id = p.id), study_id, ") +
         (version >= 2 ? "environment, " : "'{}', ") +
         // An older schema reads as migration 3 would write it (last answer, else start).
         (version >= 3 ? "COALESCE(recruitment_id, ''), last_seen_ms"
                       : "'', CAST(ROUND((julianday(COALESCE((SELECT MAX(received_at) FROM trials t"
                         " WHERE t.participant_id = p.id), started_at)) - 2440587.5) * 86400000)"
                         " AS INTEGER)") +
         " FROM participants p ";
}

Participant read_participant(Statement& s) {
  Participant p;
  p.id = s.integer(0);
  p.status = s.text(1);
  p.condition = s.text(2);
  p.assignment = nlohmann::json::parse(s.text(3));
  p.language = s.text(4);
  p.recruitment = nlohmann::json::parse(s.text(5));
  p.started_at = s.text(6);
  p.finished_at = s.text(7);
  p.answered = static_cast<int>(s.integer(8));
  p.study_id = s.text(9);
  p.environment = nlohmann::json::parse(s.text(10));
  p.recruitment_id = s.text(11);
  p.last_seen_ms = s.integer(12);
  return p;
}

}  // namespace

SqliteStore::SqliteStore(const std::filesystem::path& file, bool read_only) {
  if (!read_only && file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  if (read_only) {
    reader_ = std::make_unique<Connection>(file, SQLITE_OPEN_READONLY);
    version_ = reader_->user_version();
    if (version_ > schema_version || version_ < 1)
      throw RuntimeError("the database " + file.string() + " has schema version " +
                         std::to_string(version_) + ", this percept reads versions 1 to " +
                         std::to_string(schema_version));
    return;
  }
  writer_ = std::make_unique<Connection>(file, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  // A new database gets 16 KiB pages (an existing one keeps its own): a commit writes each
  // changed page as one WAL frame, two write calls each, and an answer's trial row is about a
  // kilobyte, so 4 KiB pages made the writes, not the fsync, the commit thread's main cost.
  writer_->exec("PRAGMA page_size=16384");
  writer_->exec("PRAGMA journal_mode=WAL");
  writer_->exec("PRAGMA synchronous=FULL");
  writer_->exec("PRAGMA foreign_keys=ON");
  migrate();
  version_ = writer_->user_version();
  reader_ = std::make_unique<Connection>(file, SQLITE_OPEN_READONLY);
  committer_ = std::thread([this] { commit_loop(); });
}

SqliteStore::~SqliteStore() {
  {
    std::lock_guard lock(queue_mutex_);
    stopping_ = true;
  }
  queue_cv_.notify_all();
  if (committer_.joinable()) committer_.join();  // commits what is queued first
}

int SqliteStore::version() { return version_; }

void SqliteStore::migrate() {
  const int from = writer_->user_version();
  if (from > schema_version)
    throw RuntimeError("the database has schema version " + std::to_string(from) +
                       ", newer than this percept (" + std::to_string(schema_version) +
                       "): use a newer percept");
  for (int v = from; v < schema_version; ++v) {
    Transaction tx(*writer_);
    writer_->exec(migrations[v]);
    writer_->exec(("PRAGMA user_version=" + std::to_string(v + 1)).c_str());
    tx.commit();
  }
}

std::string SqliteStore::integrity_check() {
  std::lock_guard lock(read_mutex_);
  Statement s = reader_->prepare("PRAGMA integrity_check");
  std::string out;
  while (s.step()) out += (out.empty() ? "" : "; ") + s.text(0);
  return out;
}

SessionStart SqliteStore::start_session(const NewSession& session, const AssignmentPolicy& policy) {
  if (!writer_) throw RuntimeError("the database is open read only");
  std::lock_guard lock(write_mutex_);
  Connection& c = *writer_;
  Transaction tx(c);
  std::int64_t id = 0;
  SessionStart out;
  if (!session.recruitment_id.empty()) {
    Statement s =
        c.prepare("SELECT id FROM participants WHERE study_id = ? AND recruitment_id = ?");
    s.bind(1, session.study_id).bind(2, session.recruitment_id);
    if (s.step()) id = s.integer(0), out.kind = SessionStart::Kind::resumed;
  }
  if (id == 0) {
    BalanceCounts counts;
    {
      Statement s = c.prepare(
          "SELECT condition, COUNT(*) FROM participants WHERE study_id = ? AND (status = "
          "'completed' OR (status = 'active' AND last_seen_ms >= ?)) GROUP BY condition");
      s.bind(1, session.study_id).bind(2, session.stale_before_ms);
      while (s.step()) counts.per_condition[s.text(0)] = s.integer(1);
    }
    const std::optional<Assignment> chosen = policy(counts);
    if (!chosen) return {SessionStart::Kind::full, std::nullopt};
    Statement ins = c.prepare(
        "INSERT INTO participants(token_hash, study_id, condition, assignment, language,"
        " recruitment, status, started_at, environment, recruitment_id, last_seen_ms)"
        " VALUES(?, ?, ?, ?, ?, ?, 'active', ?, ?, ?, ?)");
    ins.bind(1, session.token_hash)
        .bind(2, session.study_id)
        .bind(3, chosen->condition)
        .bind(4, chosen->assignment.dump())
        .bind(5, session.language)
        .bind(6, session.recruitment.dump())
        .bind(7, now_iso8601())
        .bind(8, session.environment.dump());
    if (session.recruitment_id.empty())
      ins.bind_null(9);
    else
      ins.bind(9, session.recruitment_id);
    ins.bind(10, session.now_ms);
    ins.step();
    id = sqlite3_last_insert_rowid(c.db);
    Statement view =
        c.prepare("INSERT INTO task_views(participant_id, position, served_ms) VALUES(?, 1, ?)");
    view.bind(1, id).bind(2, session.now_ms).step();
  } else {
    Statement s =
        c.prepare("UPDATE participants SET last_seen_ms = MAX(last_seen_ms, ?) WHERE id = ?");
    s.bind(1, session.now_ms).bind(2, id).step();
  }
  {
    Statement s =
        c.prepare("INSERT INTO sessions(token_hash, participant_id, started_ms) VALUES(?, ?, ?)");
    s.bind(1, session.token_hash).bind(2, id).bind(3, session.now_ms).step();
  }
  Statement s = c.prepare(participant_columns(version_) + "WHERE id = ?");
  s.bind(1, id);
  s.step();
  out.participant = read_participant(s);
  tx.commit();
  return out;
}

std::optional<Participant> SqliteStore::find_participant(const std::string& token_hash) {
  std::lock_guard lock(read_mutex_);
  Statement s = reader_->prepare(
      participant_columns(version_) +
      (version_ >= 3 ? "WHERE id = (SELECT participant_id FROM sessions WHERE token_hash = ?)"
                     : "WHERE token_hash = ?"));
  s.bind(1, token_hash);
  if (!s.step()) return std::nullopt;
  return read_participant(s);
}

void SqliteStore::submit_async(std::int64_t participant, StoredTrial trial, bool completes,
                               SubmitCallback done) {
  if (!writer_) throw RuntimeError("the database is open read only");
  {
    std::lock_guard lock(queue_mutex_);
    // Serialised here, on the handler's thread: the commit thread is the one serial step.
    std::string answer = trial.answer.dump(), client = trial.client.dump(),
                task_info = trial.task_info.dump();
    queue_.push_back({participant, std::move(trial), completes, std::move(done), std::move(answer),
                      std::move(client), std::move(task_info)});
  }
  queue_cv_.notify_one();
}

// The commit thread: whatever waits when a commit ends becomes the next batch, so batches grow
// with the load and one fsync confirms them all.
void SqliteStore::commit_loop() {
  std::unique_lock lock(queue_mutex_);
  for (;;) {
    queue_cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and nothing left to commit
    std::vector<Pending> batch;
    batch.swap(queue_);
    lock.unlock();
    commit_batch(batch);
    lock.lock();
  }
}

// One transaction for the batch; the callbacks run only after the commit. A refused or failed
// trial must not undo the others: the batch runs first without savepoints (a savepoint per
// trial was a tenth of the commit thread's time), and only if a trial fails is it rolled back
// and run again with a savepoint per trial.
void SqliteStore::commit_batch(std::vector<Pending>& batch) {
  std::vector<SubmitOutcome> outcomes(batch.size(), SubmitOutcome::stored);
  std::vector<std::exception_ptr> errors(batch.size());
  {
    std::lock_guard lock(write_mutex_);
    if (!try_batch(batch, false, outcomes, errors)) try_batch(batch, true, outcomes, errors);
  }
  for (std::size_t i = 0; i < batch.size(); ++i) batch[i].done(outcomes[i], errors[i]);
}

bool SqliteStore::try_batch(std::vector<Pending>& batch, bool savepoints,
                            std::vector<SubmitOutcome>& outcomes,
                            std::vector<std::exception_ptr>& errors) {
  Connection& c = *writer_;
  std::fill(outcomes.begin(), outcomes.end(), SubmitOutcome::stored);
  std::fill(errors.begin(), errors.end(), nullptr);
  try {
    Transaction tx(c);
    const std::int64_t now = now_ms();
    const std::string now_text = iso8601(now);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (savepoints) c.prepare("SAVEPOINT trial").step();
      try {
        outcomes[i] = submit_locked(batch[i], now, now_text);
        if (savepoints) c.prepare("RELEASE trial").step();
      } catch (...) {
        if (!savepoints) return false;  // the transaction's scope rolls it all back
        errors[i] = std::current_exception();
        c.prepare("ROLLBACK TO trial").step();
        c.prepare("RELEASE trial").step();
      }
    }
    tx.commit();
  } catch (...) {
    for (auto& e : errors)
      if (!e) e = std::current_exception();  // nothing of this batch is stored
  }
  return true;
}

SubmitOutcome SqliteStore::submit_locked(const Pending& job, std::int64_t now,
                                         const std::string& now_text) {
  Connection& c = *writer_;
  const StoredTrial& trial = job.trial;
  const std::int64_t participant = job.participant;
  // Every check in one statement (one step instead of five): the participant's status, the
  // trial id's owner, whether the position is taken, how many are stored, when it was served.
  std::optional<std::int64_t> served;
  {
    Statement check = c.prepare(
        "SELECT p.status, t.participant_id, t.position,"
        " EXISTS(SELECT 1 FROM trials WHERE participant_id = ?1 AND position = ?3),"
        " (SELECT COUNT(*) FROM trials WHERE participant_id = ?1),"
        " (SELECT served_ms FROM task_views WHERE participant_id = ?1 AND position = ?3)"
        " FROM participants p LEFT JOIN trials t ON t.trial_id = ?2 WHERE p.id = ?1");
    check.bind(1, participant).bind(2, trial.trial_id).bind(3, trial.position);
    if (!check.step()) throw RuntimeError("no participant " + participant_label(participant));
    if (check.text(0) == "abandoned") return SubmitOutcome::abandoned;
    if (!check.is_null(1))
      return check.integer(1) == participant && check.integer(2) == trial.position
                 ? SubmitOutcome::duplicate
                 : SubmitOutcome::conflict;
    if (check.integer(3) != 0) return SubmitOutcome::conflict;
    if (check.integer(4) != trial.position - 1) return SubmitOutcome::out_of_order;
    if (!check.is_null(5)) served = check.integer(5);
  }
  Statement ins = c.prepare(
      "INSERT INTO trials(participant_id, trial_id, position, task, type, criterion,"
      " answer, client_duration_ms, server_duration_ms, received_at, client, task_info)"
      " VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  ins.bind(1, participant)
      .bind(2, trial.trial_id)
      .bind(3, trial.position)
      .bind(4, trial.task)
      .bind(5, trial.type)
      .bind(6, trial.criterion)
      .bind(7, job.answer)
      .bind(8, trial.client_duration_ms);
  if (served)
    ins.bind(9, static_cast<double>(now - *served));
  else
    ins.bind_null(9);
  ins.bind(10, now_text).bind(11, job.client).bind(12, job.task_info);
  ins.step();
  if (job.completes) {
    Statement s = c.prepare(
        "UPDATE participants SET status = 'completed', finished_at = ?, last_seen_ms = ? "
        "WHERE id = ?");
    s.bind(1, now_text).bind(2, now).bind(3, participant).step();
  } else {
    Statement s = c.prepare("UPDATE participants SET last_seen_ms = ? WHERE id = ?");
    s.bind(1, now).bind(2, participant).step();
    Statement v = c.prepare(
        "INSERT OR IGNORE INTO task_views(participant_id, position, served_ms) VALUES(?, ?, ?)");
    v.bind(1, participant).bind(2, trial.position + 1).bind(3, now).step();
  }
  return SubmitOutcome::stored;
}

std::vector<StoredTrial> SqliteStore::trials(std::int64_t participant) {
  std::lock_guard lock(read_mutex_);
  const std::string sql =
      std::string(
          "SELECT trial_id, position, task, type, criterion, answer, client_duration_ms,"
          " server_duration_ms, received_at, ") +
      (version_ >= 2 ? "client, task_info" : "'{}', '{}'") +
      " FROM trials WHERE participant_id = ? ORDER BY position";
  Statement s = reader_->prepare(sql);
  s.bind(1, participant);
  std::vector<StoredTrial> out;
  while (s.step()) {
    StoredTrial t;
    t.trial_id = s.text(0);
    t.position = static_cast<int>(s.integer(1));
    t.task = s.text(2);
    t.type = s.text(3);
    t.criterion = s.text(4);
    t.answer = nlohmann::json::parse(s.text(5));
    t.client_duration_ms = s.real(6);
    if (!s.is_null(7)) t.server_duration_ms = s.real(7);
    t.received_at = s.text(8);
    t.client = nlohmann::json::parse(s.text(9));
    t.task_info = nlohmann::json::parse(s.text(10));
    out.push_back(std::move(t));
  }
  return out;
}

void SqliteStore::for_each_participant(const std::function<void(const Participant&)>& visit) {
  // One participant per statement, so that the visitor may call trials() in between.
  std::int64_t last = 0;
  for (;;) {
    std::optional<Participant> p;
    {
      std::lock_guard lock(read_mutex_);
      Statement s =
          reader_->prepare(participant_columns(version_) + "WHERE id > ? ORDER BY id LIMIT 1");
      s.bind(1, last);
      if (s.step()) p = read_participant(s);
    }
    if (!p) return;
    last = p->id;
    visit(*p);
  }
}

bool SqliteStore::set_status(std::int64_t participant, const std::string& status,
                             bool only_unfinished) {
  if (!writer_) throw RuntimeError("the database is open read only");
  std::lock_guard lock(write_mutex_);
  Statement s = writer_->prepare(
      only_unfinished ? "UPDATE participants SET status = ? WHERE id = ? AND status != 'completed'"
                      : "UPDATE participants SET status = ? WHERE id = ?");
  s.bind(1, status).bind(2, participant).step();
  return sqlite3_changes(writer_->db) > 0;
}

std::optional<std::string> SqliteStore::meta(const std::string& key) {
  std::lock_guard lock(read_mutex_);
  Statement s = reader_->prepare("SELECT value FROM meta WHERE key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return s.text(0);
}

void SqliteStore::set_meta(const std::string& key, const std::string& value) {
  if (!writer_) throw RuntimeError("the database is open read only");
  std::lock_guard lock(write_mutex_);
  Statement s = writer_->prepare("INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  s.bind(1, key).bind(2, value).step();
}

std::string SqliteStore::meta_or_set(const std::string& key, const std::string& value) {
  if (!writer_) throw RuntimeError("the database is open read only");
  std::lock_guard lock(write_mutex_);
  Transaction tx(*writer_);
  writer_->prepare("INSERT OR IGNORE INTO meta(key, value) VALUES(?, ?)")
      .bind(1, key)
      .bind(2, value)
      .step();
  Statement s = writer_->prepare("SELECT value FROM meta WHERE key = ?");
  s.bind(1, key);
  s.step();
  std::string stored = s.text(0);
  tx.commit();
  return stored;
}

std::int64_t SqliteStore::count_trials() {
  std::lock_guard lock(read_mutex_);
  Statement s = reader_->prepare("SELECT COUNT(*) FROM trials");
  s.step();
  return s.integer(0);
}

}  // namespace percept::server

#pragma once
// The storage seam of the study server (docs/study-server.md "Storage"): what the server needs
// from a database, whatever the engine. SQLite (sqlite_store.hpp) is the embedded default; other
// engines (PostgreSQL) implement the same interface and pass the same conformance suite
// (tests/unit/server/store_conformance.hpp).
//
// Two rules every store keeps:
// - Durable before confirmed: a submit's callback runs only after the transaction holding the
//   trial has committed durably (or failed); the caller never blocks on a commit.
// - The assignment policy (which condition, which item orders) lives outside the store; the
//   store runs it inside its own transaction with the counts it reads there, so that several
//   front ends on one database keep the balance and the cap.
#include <cstdint>
#include <exception>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace percept::server {

struct Participant {
  std::int64_t id = 0;
  std::string study_id;
  std::string status;  // active, completed, abandoned
  std::string condition;
  nlohmann::json assignment;  // {condition, task_order, item_orders}
  std::string language;
  nlohmann::json recruitment;
  nlohmann::json environment = nlohmann::json::object();  // browser, window, screen at start
  std::string started_at, finished_at;
  int answered = 0;               // number of tasks answered (positions 1..answered)
  std::string recruitment_id;     // the study's recruitment id (e.g. PROLIFIC_PID); "" if none
  std::int64_t last_seen_ms = 0;  // ms since the epoch: last session start, resume or answer
};

struct StoredTrial {
  std::string trial_id;
  int position = 0;
  std::string task, type, criterion;
  nlohmann::json answer;
  double client_duration_ms = 0;
  std::optional<double> server_duration_ms;
  std::string received_at;
  // What the page reported with the answer: display, playback, events, first_move_ms.
  nlohmann::json client = nlohmann::json::object();
  // What the task was when answered: practice, ends, and a catch trial's result.
  nlohmann::json task_info = nlohmann::json::object();
};

// out_of_order: an earlier position has no answer yet.
// abandoned: the researcher closed this participant (checked in the answer's transaction, so
// that a front end that caches participants never stores an answer of an abandoned one).
enum class SubmitOutcome { stored, duplicate, conflict, out_of_order, abandoned };

// What the assignment policy sees, read inside the store's transaction: per condition, the
// participants that count for the balance (completed, or active and seen at or after
// NewSession::stale_before_ms). Conditions nobody has yet are absent.
struct BalanceCounts {
  std::map<std::string, std::int64_t> per_condition;
  std::int64_t total() const {
    std::int64_t n = 0;
    for (const auto& [condition, count] : per_condition) n += count;
    return n;
  }
};

// What the policy decides: the condition and the stored assignment ({condition, task_order,
// item_orders}). std::nullopt refuses the new participant (the study is full).
struct Assignment {
  std::string condition;
  nlohmann::json assignment;
};
using AssignmentPolicy = std::function<std::optional<Assignment>(const BalanceCounts&)>;

struct NewSession {
  std::string token_hash;  // SHA-256 of the session token (the token itself is never stored)
  std::string study_id;
  std::string language;
  nlohmann::json recruitment = nlohmann::json::object();
  nlohmann::json environment = nlohmann::json::object();
  // Not empty: a participant of this study with this id is resumed (the token is added to it)
  // instead of creating a second one.
  std::string recruitment_id;
  std::int64_t now_ms = 0;           // recorded as last_seen_ms
  std::int64_t stale_before_ms = 0;  // active participants last seen earlier do not count
};

struct SessionStart {
  enum class Kind { created, resumed, full };
  Kind kind = Kind::created;
  std::optional<Participant> participant;  // absent when full
};

// Called once, from a thread of the store's, when the trial's transaction has committed (or
// failed: then `error` is set and nothing of the trial is stored). Keep it short: post the
// real work elsewhere.
using SubmitCallback = std::function<void(SubmitOutcome, std::exception_ptr error)>;

class Store {
 public:
  virtual ~Store() = default;

  // A new session: resumes the participant holding `session.recruitment_id`, or runs `policy`
  // with the balance counts inside the transaction that creates the participant (and the view
  // of its first task). Durable when it returns.
  virtual SessionStart start_session(const NewSession& session, const AssignmentPolicy& policy) = 0;
  // The participant a session token (hash) belongs to.
  virtual std::optional<Participant> find_participant(const std::string& token_hash) = 0;

  // Queues one trial and returns at once; `done` runs once its transaction has committed.
  // `completes` marks the participant completed in the same transaction; a stored trial also
  // records the next task's first view and sets last_seen_ms to the commit time.
  // duplicate: this trial_id was already stored for this participant and position (an
  // idempotent retry: nothing is written); conflict: another trial holds this position, or the
  // trial id belongs to another participant or position.
  virtual void submit_async(std::int64_t participant, StoredTrial trial, bool completes,
                            SubmitCallback done) = 0;
  // The blocking form (tests, tools): waits for the callback.
  SubmitOutcome submit(std::int64_t participant, const StoredTrial& trial, bool completes);

  // The trials of a participant in position order.
  virtual std::vector<StoredTrial> trials(std::int64_t participant) = 0;
  // Calls `visit` for each participant in id order, one at a time (memory does not grow); the
  // visitor may call trials().
  virtual void for_each_participant(const std::function<void(const Participant&)>& visit) = 0;
  // Sets the status; with only_unfinished, a completed participant is left as it is.
  virtual bool set_status(std::int64_t participant, const std::string& status,
                          bool only_unfinished = false) = 0;

  // Small study-wide values (blinding secret, admin secret hash). set_meta is durable on return.
  virtual std::optional<std::string> meta(const std::string& key) = 0;
  virtual void set_meta(const std::string& key, const std::string& value) = 0;
  // Stores `value` unless the key holds one already, atomically; returns what is stored (so
  // that front ends starting together agree on one secret). Durable on return.
  virtual std::string meta_or_set(const std::string& key, const std::string& value) = 0;

  virtual std::int64_t count_trials() = 0;
};

// How a store is opened. read_only: for `percept export` (never migrates or writes).
struct StoreOptions {
  bool read_only = false;
};

// Opens the store a `--db` string names: "postgresql://…" or "postgres://…" → the store
// registered for that scheme; anything else is a file path → SQLite.
std::unique_ptr<Store> open_store(const std::string& location, const StoreOptions& options = {});

// Registers the opener of a URL scheme ("postgresql"); open_store uses it for "scheme://…".
using StoreOpener =
    std::function<std::unique_ptr<Store>(const std::string& location, const StoreOptions&)>;
void register_store_scheme(const std::string& scheme, StoreOpener opener);

// Helpers shared by the server parts.
std::string now_iso8601();
// ms since the epoch as 2026-12-12T18:00:00.000Z.
std::string iso8601(std::int64_t ms);
std::int64_t now_ms();
std::string participant_label(std::int64_t id);  // "P0007"

}  // namespace percept::server

#pragma once
// Simulated observers answering a real `percept serve` process through its participant HTTP API,
// the way web/app.js does: GET /api/study, POST /api/session, GET /api/state, then one
// POST /api/answer per task in order (client trial ids, ties where the task allows them). The
// served study (make_simulated_study.sh) has the id "simulated-observers" and every session sets
// the recruitment parameter SIMULATED_OBSERVER, so the export cannot pass for real data.
// Validation only: tests/simulation and bench/study use it; nothing in the product does.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "observer.hpp"

namespace percept::sim {

struct RunOptions {
  std::size_t observers = 50;
  std::size_t threads = 8;        // concurrent simulated browsers
  std::uint64_t seed = 1;         // observer i draws from observer_rng(seed, its participant label)
  std::string tag = "thurstone";  // recorded as recruitment.SIMULATED_OBSERVER
  double median_duration_s = 120;  // client durations: log-normal, σ_log = 0.4
};

struct RunStats {
  std::size_t participants = 0, answers = 0;
  double seconds = 0;
  // What each observer submitted: participant label → task id → ranking (to check the export).
  std::map<std::string, std::map<std::string, Ranking>> submitted;
};

class ServedStudy {
 public:
  // Builds the study under work/study (unless it exists) and starts `percept serve` on a free
  // loopback port with a fresh database work/<db_name>.
  explicit ServedStudy(const std::filesystem::path& work, const std::string& db_name = "db.sqlite");
  ~ServedStudy();
  ServedStudy(const ServedStudy&) = delete;
  ServedStudy& operator=(const ServedStudy&) = delete;

  // Each observer answers every ranking task with the model of that task id (tasks without a
  // model: every μ = 0), fills the criteria forms and the questionnaire. Throws on any refusal.
  RunStats run_observers(const std::map<std::string, ObserverModel>& models,
                         const RunOptions& options);
  // `percept export --db … --format json -o work/<name>`; returns the path.
  std::filesystem::path export_responses(const std::string& name = "responses.jsonl") const;

  std::filesystem::path study_dir() const { return work_ / "study"; }
  std::filesystem::path manifest() const { return study_dir() / "manifest.json"; }
  unsigned short port() const;
  void stop();

 private:
  struct Server;
  std::filesystem::path work_, db_;
  std::unique_ptr<Server> server_;
};

// Runs the percept executable of this build with `args`; returns its exit status.
int run_percept_quietly(const std::vector<std::string>& args, const std::filesystem::path& log);

}  // namespace percept::sim

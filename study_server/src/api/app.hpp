#pragma once
// The study application behind the HTTP server: routes, the participant API, the admin API and
// the static folders (web pages, stimuli).
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "../http/http_server.hpp"
#include "../http/message.hpp"
#include "percept/server/store.hpp"
#include "percept/server/study.hpp"
#include "stimulus_catalogue.hpp"

namespace percept::server {

class App {
 public:
  App(const Study& study, Store& db, const std::filesystem::path& web_root,
      std::string admin_secret_hash);
  // Answers through `reply`: at once, or (an answer) once the store has committed it.
  void handle(std::shared_ptr<const http::Request> req, http::Reply reply);

 private:
  // std::nullopt: the answer comes later through the reply.
  std::optional<http::Response> route(const std::shared_ptr<const http::Request>& req,
                                      const http::Reply& reply, const std::string& path);
  // The same for every route: HTML pages for people outside /api/, no body for HEAD.
  http::Response finish(const http::Request& req, http::Response res) const;
  http::Response create_session(const http::Request& req);
  http::Response get_state(const http::Request& req);
  void post_answer(const std::shared_ptr<const http::Request>& req, const http::Reply& reply);
  http::Response answered(const http::Request& req, int position, const std::string& trial_id,
                          bool last, SubmitOutcome outcome, std::exception_ptr error);
  http::Response admin_summary(const http::Request& req);
  http::Response admin_set_status(const http::Request& req, const std::string& path);
  http::Response admin_export(const http::Request& req, const std::string& format);
  http::Response static_file(const http::Request& req, const std::filesystem::path& root,
                             const std::string& relative, const std::string& cache);

  Participant participant_of(const http::Request& req);  // from "Authorization: Bearer"
  // What the answer path needs of a token's participant and never changes (id, language,
  // assignment, task order), kept after the first lookup; the status is checked by the store
  // inside the answer's transaction (SubmitOutcome::abandoned), so a cached entry is never stale.
  struct KnownParticipant {
    Participant participant;
    std::vector<std::string> task_order;
  };
  std::shared_ptr<const KnownParticipant> known_participant(const http::Request& req);
  std::shared_ptr<const KnownParticipant> remember(const std::string& token_hash,
                                                   const Participant& p);
  void require_admin(const http::Request& req);
  nlohmann::json state_json(const Participant& p);
  nlohmann::json task_json(const Task& task, const Participant& p, int position);
  nlohmann::json display_json() const;
  // The page's ids back to the manifest's (422 naming the opaque id when it is unknown).
  std::string real_id(const std::string& opaque, const std::string& where) const;
  // A presentation (item ids, in lists at any depth) with the page's opaque ids.
  nlohmann::json blind(const nlohmann::json& ids) const;
  nlohmann::json task_info(const Task& task, const nlohmann::json& answer) const;

  const Study& study_;
  Store& db_;
  std::filesystem::path web_root_, study_root_;
  std::string admin_hash_;
  StimulusCatalogue catalogue_;  // opaque ids and URLs; the only files /stimuli/ serves
  std::map<std::string, Task> blinded_tasks_;  // each task with the ids the page is given
  std::mutex known_mutex_;
  std::unordered_map<std::string, std::shared_ptr<const KnownParticipant>> known_;  // by token hash
};

}  // namespace percept::server

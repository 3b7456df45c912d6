#include "app.hpp"

#include <cstdio>
#include <fstream>

#include <stdlib.h>
#include <unistd.h>

#include "../admin/crypto.hpp"
#include "../http/static_files.hpp"
#include "blinding.hpp"
#include "dashboard_stats.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/log.hpp"
#include "percept/server/assignment.hpp"
#include "percept/server/export.hpp"
#include "percept/server/validation.hpp"

namespace percept::server {
namespace fs = std::filesystem;
using http::bhttp::status;
using http::bhttp::verb;

namespace {

std::string bearer(const http::Request& req) {
  const auto h = req[http::bhttp::field::authorization];
  const std::string value(h.data(), h.size());
  constexpr std::string_view prefix = "Bearer ";
  if (value.size() <= prefix.size() || value.compare(0, prefix.size(), prefix) != 0) return "";
  return value.substr(prefix.size());
}

std::string text_in(const LocalText& text, const std::string& lang) {
  const auto it = text.find(lang);
  return it != text.end() ? it->second : (text.empty() ? "" : text.begin()->second);
}

// {"code", "redirect"} or null.
nlohmann::json exit_json(const std::optional<ExitCode>& exit) {
  if (!exit) return nullptr;
  return {{"code", exit->code}, {"redirect", exit->redirect}};
}

nlohmann::json parse_body_object(const http::Request& req) {
  nlohmann::json j = nlohmann::json::parse(req.body(), nullptr, false);
  if (j.is_discarded()) throw RequestError(400, "bad_request", "the body is not valid JSON");
  if (!j.is_object()) throw RequestError(400, "bad_request", "the body must be a JSON object");
  return j;
}

}  // namespace

App::App(const Study& study, Store& db, const fs::path& web_root, std::string admin_hash)
    : study_(study),
      db_(db),
      web_root_(fs::canonical(web_root)),
      study_root_(fs::canonical(study.dir)),
      admin_hash_(std::move(admin_hash)),
      catalogue_(study, blinding_secret(db)) {
  for (const Task& task : study_.tasks) {
    Task blinded = task;
    for (auto& id : blinded.items) id = catalogue_.item(id).id;
    blinded_tasks_.emplace(task.id, std::move(blinded));
  }
}

namespace {

bool is_api(std::string_view target) { return target.rfind("/api/", 0) == 0; }

// The methods an /api/ path answers ("" when there is no such endpoint).
std::string_view allowed_methods(const std::string& path) {
  for (const char* p : {"/api/health", "/api/study", "/api/state", "/api/admin/summary",
                        "/api/admin/export.json", "/api/admin/export.csv"})
    if (path == p) return "GET, HEAD";
  if (path == "/api/session" || path == "/api/answer") return "POST";
  if (path.rfind("/api/admin/participants/", 0) == 0) return "POST";
  return "";
}

bool allows(std::string_view allowed, verb method) {
  if (method == verb::post) return allowed == "POST";
  return (method == verb::get || method == verb::head) && allowed == "GET, HEAD";
}

}  // namespace

void App::handle(std::shared_ptr<const http::Request> req, http::Reply reply) {
  const auto target = std::string_view(req->target().data(), req->target().size());
  std::optional<http::Response> res;
  try {
    if (req->version() >= 11 && req->find(http::bhttp::field::host) == req->end())
      throw RequestError(400, "no_host", "an HTTP/1.1 request needs a Host header");
    if (target.empty() || target[0] != '/')
      throw RequestError(400, "bad_target", "the request target must be an absolute path");
    const auto path = http::decode_path(target);
    if (!path) throw RequestError(400, "bad_path", "the path has a malformed escape or a NUL byte");
    res = route(req, reply, *path);
  } catch (const RequestError& e) {
    res = http::error_response(*req, static_cast<status>(e.status), e.code, e.what());
  }
  if (res) reply(finish(*req, std::move(*res)));
}

http::Response App::finish(const http::Request& req, http::Response res) const {
  const auto target = std::string_view(req.target().data(), req.target().size());
  // People get a page, programs JSON: outside /api/, an error is a short HTML page.
  if (!is_api(target))
    if (auto* r = std::get_if<http::StringResponse>(&res); r && r->result_int() >= 400) {
      auto page = http::html_error_response(req, r->result());
      for (const auto field : {http::bhttp::field::allow, http::bhttp::field::content_range})
        if (r->find(field) != r->end()) page.set(field, r->at(field));
      res = std::move(page);
    }
  http::drop_body_for_head(req.method(), res);
  const bool host = req.version() < 11 || req.find(http::bhttp::field::host) != req.end();
  if (!host) std::visit([](auto& r) { r.keep_alive(false); }, res);  // a broken client: close
  return res;
}

std::optional<http::Response> App::route(const std::shared_ptr<const http::Request>& request,
                                         const http::Reply& reply, const std::string& path) {
  const http::Request& req = *request;
  const bool get = req.method() == verb::get || req.method() == verb::head;
  if (path.rfind("/api/", 0) == 0) {
    const std::string_view allowed = allowed_methods(path);
    if (allowed.empty()) throw RequestError(404, "not_found", "there is no such API endpoint");
    if (!allows(allowed, req.method())) {
      auto res = http::error_response(req, status::method_not_allowed, "method_not_allowed",
                                      std::string("this endpoint answers ").append(allowed));
      res.set(http::bhttp::field::allow, allowed);
      return res;
    }
    if (path == "/api/health") return http::json_response(req, status::ok, {{"ok", true}});
    if (path == "/api/study") {
      nlohmann::json texts = nlohmann::json::object();
      for (const auto& [key, text] : study_.texts) texts[key] = text;
      return http::json_response(req, status::ok,
                                 {{"id", study_.id},
                                  {"languages", study_.languages},
                                  {"recruitment_params", study_.recruitment_params},
                                  {"texts", texts},
                                  {"display", display_json()},
                                  {"log_events", study_.log_events},
                                  {"return", exit_json(study_.return_code)},
                                  {"screen_out", exit_json(study_.screen_out_code)}});
    }
    if (path == "/api/session") return create_session(req);
    if (path == "/api/state") return get_state(req);
    if (path == "/api/answer") {
      post_answer(request, reply);
      return std::nullopt;
    }
    if (path == "/api/admin/summary") return admin_summary(req);
    if (path == "/api/admin/export.json") return admin_export(req, "json");
    if (path == "/api/admin/export.csv") return admin_export(req, "csv");
    return admin_set_status(req, path);
  }
  if (!get) {
    auto res = http::error_response(req, status::method_not_allowed, "method_not_allowed",
                                    "only GET and HEAD serve files");
    res.set(http::bhttp::field::allow, "GET, HEAD");
    return res;
  }
  if (path.rfind("/stimuli/", 0) == 0) {
    // Only the opaque URLs; their content never changes (a new content is a new URL).
    const ServedFile* file = catalogue_.file_at(path);
    if (!file) throw RequestError(404, "not_found", "no such stimulus file");
    return static_file(req, study_root_, file->path, "public, max-age=31536000, immutable");
  }
  if (path == "/" || path == "/index.html")
    return static_file(req, web_root_, "index.html", "no-cache");
  if (path == "/admin" || path == "/admin/")
    return static_file(req, web_root_, "admin.html", "no-cache");
  return static_file(req, web_root_, path.substr(1), "no-cache");
}

http::Response App::static_file(const http::Request& req, const fs::path& root,
                                const std::string& relative, const std::string& cache) {
  const auto file = http::resolve_inside(root, relative);
  if (!file) throw RequestError(404, "not_found", "no such file");
  return http::serve_file(req, *file, cache);
}

Participant App::participant_of(const http::Request& req) {
  const std::string token = bearer(req);
  if (token.empty())
    throw RequestError(401, "no_session", "this request needs 'Authorization: Bearer <token>'");
  auto p = db_.find_participant(crypto::sha256_hex(token));
  if (!p) throw RequestError(401, "unknown_session", "this session token is not known");
  return *p;
}

std::shared_ptr<const App::KnownParticipant> App::known_participant(const http::Request& req) {
  const std::string token = bearer(req);
  if (token.empty())
    throw RequestError(401, "no_session", "this request needs 'Authorization: Bearer <token>'");
  const std::string hash = crypto::sha256_hex(token);
  {
    std::lock_guard lock(known_mutex_);
    if (const auto it = known_.find(hash); it != known_.end()) return it->second;
  }
  const auto p = db_.find_participant(hash);
  if (!p) throw RequestError(401, "unknown_session", "this session token is not known");
  return remember(hash, *p);
}

std::shared_ptr<const App::KnownParticipant> App::remember(const std::string& token_hash,
                                                           const Participant& p) {
  auto known = std::make_shared<KnownParticipant>();
  known->task_order = p.assignment["task_order"].get<std::vector<std::string>>();
  known->participant = p;
  constexpr std::size_t bound = 100000;  // about 1 KiB each: memory stays bounded
  std::lock_guard lock(known_mutex_);
  if (known_.size() >= bound) known_.clear();
  known_.emplace(token_hash, known);
  return known;
}

void App::require_admin(const http::Request& req) {
  const std::string secret = bearer(req);
  if (secret.empty() || !crypto::constant_time_equal(crypto::sha256_hex(secret), admin_hash_))
    throw RequestError(401, "not_admin", "the admin secret is missing or wrong");
}

http::Response App::create_session(const http::Request& req) {
  const SessionRequest body = parse_session_request(req.body());
  std::string language = study_.languages.front();
  if (!body.language.empty()) {
    language = body.language;
    bool known = false;
    for (const auto& l : study_.languages) known = known || l == language;
    if (!known)
      throw RequestError(422, "bad_language",
                         "this study has no language '" + language.substr(0, 16) + "'");
  }
  // Recruitment holds URL parameters: only the study's are kept, others are ignored.
  nlohmann::json recruitment = nlohmann::json::object();
  for (const auto& key : study_.recruitment_params)
    if (body.recruitment.contains(key)) {
      const auto& v = body.recruitment[key];
      if (!v.is_string() || v.get<std::string>().size() > 200)
        throw RequestError(400, "bad_request",
                           "'recruitment." + key + "' must be a string of at most 200 bytes");
      recruitment[key] = v;
    }
  const std::string token = crypto::random_hex(32);
  NewSession session;
  session.token_hash = crypto::sha256_hex(token);
  session.study_id = study_.id;
  session.language = language;
  session.recruitment = recruitment;
  session.environment = body.environment;
  // One participant per person: a second start with the same id resumes the first.
  if (!study_.recruitment_id.empty() && recruitment.contains(study_.recruitment_id))
    session.recruitment_id = recruitment[study_.recruitment_id].get<std::string>();
  session.now_ms = now_ms();
  session.stale_before_ms =
      study_.inactivity_timeout_minutes > 0
          ? session.now_ms - static_cast<std::int64_t>(study_.inactivity_timeout_minutes * 60000)
          : 0;
  const SessionStart start =
      db_.start_session(session, balanced_assignment(study_, study_.max_participants));
  if (start.kind == SessionStart::Kind::full) {
    auto res = http::error_response(req, status::conflict, "study_full",
                                    "this study has all the participants it needs");
    nlohmann::json body_json = nlohmann::json::parse(res.body());
    body_json["return"] = exit_json(study_.return_code);
    res.body() = body_json.dump();
    res.prepare_payload();
    return res;
  }
  const Participant& p = *start.participant;
  remember(session.token_hash, p);
  const bool resumed = start.kind == SessionStart::Kind::resumed;
  log::debug((resumed ? "resumed participant " : "new participant ") + participant_label(p.id) +
             " (" + p.condition + ")");
  return http::json_response(req, resumed ? status::ok : status::created,
                             {{"token", token}, {"resumed", resumed}, {"state", state_json(p)}});
}

http::Response App::get_state(const http::Request& req) {
  return http::json_response(req, status::ok, state_json(participant_of(req)));
}

nlohmann::json App::task_json(const Task& task, const Participant& p, int position) {
  nlohmann::json t = {{"position", position},
                      {"id", task.id},
                      {"type", task.type()},
                      {"prompt", text_in(task.prompt, p.language)},
                      {"answered", position <= p.answered},
                      {"practice", task.practice}};
  const auto& orders = p.assignment["item_orders"];
  const PageContext ctx{p.language,
                        [this](const std::string& id) { return catalogue_.item_json(id); }};
  task.kind->page(task, orders.contains(task.id) ? orders[task.id] : nlohmann::json(), ctx, t);
  return t;
}

nlohmann::json App::display_json() const {
  const Display& d = study_.display;
  return {{"scale", d.scale}, {"min_viewport", d.min_viewport}, {"phones", d.phones}};
}

nlohmann::json App::blind(const nlohmann::json& ids) const {
  if (ids.is_string()) return catalogue_.item(ids.get<std::string>()).id;
  if (!ids.is_array()) return ids;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : ids) out.push_back(blind(v));
  return out;
}

std::string App::real_id(const std::string& opaque, const std::string& where) const {
  const std::string* real = catalogue_.real_id(opaque);
  if (!real)
    throw RequestError(422, "invalid_answer",
                       where + " '" + opaque.substr(0, 64) + "' is not an item of this study");
  return *real;
}

// Stored with the trial, so that the export needs no study definition: practice, and what the
// kind adds (a ranking: the ends in the study's first language, a catch trial's result).
nlohmann::json App::task_info(const Task& task, const nlohmann::json& answer) const {
  nlohmann::json info = {{"practice", task.practice}};
  task.kind->stored_info(task, answer, study_.languages.front(), info);
  return info;
}

nlohmann::json App::state_json(const Participant& p) {
  nlohmann::json texts = nlohmann::json::object();
  for (const auto& [key, text] : study_.texts) texts[key] = text_in(text, p.language);
  nlohmann::json tasks = nlohmann::json::array();
  const auto order = p.assignment["task_order"].get<std::vector<std::string>>();
  for (std::size_t i = 0; i < order.size(); ++i)
    tasks.push_back(task_json(study_.task(order[i]), p, static_cast<int>(i + 1)));
  nlohmann::json state = {{"participant", participant_label(p.id)},
                          {"status", p.status},
                          {"language", p.language},
                          {"languages", study_.languages},
                          {"texts", texts},
                          {"answered", p.answered},
                          {"tasks", tasks},
                          {"display", display_json()},
                          {"log_events", study_.log_events}};
  // The completion code only once the server holds every answer.
  if (p.status == "completed")
    state["completion"] = {{"code", study_.completion_code},
                           {"redirect", study_.completion_redirect}};
  return state;
}

void App::post_answer(const std::shared_ptr<const http::Request>& request,
                      const http::Reply& reply) {
  const http::Request& req = *request;
  const auto known = known_participant(req);
  const Participant& p = known->participant;
  const AnswerRequest answer = parse_answer_request(req.body());
  const auto& order = known->task_order;
  if (answer.position > static_cast<int>(order.size()))
    throw RequestError(422, "bad_position",
                       "this participant has only " + std::to_string(order.size()) + " tasks");
  const std::string& task_id = order[static_cast<std::size_t>(answer.position - 1)];
  if (answer.task != task_id)
    throw RequestError(422, "wrong_task",
                       "position " + std::to_string(answer.position) + " is task '" + task_id +
                           "', not '" + answer.task.substr(0, 64) + "'");
  const Task& task = study_.task(task_id);
  const auto& orders = p.assignment["item_orders"];
  const Task& blinded = blinded_tasks_.at(task_id);
  StoredTrial trial;
  trial.trial_id = answer.trial_id;
  trial.position = answer.position;
  trial.task = task_id;
  trial.type = task.type();
  trial.criterion = task.criterion;
  // Validated against the ids the page was given, so that every message names only those.
  const nlohmann::json shown =
      blind(orders.contains(task_id) ? orders[task_id] : nlohmann::json(task.items));
  trial.answer = task.kind->unblind(validate_payload(blinded, answer.payload, shown),
                                    [this](const std::string& opaque, const std::string& where) {
                                      return real_id(opaque, where);
                                    });
  trial.client_duration_ms = answer.client_duration_ms;
  trial.client = answer.client;
  if (trial.client.contains("events")) try {
      for (std::size_t i = 0; i < trial.client["events"].size(); ++i) {
        auto& e = trial.client["events"][i];
        if (e.contains("item"))
          e["item"] =
              real_id(e["item"].get<std::string>(), "events[" + std::to_string(i) + "].item");
      }
    } catch (const RequestError& e) {  // a report, like those parse_answer_request leaves out
      trial.client.erase("events");
      trial.client["report_errors"].push_back(e.what());
    }
  trial.task_info = task_info(task, trial.answer);
  const bool last = answer.position == static_cast<int>(order.size());
  // Answered from the commit's callback, on this connection's strand: no thread waits.
  const std::int64_t id = p.id;
  db_.submit_async(id, std::move(trial), last,
                   [this, request, reply, position = answer.position, trial_id = answer.trial_id,
                    last](SubmitOutcome outcome, std::exception_ptr error) {
                     reply.later([=, this] {
                       return finish(*request,
                                     answered(*request, position, trial_id, last, outcome, error));
                     });
                   });
}

// Only what the page needs after an answer (docs/formats.md): it has the tasks from the state
// it loaded, so the whole state is not sent again (that was most of the server's CPU time).
http::Response App::answered(const http::Request& req, int position, const std::string& trial_id,
                             bool last, SubmitOutcome outcome, std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
    if (outcome == SubmitOutcome::conflict)
      throw RequestError(409, "conflict",
                         "position " + std::to_string(position) +
                             " already has another answer (or this trial id belongs to another)");
    if (outcome == SubmitOutcome::abandoned)
      throw RequestError(409, "abandoned", "this session was closed by the researcher");
    if (outcome == SubmitOutcome::out_of_order)
      throw RequestError(
          409, "out_of_order",
          "the tasks before position " + std::to_string(position) + " must be answered first");
    int answered_count = position;  // stored: the store checked it was the next position
    std::string participant_status;
    if (outcome == SubmitOutcome::stored) {
      participant_status = last ? "completed" : "active";  // the store checked: not abandoned
    } else {  // a duplicate: where the participant stands now
      const Participant p = *db_.find_participant(crypto::sha256_hex(bearer(req)));
      answered_count = p.answered;
      participant_status = p.status;
    }
    nlohmann::json body = {{"stored", outcome == SubmitOutcome::stored ? "new" : "duplicate"},
                           {"trial_id", trial_id},
                           {"answered", answered_count},
                           {"status", participant_status}};
    // The completion code only once the server holds every answer.
    if (participant_status == "completed")
      body["completion"] = {{"code", study_.completion_code},
                            {"redirect", study_.completion_redirect}};
    return http::json_response(req, status::ok, body);
  } catch (const RequestError& e) {
    return http::error_response(req, static_cast<status>(e.status), e.code, e.what());
  }
}

http::Response App::admin_summary(const http::Request& req) {
  require_admin(req);
  return http::json_response(req, status::ok, dashboard_summary(study_, db_));
}

// POST /api/admin/participants/P0007/status {"status": "abandoned" | "active"}: a participant
// marked abandoned no longer counts for the balance of conditions and cannot answer.
http::Response App::admin_set_status(const http::Request& req, const std::string& path) {
  require_admin(req);
  const std::string prefix = "/api/admin/participants/", suffix = "/status";
  if (path.size() <= prefix.size() + suffix.size() + 1 || path[prefix.size()] != 'P' ||
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0)
    throw RequestError(404, "not_found", "expected /api/admin/participants/P<number>/status");
  const std::string digits =
      path.substr(prefix.size() + 1, path.size() - prefix.size() - 1 - suffix.size());
  if (digits.empty() || digits.size() > 12 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    throw RequestError(404, "not_found", "no such participant");
  const nlohmann::json body = parse_body_object(req);
  for (auto k = body.begin(); k != body.end(); ++k)
    if (k.key() != "status")
      throw RequestError(400, "bad_request",
                         std::string("unknown key '").append(k.key(), 0, 64).append("'"));
  const auto it = body.find("status");
  if (it == body.end() || !it->is_string())
    throw RequestError(400, "bad_request", "'status' must be a string");
  if (*it != "abandoned" && *it != "active")
    throw RequestError(422, "bad_status", "'status' must be \"abandoned\" or \"active\"");
  if (!db_.set_status(std::stoll(digits), it->get<std::string>(), /*only_unfinished=*/true))
    throw RequestError(404, "not_found", "no such participant, or it has completed");
  return http::json_response(
      req, status::ok,
      {{"participant", path.substr(prefix.size(), digits.size() + 1)}, {"status", *it}});
}

http::Response App::admin_export(const http::Request& req, const std::string& format) {
  require_admin(req);
  // Written to a temporary file first, then streamed from it: memory stays small.
  char name[] = "/tmp/percept-export-XXXXXX";
  const int fd = mkstemp(name);
  if (fd < 0) throw RequestError(500, "export_failed", "no temporary file for the export");
  ::close(fd);
  {
    std::ofstream out(name, std::ios::binary);
    export_responses(db_, format == "csv" ? ExportFormat::csv : ExportFormat::json, out);
  }
  http::Response res = http::serve_file(req, name, "no-store");
  ::unlink(name);  // the open file body keeps it readable
  std::visit(
      [&](auto& r) {
        r.set(http::bhttp::field::content_type,
              format == "csv" ? "text/csv; charset=utf-8" : "application/x-ndjson");
        r.set(http::bhttp::field::content_disposition,
              "attachment; filename=\"" + study_.id + "-responses." +
                  (format == "csv" ? "csv" : "jsonl") + "\"");
        r.erase(http::bhttp::field::etag);
      },
      res);
  return res;
}

}  // namespace percept::server

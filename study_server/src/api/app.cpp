#include "app.hpp"

#include <cstdio>
#include <fstream>

#include <stdlib.h>
#include <unistd.h>

#include "../admin/crypto.hpp"
#include "../http/static_files.hpp"
#include "dashboard_stats.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/log.hpp"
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

nlohmann::json parse_body_object(const http::Request& req) {
  nlohmann::json j = nlohmann::json::parse(req.body(), nullptr, false);
  if (j.is_discarded()) throw RequestError(400, "bad_request", "the body is not valid JSON");
  if (!j.is_object()) throw RequestError(400, "bad_request", "the body must be a JSON object");
  return j;
}

}  // namespace

App::App(const Study& study, Database& db, const fs::path& web_root, std::string admin_hash)
    : study_(study),
      db_(db),
      web_root_(fs::canonical(web_root)),
      study_root_(fs::canonical(study.dir)),
      admin_hash_(std::move(admin_hash)) {
  for (const auto& [id, s] : study.stimuli)
    for (const auto& [role, f] : s.files) stimulus_paths_.insert(f.path);
}

http::Response App::handle(const http::Request& req) {
  const auto target = std::string_view(req.target().data(), req.target().size());
  try {
    if (target.empty() || target[0] != '/')
      throw RequestError(400, "bad_target", "the request target must be an absolute path");
    const auto path = http::decode_path(target);
    if (!path) throw RequestError(400, "bad_path", "the path has a malformed escape or a NUL byte");
    return route(req, *path);
  } catch (const RequestError& e) {
    return http::error_response(req, static_cast<status>(e.status), e.code, e.what());
  }
}

http::Response App::route(const http::Request& req, const std::string& path) {
  const bool get = req.method() == verb::get || req.method() == verb::head;
  const bool post = req.method() == verb::post;
  if (path.rfind("/api/", 0) == 0) {
    if (path == "/api/health" && get) return http::json_response(req, status::ok, {{"ok", true}});
    if (path == "/api/study" && get) {
      nlohmann::json texts = nlohmann::json::object();
      for (const auto& [key, text] : study_.texts) texts[key] = text;
      return http::json_response(req, status::ok,
                                 {{"id", study_.id},
                                  {"languages", study_.languages},
                                  {"recruitment_params", study_.recruitment_params},
                                  {"texts", texts}});
    }
    if (path == "/api/session" && post) return create_session(req);
    if (path == "/api/state" && get) return get_state(req);
    if (path == "/api/answer" && post) return post_answer(req);
    if (path == "/api/admin/summary" && get) return admin_summary(req);
    if (path == "/api/admin/export.json" && get) return admin_export(req, "json");
    if (path == "/api/admin/export.csv" && get) return admin_export(req, "csv");
    throw RequestError(404, "not_found", "there is no such API endpoint (or not for this method)");
  }
  if (!get) throw RequestError(405, "method_not_allowed", "only GET and HEAD serve files");
  if (path.rfind("/stimuli/", 0) == 0) {
    const std::string relative = path.substr(std::string("/stimuli/").size());
    if (!stimulus_paths_.count(relative))
      throw RequestError(404, "not_found", "no such stimulus file");
    return static_file(req, study_root_, relative, "public, max-age=3600");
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

void App::require_admin(const http::Request& req) {
  const std::string secret = bearer(req);
  if (secret.empty() || !crypto::constant_time_equal(crypto::sha256_hex(secret), admin_hash_))
    throw RequestError(401, "not_admin", "the admin secret is missing or wrong");
}

http::Response App::create_session(const http::Request& req) {
  const nlohmann::json body = parse_body_object(req);
  std::string language = study_.languages.front();
  if (body.contains("language")) {
    if (!body["language"].is_string())
      throw RequestError(400, "bad_request", "'language' must be a string");
    language = body["language"].get<std::string>();
    bool known = false;
    for (const auto& l : study_.languages) known = known || l == language;
    if (!known)
      throw RequestError(422, "bad_language",
                         "this study has no language '" + language.substr(0, 16) + "'");
  }
  nlohmann::json recruitment = nlohmann::json::object();
  if (body.contains("recruitment")) {
    const auto& r = body["recruitment"];
    if (!r.is_object()) throw RequestError(400, "bad_request", "'recruitment' must be an object");
    for (const auto& key : study_.recruitment_params)
      if (r.contains(key)) {
        if (!r[key].is_string() || r[key].get<std::string>().size() > 200)
          throw RequestError(422, "bad_recruitment", "'" + key + "' must be a short string");
        recruitment[key] = r[key];
      }
  }
  const std::string token = crypto::random_hex(32);
  const Participant p =
      db_.create_participant(study_, crypto::sha256_hex(token), language, recruitment);
  log::debug("new participant " + participant_label(p.id) + " (" + p.condition + ")");
  return http::json_response(req, status::created, {{"token", token}, {"state", state_json(p)}});
}

http::Response App::get_state(const http::Request& req) {
  return http::json_response(req, status::ok, state_json(participant_of(req)));
}

nlohmann::json App::task_json(const Task& task, const Participant& p, int position) {
  const std::string& lang = p.language;
  nlohmann::json t = {{"position", position},
                      {"id", task.id},
                      {"type", to_string(task.type)},
                      {"prompt", text_in(task.prompt, lang)},
                      {"answered", position <= p.answered}};
  const auto& orders = p.assignment["item_orders"];
  const std::vector<std::string> items =
      orders.contains(task.id) ? orders[task.id].get<std::vector<std::string>>() : task.items;
  if (task.is_ranking() || task.type == TaskType::criteria_form) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& id : items) {
      const Stimulus& s = study_.stimuli.at(id);
      nlohmann::json files = nlohmann::json::object();
      for (const auto& [role, f] : s.files) files[role] = "/stimuli/" + f.path;
      nlohmann::json item = {{"id", id}, {"kind", s.kind}, {"files", files}};
      if (s.attributes.contains("fps")) item["fps"] = s.attributes["fps"];
      if (s.attributes.contains("width")) item["width"] = s.attributes["width"];
      if (s.attributes.contains("height")) item["height"] = s.attributes["height"];
      list.push_back(item);
    }
    t["items"] = list;
  }
  if (task.is_ranking()) {
    t["criterion"] = task.criterion;
    t["max_per_column"] = task.type == TaskType::row_ranking ? 1 : task.max_per_column;
  }
  if (task.type == TaskType::criteria_form) t["criteria"] = task.criteria;
  if (task.type == TaskType::questionnaire) {
    nlohmann::json qs = nlohmann::json::array();
    for (const auto& q : task.questions)
      qs.push_back({{"id", q.id},
                    {"kind", q.kind},
                    {"label", text_in(q.label, lang)},
                    {"options", q.options},
                    {"required", q.required}});
    t["questions"] = qs;
  }
  return t;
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
                          {"tasks", tasks}};
  // The completion code only once the server holds every answer.
  if (p.status == "completed")
    state["completion"] = {{"code", study_.completion_code},
                           {"redirect", study_.completion_redirect}};
  return state;
}

http::Response App::post_answer(const http::Request& req) {
  Participant p = participant_of(req);
  const AnswerRequest answer = parse_answer_request(req.body());
  if (p.status == "abandoned")
    throw RequestError(409, "abandoned", "this session was closed by the researcher");
  const auto order = p.assignment["task_order"].get<std::vector<std::string>>();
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
  const std::vector<std::string> shown =
      orders.contains(task_id) ? orders[task_id].get<std::vector<std::string>>() : task.items;
  StoredTrial trial;
  trial.trial_id = answer.trial_id;
  trial.position = answer.position;
  trial.task = task_id;
  trial.type = to_string(task.type);
  trial.criterion = task.criterion;
  trial.answer = validate_payload(task, answer.payload, shown);
  trial.client_duration_ms = answer.client_duration_ms;
  const bool last = answer.position == static_cast<int>(order.size());
  const SubmitOutcome outcome = db_.submit(p.id, trial, last);
  if (outcome == SubmitOutcome::conflict)
    throw RequestError(409, "conflict",
                       "position " + std::to_string(answer.position) +
                           " already has another answer (or this trial id belongs to another)");
  if (outcome == SubmitOutcome::out_of_order)
    throw RequestError(
        409, "out_of_order",
        "the tasks before position " + std::to_string(answer.position) + " must be answered first");
  p = *db_.find_participant(crypto::sha256_hex(bearer(req)));
  return http::json_response(req, status::ok,
                             {{"stored", outcome == SubmitOutcome::stored ? "new" : "duplicate"},
                              {"trial_id", trial.trial_id},
                              {"state", state_json(p)}});
}

http::Response App::admin_summary(const http::Request& req) {
  require_admin(req);
  return http::json_response(req, status::ok, dashboard_summary(study_, db_));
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

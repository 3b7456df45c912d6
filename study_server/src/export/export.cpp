#include "percept/server/export.hpp"

#include <cstdio>
#include <ctime>

#include "../study/kinds/kind_support.hpp"
#include "percept/formats/csv.hpp"
#include "percept/formats/responses.hpp"
#include "percept/server/store.hpp"
#include "percept/server/task_kind.hpp"

namespace percept::server {
namespace {

// The kind that exports a stored trial; a type no kind has (none yet) exports as a
// questionnaire does: a form of named answers.
const TaskKind& kind_of(const StoredTrial& t) {
  const TaskKind* kind = find_task_kind(t.type);
  return kind ? *kind : task_kind("questionnaire");
}

// An ISO 8601 time, or null for 0 (unknown).
nlohmann::json iso8601_or_null(std::int64_t ms) {
  if (ms <= 0) return nullptr;
  return iso8601(ms);
}

std::optional<std::string> unless_empty(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return s;
}

// True when a catch trial of this participant failed.
bool excluded(const std::vector<StoredTrial>& stored) {
  for (const auto& t : stored)
    if (t.task_info.contains("catch") && !t.task_info["catch"].value("passed", true)) return true;
  return false;
}

// The JSON export's line of a participant (formats/responses.hpp): the envelope here, each
// trial's own fields by its kind.
formats::responses::Participant participant_record(const Participant& p,
                                                   const std::vector<StoredTrial>& stored) {
  formats::responses::Participant out;
  for (const auto& t : stored) {
    formats::responses::Trial common;
    common.task = t.task;
    common.type = t.type;
    common.position = t.position;
    common.trial_id = t.trial_id;
    common.client_duration_ms = t.client_duration_ms;
    common.server_duration_ms = t.server_duration_ms;
    common.received_at = t.received_at;
    common.practice = t.task_info.value("practice", false);
    if (t.client.contains("display")) common.display = t.client["display"];
    if (t.client.contains("playback")) common.playback = t.client["playback"];
    if (t.client.contains("events")) common.events = t.client["events"];
    if (t.client.contains("first_move_ms")) common.first_move_ms = t.client["first_move_ms"];
    if (t.client.contains("report_errors")) common.report_errors = t.client["report_errors"];
    kind_of(t).export_json(t, std::move(common), out);
  }
  out.study_id = p.study_id;
  out.participant = participant_label(p.id);
  out.status = p.status;
  out.started_at = p.started_at;
  out.finished_at = unless_empty(p.finished_at);
  if (p.recruitment.is_object())  // strings, checked when the session started
    for (const auto& [key, value] : p.recruitment.items())
      out.recruitment[key] = value.is_string() ? value.get<std::string>() : value.dump();
  out.recruitment_id = unless_empty(p.recruitment_id);
  if (p.last_seen_ms > 0) out.last_seen_at = iso8601(p.last_seen_ms);
  out.language = p.language;
  out.environment = p.environment;
  out.exclude = excluded(stored);
  const auto& a = p.assignment;  // {condition, task_order, item_orders}: the policy's
  if (a.contains("condition")) out.assignment.condition = a["condition"];
  if (a.contains("task_order")) out.assignment.task_order = a["task_order"];
  if (a.contains("item_orders")) out.assignment.item_orders = a["item_orders"];
  return out;
}

// A cell of the export: a person opens it in a spreadsheet, so formulas are defused.
std::string csv_cell(const std::string& value) {
  return formats::csv::cell(value, formats::csv::Guard::formula);
}

std::string number(double v) {
  nlohmann::json j = v;
  return j.dump();
}

// object[key], or an empty object when it is absent (the cell helpers then give empty cells).
const nlohmann::json& member(const nlohmann::json& object, const char* key) {
  static const nlohmann::json none = nlohmann::json::object();
  return object.is_object() && object.contains(key) ? object[key] : none;
}

// The cells of a row's part, each CSV-quoted and after a comma.
template <std::size_t N>
std::string comma_cells(const std::string (&cells)[N]) {
  std::string out;
  for (const auto& c : cells) out.append(",").append(csv_cell(c));
  return out;
}

// A scalar of the page's reports as a cell; empty when absent or not a scalar.
std::string report_cell(const nlohmann::json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return "";
  const auto& v = object[key];
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean() || v.is_number()) return v.dump();
  return "";
}

std::string pair_cell(const nlohmann::json& object, const char* key, std::size_t i) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_array()) return "";
  return object[key].size() > i ? object[key][i].dump() : "";
}

// The columns appended for issue #15, in the order of the header.
std::string report_cells(const StoredTrial& t) {
  const auto& info = t.task_info;
  const auto& display = member(t.client, "display");
  const auto& playback = member(t.client, "playback");
  const auto& ends = member(info, "ends");
  const auto& catch_result = member(info, "catch");
  const std::string cells[] = {info.value("practice", false) ? "true" : "false",
                               report_cell(catch_result, "passed"),
                               report_cell(ends, "first"),
                               pair_cell(display, "viewport", 0),
                               pair_cell(display, "viewport", 1),
                               report_cell(display, "device_pixel_ratio"),
                               report_cell(display, "fullscreen"),
                               report_cell(display, "layout"),
                               report_cell(display, "scale"),
                               report_cell(playback, "spread_max_ms"),
                               report_cell(playback, "spread_p95_ms"),
                               report_cell(playback, "dropped_frames"),
                               report_cell(playback, "seeks"),
                               report_cell(playback, "stalls"),
                               report_cell(t.client, "first_move_ms")};
  return comma_cells(cells);
}

using kinds::json_cell;

// The columns appended for issue #19, after first_move_ms: what the JSON export has and the
// columns before do not. `row_type` says what a row is: a ranked item, a criteria check box or
// text, a questionnaire answer.
const char* const appended_header =
    ",row_type,trial_id,field,value,language,started_at,finished_at,last_seen_at,exclude,"
    "recruitment_id,recruitment,environment,task_order,item_order,position_last,"
    "catch_discordant_pairs,catch_tolerance,screen_w,screen_h,playback_clips,playback_samples,"
    "playback_in_sync_share,presented_frames,events,report_errors";

// The appended columns, in three parts computed once each: what the row says (row_type, trial_id,
// field, value), what the participant says, what the trial says.
std::string participant_cells(const Participant& p, bool exclude) {
  const std::string cells[] = {
      p.language,
      p.started_at,
      p.finished_at,
      json_cell(iso8601_or_null(p.last_seen_ms)),
      exclude ? "true" : "false",
      p.recruitment_id,
      json_cell(p.recruitment),
      json_cell(p.environment),
      p.assignment.contains("task_order") ? json_cell(p.assignment["task_order"]) : ""};
  return comma_cells(cells);
}

std::string trial_cells(const Participant& p, const StoredTrial& t) {
  const auto& info = t.task_info;
  const auto& display = member(t.client, "display");
  const auto& playback = member(t.client, "playback");
  const auto& ends = member(info, "ends");
  const auto& catch_result = member(info, "catch");
  const auto& orders = member(p.assignment, "item_orders");
  const std::string cells[] = {
      orders.contains(t.task) ? json_cell(orders[t.task]) : "",
      report_cell(ends, "last"),
      report_cell(catch_result, "discordant_pairs"),
      report_cell(catch_result, "tolerance"),
      pair_cell(display, "screen", 0),
      pair_cell(display, "screen", 1),
      report_cell(playback, "clips"),
      report_cell(playback, "samples"),
      report_cell(playback, "in_sync_share"),
      report_cell(playback, "presented_frames"),
      t.client.contains("events") ? json_cell(t.client["events"]) : "",
      t.client.contains("report_errors") ? json_cell(t.client["report_errors"]) : ""};
  return comma_cells(cells);
}

}  // namespace

std::size_t export_responses(Store& db, ExportFormat format, std::ostream& out) {
  std::size_t count = 0;
  if (format == ExportFormat::csv)
    out << "participant,status,condition,task,type,criterion,position,item,rank_position,"
           "tied_with,client_duration_ms,server_duration_ms,received_at,practice,catch_passed,"
           "position_1,viewport_w,viewport_h,device_pixel_ratio,fullscreen,layout,scale,"
           "playback_spread_max_ms,playback_spread_p95_ms,dropped_frames,seeks,stalls,"
           "first_move_ms"
        << appended_header << '\n';
  db.for_each_participant([&](const Participant& p) {
    ++count;
    const std::vector<StoredTrial> stored = db.trials(p.id);
    if (format == ExportFormat::json) {
      formats::responses::write_line(out, participant_record(p, stored));
      return;
    }
    const std::string who = participant_label(p.id);
    const std::string participant_part = participant_cells(p, excluded(stored));
    for (const auto& t : stored) {
      // Everything but the row's own cells is the trial's: built once, not once per row.
      const std::string begin = csv_cell(who) + ',' + csv_cell(p.status) + ',' +
                                csv_cell(p.condition) + ',' + csv_cell(t.task) + ',' +
                                csv_cell(t.type) + ',' + csv_cell(t.criterion) + ',' +
                                std::to_string(t.position) + ',';
      const std::string end = ',' + number(t.client_duration_ms) + ',' +
                              (t.server_duration_ms ? number(*t.server_duration_ms) : "") + ',' +
                              csv_cell(t.received_at) + report_cells(t);
      const std::string trial_part = trial_cells(p, t);
      kind_of(t).csv_rows(t, [&](const CsvRow& row) {
        const std::string row_part[] = {row.row_type, t.trial_id, row.field, row.value};
        out << begin << csv_cell(row.item) << ',' << csv_cell(row.rank_position) << ','
            << csv_cell(row.tied_with) << end << comma_cells(row_part) << participant_part
            << trial_part << '\n';
      });
    }
  });
  out.flush();
  return count;
}

}  // namespace percept::server

#pragma once
// What the admin dashboard shows: participants, completion, durations, and per ranking task
// the live Kendall's W and thesis z-scores (from the analysis library).
#include <nlohmann/json.hpp>

namespace percept::server {

struct Study;
class Database;

nlohmann::json dashboard_summary(const Study& study, Database& db);

}  // namespace percept::server

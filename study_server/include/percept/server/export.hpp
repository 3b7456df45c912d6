#pragma once
// The responses export (docs/formats.md "Responses export"): JSON Lines, one object per
// participant, or CSV, one row per (participant, trial, item). Streamed: one participant is in
// memory at a time.
#include <ostream>
#include <string>

namespace percept::server {

class Store;

enum class ExportFormat { json, csv };

// Writes every participant of `db`; returns how many were written.
std::size_t export_responses(Store& db, ExportFormat format, std::ostream& out);

}  // namespace percept::server

#pragma once
// Batch mode: the chosen metrics for every `pair` item of a stimulus manifest (docs/formats.md),
// written as a CSV with columns id, group, then one per metric (docs/metrics.md).
#include <filesystem>
#include <string>
#include <vector>

namespace percept::metrics {

struct PairItem {
  std::string id;
  std::string group;
  std::filesystem::path original;  // resolved against the manifest's folder
  std::filesystem::path distorted;
};

// The items of kind "pair"; errors name the manifest path and the JSON path.
std::vector<PairItem> read_pair_items(const std::filesystem::path& manifest);

struct BatchTable {
  std::vector<std::string> metrics;
  std::vector<PairItem> items;
  std::vector<std::vector<double>> values;  // values[item][metric]
};

// Computes `metrics` (names of registry.hpp) for every item, items in parallel on `threads`
// threads (0 = all cores), with a progress bar. Unknown metric names are a UsageError.
BatchTable run_batch(const std::vector<PairItem>& items, const std::vector<std::string>& metrics,
                     unsigned threads = 0);

// A number as every metrics output prints it: 17 significant digits (round-trip), non-finite
// values spelled inf, -inf, nan (what strtod reads back).
std::string format_number(double v);

// CSV: header "id,group,<metric>...", numbers by format_number, text cells by the formats
// codec without the formula guard (only programs read it).
void write_csv(const std::filesystem::path& file, const BatchTable& table);

}  // namespace percept::metrics

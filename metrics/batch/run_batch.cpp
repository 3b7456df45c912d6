#include <cmath>
#include <cstdio>
#include <fstream>

#include "../common/parallel.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/progress.hpp"
#include "percept/formats/csv.hpp"
#include "percept/metrics/batch.hpp"
#include "percept/metrics/image_io.hpp"
#include "percept/metrics/registry.hpp"

namespace percept::metrics {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

BatchTable run_batch(const std::vector<PairItem>& items, const std::vector<std::string>& metrics,
                     unsigned threads) {
  std::vector<const MetricSpec*> specs;
  for (const auto& name : metrics) {
    const MetricSpec* spec = find_metric(name);
    if (!spec) {
      std::string known;
      for (const auto& s : metric_specs()) known += (known.empty() ? "" : ", ") + s.name;
      throw UsageError("unknown metric '" + name + "' (known: " + known + ")");
    }
    specs.push_back(spec);
  }
  if (specs.empty()) throw UsageError("--metrics names no metric");
  BatchTable table{metrics, items, std::vector<std::vector<double>>(items.size())};
  Progress progress("metrics", items.size());
  // Each item's metrics already use both cores for large images; one worker per core here
  // keeps small images busy too.
  detail::parallel_for(items.size(), threads, [&](std::size_t i) {
    const auto& item = items[i];
    try {
      const auto ref = read_luma(item.original);
      const auto dist = read_luma(item.distorted);
      for (const auto* spec : specs) table.values[i].push_back(spec->compute(ref, dist));
    } catch (const std::exception& e) {
      throw RuntimeError("item '" + item.id + "': " + e.what());
    }
    progress.tick();
  });
  progress.finish();
  return table;
}

void write_csv(const std::filesystem::path& file, const BatchTable& table) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw RuntimeError("cannot write '" + file.string() + "'");
  out << "id,group";
  for (const auto& m : table.metrics) out << ',' << formats::csv::cell(m);
  out << '\n';
  for (std::size_t i = 0; i < table.items.size(); ++i) {
    out << formats::csv::join({table.items[i].id, table.items[i].group});
    for (double v : table.values[i]) out << ',' << format_number(v);
    out << '\n';
  }
  if (!out.flush()) throw RuntimeError("cannot write '" + file.string() + "'");
}

}  // namespace percept::metrics

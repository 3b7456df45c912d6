#include <memory>
#include <sstream>

#include "commands_internal.hpp"
#include "percept/core/cli.hpp"
#include "percept/core/errors.hpp"
#include "percept/metrics/batch.hpp"
#include "percept/metrics/registry.hpp"

namespace percept::metrics::cli_detail {

void add_batch(CLI::App& metric) {
  struct Args {
    std::string manifest, metrics, out;
    unsigned threads = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub =
      cli::add_verb(metric, "batch",
                    "Computes metrics for every original/distorted pair of a stimulus manifest, in "
                    "parallel, into a CSV (columns id, group, one per metric; docs/metrics.md)");
  sub->add_option("MANIFEST", args->manifest, "manifest.json (docs/formats.md)")->required();
  std::string known;
  for (const auto& spec : metric_specs()) known += (known.empty() ? "" : ",") + spec.name;
  sub->add_option("--metrics", args->metrics, "Comma-separated: " + known)->required();
  sub->add_option("--out,-o", args->out, "CSV to write")->required();
  sub->add_option("--threads", args->threads, "Worker threads (0 = all cores)")
      ->capture_default_str();
  sub->callback([args] {
    std::vector<std::string> names;
    std::stringstream list(args->metrics);
    for (std::string name; std::getline(list, name, ',');)
      if (!name.empty()) names.push_back(name);
    const auto items = read_pair_items(args->manifest);
    const auto table = run_batch(items, names, args->threads);
    write_csv(args->out, table);
    cli::print_result({{"items", table.items.size()}, {"metrics", names}, {"out", args->out}},
                      "wrote " + std::to_string(table.items.size()) + " rows to " + args->out);
  });
}

}  // namespace percept::metrics::cli_detail

#include <memory>

#include "commands_internal.hpp"
#include "percept/core/cli.hpp"
#include "percept/metrics/image_io.hpp"
#include "percept/metrics/registry.hpp"

namespace percept::metrics::cli_detail {

void add_quality(CLI::App& metric) {
  for (const auto& spec : metric_specs()) {
    if (spec.name == "ace") continue;  // has its own options (ace_command.cpp)
    struct Args {
      std::string ref, dist;
    };
    auto args = std::make_shared<Args>();
    CLI::App* sub =
        cli::add_verb(metric, spec.name, spec.summary + ". Follows " + spec.reference + ".");
    sub->add_option("REF", args->ref, "Reference image (PNG 8/16-bit, EXR)")->required();
    sub->add_option("DIST", args->dist, "Distorted image, same size")->required();
    const MetricSpec* s = &spec;
    sub->callback([args, s] {
      const auto ref = read_luma(args->ref);
      const auto dist = read_luma(args->dist);
      const double value = s->compute(ref, dist);
      cli::print_result({{s->name, value}}, format_number(value));
    });
  }
}

}  // namespace percept::metrics::cli_detail

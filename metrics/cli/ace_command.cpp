#include <memory>

#include "commands_internal.hpp"
#include "percept/core/cli.hpp"
#include "percept/metrics/ace.hpp"
#include "percept/metrics/glcm.hpp"
#include "percept/metrics/image_io.hpp"

namespace percept::metrics::cli_detail {

void add_ace(CLI::App& metric) {
  struct Args {
    std::string a, b;
    AceOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = cli::add_verb(
      metric, "ace",
      "Average co-occurrence error (Copeland et al. 2001; thesis §10.3.2): mean over the "
      "2·TNX·TNY + TNX + TNY displacements of Σ|P¹ − P²| between normalised GLCMs, in [0, 2]; "
      "the images may differ in size");
  sub->add_option("A", args->a, "First image (the original)")->required();
  sub->add_option("B", args->b, "Second image (the distorted)")->required();
  sub->add_option("--levels,-G", args->options.levels, "Gray levels G")->capture_default_str();
  sub->add_option("--tnx", args->options.tnx, "Largest |dx|")->capture_default_str();
  sub->add_option("--tny", args->options.tny, "Largest dy")->capture_default_str();
  sub->add_flag("--raw-counts", args->options.raw_counts,
                "The thesis formula as printed: raw pair counts instead of normalised matrices "
                "(same-size images; grows with image area)");
  sub->add_flag("--symmetric", args->options.symmetric, "Symmetric GLCMs");
  sub->callback([args] {
    const auto a = read_luma(args->a);
    const auto b = read_luma(args->b);
    const double value = ace(a, b, args->options);
    const auto n = thesis_displacements(args->options.tnx, args->options.tny).size();
    cli::print_result({{"ace", value},
                       {"levels", args->options.levels},
                       {"tnx", args->options.tnx},
                       {"tny", args->options.tny},
                       {"displacements", n},
                       {"raw_counts", args->options.raw_counts},
                       {"symmetric", args->options.symmetric}},
                      format_number(value));
  });
}

}  // namespace percept::metrics::cli_detail

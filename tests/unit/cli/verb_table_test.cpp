// `percept` lists the verbs from its own table (cli/verb_table.cpp) without linking the parts:
// the table must say what the parts register, in the same order, and name the executable
// whose part registers each verb.
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "percept/analysis/commands.hpp"
#include "percept/metrics/commands.hpp"
#include "percept/metrics/temporal_commands.hpp"
#include "percept/render/commands.hpp"
#include "percept/server/commands.hpp"
#include "percept/study/commands.hpp"
#include "verb_table.hpp"

namespace {

struct Part {
  const char* program;
  void (*register_verbs)(CLI::App&);
};

const std::vector<Part> parts = {{"percept-render", percept::render::register_commands},
                                 {"percept-metrics", percept::metrics::register_commands},
                                 {"percept-analysis", percept::analysis::register_commands},
                                 {"percept-server", percept::server::register_commands},
                                 {"percept-study", percept::study::register_commands}};

}  // namespace

TEST(VerbTable, EqualsWhatThePartsRegister) {
  CLI::App all;
  std::map<std::string, std::string> program_of;
  for (const auto& part : parts) {
    CLI::App one;
    part.register_verbs(one);
    for (const auto* verb : one.get_subcommands({})) program_of[verb->get_name()] = part.program;
    part.register_verbs(all);
  }
  const auto registered = all.get_subcommands({});
  ASSERT_EQ(registered.size(), percept::cli::verb_table.size());
  for (std::size_t i = 0; i < registered.size(); ++i) {
    const auto& entry = percept::cli::verb_table[i];
    EXPECT_EQ(registered[i]->get_name(), entry.name) << i;
    EXPECT_EQ(registered[i]->get_description(), entry.description) << entry.name;
    EXPECT_EQ(program_of[entry.name], entry.program) << entry.name;
  }
}

// percept-metrics forwards `metric temporal` to percept-metrics-temporal with the same help line.
TEST(VerbTable, TemporalIsForwardedWithItsOwnHelpLine) {
  CLI::App light, temporal;
  percept::metrics::register_commands(light);
  percept::metrics::register_temporal_commands(temporal);
  const auto* forwarded = light.get_subcommand("metric")->get_subcommand("temporal");
  const auto* real = temporal.get_subcommand("metric")->get_subcommand("temporal");
  EXPECT_EQ(forwarded->get_description(), real->get_description());
  EXPECT_EQ(light.get_subcommand("metric")->get_description(),
            temporal.get_subcommand("metric")->get_description());
  EXPECT_TRUE(forwarded->get_options().empty()) << "a forwarding verb parses nothing itself";
  EXPECT_FALSE(real->get_options().empty());
}

#pragma once
// The own fields of the ranking kinds, column_ranking and row_ranking (kinds/ranking.cpp), in
// Task::spec. Public so that tests and tools can build a ranking task without a study.json.
#include <optional>
#include <string>
#include <vector>

#include "percept/server/study.hpp"

namespace percept::server {

// An attention trial: a ranking task whose answer should match a known order.
struct CatchTrial {
  std::vector<std::vector<std::string>> expected;  // groups = ties, every item once
  int tolerance = 0;  // the most discordant pairs an answer may have and still pass
};

// A still shown with a task (and on the instructions page), e.g. Appendix C's flatness figure.
struct Example {
  std::string item;  // a still item of the manifest
  LocalText caption;
};

// Every member has an initializer, so that a designated initializer may name only some.
struct RankingSpec {
  int max_per_column = 1;             // column_ranking: at most this many tied items per column
  LocalText end_first{}, end_last{};  // the words of position 1 and of the last position
  std::optional<CatchTrial> catch_trial{};
  std::vector<Example> examples{};
};

}  // namespace percept::server

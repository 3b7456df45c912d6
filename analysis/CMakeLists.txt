# libpercept_analysis: ranking statistics (chapters 10-11), the `stats` and `analyze` verbs.
add_library(percept_analysis
  src/tail.cpp
  src/ranking.cpp
  src/kendall.cpp
  src/exact_distributions.cpp
  src/rank_tests.cpp
  src/shapiro_wilk.cpp
  src/correlation.cpp
  src/case_v.cpp
  src/bootstrap_counts.cpp
  src/plackett_luce.cpp
  src/pairwise.cpp
  src/binomial.cpp
  src/kind_analysis.cpp
  src/plan.cpp
  src/input.cpp
  src/responses.cpp
  src/study.cpp
  src/report.cpp
  cli/stats_commands.cpp
  cli/analyze_command.cpp
  cli/plan_command.cpp
  cli/register.cpp)
target_include_directories(percept_analysis PUBLIC include)
target_link_libraries(percept_analysis PUBLIC percept_core percept_formats nlohmann_json::nlohmann_json PRIVATE percept_warnings Boost::headers Eigen3::Eigen Threads::Threads)

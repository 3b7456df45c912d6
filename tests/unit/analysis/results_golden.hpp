#pragma once
// The golden outputs of `percept analyze` (tests/fixtures/analysis/results/golden, written by
// generate_golden.sh with the binary from before the typed results schema): the cases, their
// arguments and the files each wrote.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace percept::test {

inline std::filesystem::path results_fixtures() {
  return std::filesystem::path(PERCEPT_FIXTURE_DIR) / "analysis" / "results";
}

struct GoldenCase {
  std::string name;
  std::vector<std::string> args;  // after `analyze` and before `--out`
};

// The cases of generate_golden.sh, with the fixture paths made absolute.
inline std::vector<GoldenCase> golden_cases() {
  const std::string study = (results_fixtures() / ".." / "study").string() + "/";
  const std::string edge = (results_fixtures() / "edge").string() + "/";
  return {{"chapter10",
           {study + "responses.jsonl", "--manifest", study + "manifest.json", "--metrics",
            study + "metrics.csv", "--bootstrap", "50", "--power-simulations", "50"}},
          {"edge",
           {edge + "responses.jsonl", "--study", edge + "study", "--metrics", edge + "metrics.csv",
            "--bootstrap", "30", "--power-simulations", "20"}},
          {"edge_options",
           {edge + "responses.jsonl", "--all-participants", "--pair-test", "signed-rank", "--holm",
            "--alpha", "0.1", "--bootstrap", "0", "--power-simulations", "0"}}};
}

inline const std::vector<std::string>& golden_files() {
  static const std::vector<std::string> files{
      "results.json", "report.html",           "kendall_w.csv",      "scale.csv",
      "pairwise.csv", "similarity_groups.csv", "rank_frequency.csv", "durations.csv",
      "criteria.csv", "correlations.csv"};
  return files;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace percept::test

// The full analysis of one task, timed: W, thesis z, Case V with B bootstrap samples, all pairwise
// rank-sum tests and Shapiro–Wilk of the proportions. Reads a ranking CSV; prints one JSON object
// with the wall-clock seconds of each step and the results (compare_scipy.py checks them).
//   analysis_bench_task RANKS.csv [--bootstrap B] [--seed S] [--repeat R]
#include <chrono>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "percept/analysis/case_v.hpp"
#include "percept/analysis/input.hpp"
#include "percept/analysis/normality.hpp"
#include "percept/analysis/pairwise.hpp"
#include "percept/analysis/ranking.hpp"

using namespace percept::analysis;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: analysis_bench_task RANKS.csv [--bootstrap B] [--seed S] [--repeat R]\n";
    return 2;
  }
  std::size_t B = 200, repeat = 3;
  std::uint64_t seed = 1;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--bootstrap") B = std::stoul(argv[i + 1]);
    if (k == "--seed") seed = std::stoull(argv[i + 1]);
    if (k == "--repeat") repeat = std::stoul(argv[i + 1]);
  }
  const RankingMatrix input = read_ranking_csv(argv[1]);
  nlohmann::json out, times = nlohmann::json::object();
  auto seconds = [](Clock::time_point a) {
    return std::chrono::duration<double>(Clock::now() - a).count();
  };
  double best_total = 1e300;
  for (std::size_t r = 0; r < repeat; ++r) {  // best of R, as Python's timeit reports
    nlohmann::json t;
    auto start = Clock::now(), all = start;
    RankingMatrix m(input.items());  // positions → mid-ranks, timed like scipy's rankdata
    for (std::size_t j = 0; j < input.judges(); ++j) m.add_positions(input.row(j));
    t["ranks"] = seconds(start);
    start = Clock::now();
    const auto w = kendall_w(m);
    t["kendall_w"] = seconds(start);
    start = Clock::now();
    const auto z = thurstone_thesis(m);
    t["thesis"] = seconds(start);
    start = Clock::now();
    CaseVOptions o;
    o.bootstrap = B;
    o.seed = seed;
    const auto cv = thurstone_case_v(m, o);
    t["case_v"] = seconds(start);
    start = Clock::now();
    PairwiseOptions po;
    const auto pairs = all_pairs(m, po);
    t["pairwise"] = seconds(start);
    start = Clock::now();
    const auto sw = shapiro_wilk(z.p);
    t["shapiro"] = seconds(start);
    t["total"] = seconds(all);
    if (t["total"].get<double>() < best_total) {
      best_total = t["total"].get<double>();
      times = t;
      std::vector<double> pair_p;
      for (const auto& p : pairs) pair_p.push_back(p.p);
      out["W"] = w.W;
      out["p_W"] = w.p;
      out["z"] = z.z;
      out["case_v_z"] = cv.scale_z;
      out["ci_low_z"] = cv.ci_low_z;
      out["ci_high_z"] = cv.ci_high_z;
      out["pair_p"] = pair_p;
      out["shapiro_W"] = sw.W;
      out["shapiro_p"] = sw.p;
    }
  }
  out["seconds"] = times;
  out["judges"] = input.judges();
  out["items"] = input.item_count();
  out["bootstrap"] = B;
  std::cout << out.dump() << "\n";
  return 0;
}

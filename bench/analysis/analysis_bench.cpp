// Micro benchmarks of the analysis part, with the time-versus-error reports of issue #3:
//  - exact vs asymptotic Mann-Whitney p as n grows: the counter "abs_err" is the mean
//    |p_asymptotic − p_exact| over fixed samples (the exact p is the truth);
//  - Case V against the bootstrap size B: "ci_err" is the largest distance of a 95 % interval
//    end from the one obtained with B = 4000.
//   build/release/bench/analysis/analysis_bench [--benchmark_filter=...]
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "percept/analysis/case_v.hpp"
#include "percept/analysis/rank_tests.hpp"
#include "percept/analysis/ranking.hpp"

using namespace percept::analysis;

namespace {

RankingMatrix judges(std::size_t m, std::size_t n, unsigned seed) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < n; ++i)
    items.push_back(std::string(1, 'i').append(std::to_string(i)));
  RankingMatrix mat(items);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::vector<double> pos(n);
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t i = 0; i < n; ++i)
      pos[i] = std::floor(-(3.0 * static_cast<double>(i) / static_cast<double>(n) + g(rng)) * 2.5);
    mat.add_positions(pos);
  }
  return mat;
}

std::vector<std::pair<std::vector<double>, std::vector<double>>> samples(std::size_t n) {
  std::mt19937_64 rng(n);
  std::normal_distribution<double> g(0, 1);
  std::vector<std::pair<std::vector<double>, std::vector<double>>> out(8);
  for (auto& [x, y] : out) {
    x.resize(n);
    y.resize(n);
    for (auto& v : x) v = g(rng);
    for (auto& v : y) v = g(rng) + 0.5;
  }
  return out;
}

void BM_MannWhitney(benchmark::State& state, TestMethod method) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto data = samples(n);
  double err = 0;
  for (const auto& [x, y] : data)
    err += std::fabs(mann_whitney_u(x, y, Alternative::two_sided, TestMethod::asymptotic).p -
                     mann_whitney_u(x, y, Alternative::two_sided, TestMethod::exact).p);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& [x, y] = data[k++ % data.size()];
    benchmark::DoNotOptimize(mann_whitney_u(x, y, Alternative::two_sided, method).p);
  }
  state.counters["abs_err"] = err / static_cast<double>(data.size());
}
BENCHMARK_CAPTURE(BM_MannWhitney, exact, TestMethod::exact)->RangeMultiplier(2)->Range(8, 128);
BENCHMARK_CAPTURE(BM_MannWhitney, asymptotic, TestMethod::asymptotic)
    ->RangeMultiplier(2)
    ->Range(8, 128);

const RankingMatrix& task() {
  static const RankingMatrix m = judges(1000, 10, 3);
  return m;
}

const CaseV& reference_case_v() {
  static const CaseV ref = [] {
    CaseVOptions o;
    o.bootstrap = 4000;
    o.seed = 99;
    return thurstone_case_v(task(), o);
  }();
  return ref;
}

void BM_CaseVBootstrap(benchmark::State& state) {
  CaseVOptions o;
  o.bootstrap = static_cast<std::size_t>(state.range(0));
  o.seed = 5;
  CaseV fit;
  for (auto _ : state) fit = thurstone_case_v(task(), o);
  const auto& ref = reference_case_v();
  double err = 0;
  for (std::size_t i = 0; i < ref.ci_low_z.size(); ++i)
    err = std::max({err, std::fabs(fit.ci_low_z[i] - ref.ci_low_z[i]),
                    std::fabs(fit.ci_high_z[i] - ref.ci_high_z[i])});
  state.counters["ci_err"] = err;
}
BENCHMARK(BM_CaseVBootstrap)->RangeMultiplier(2)->Range(25, 800)->Unit(benchmark::kMillisecond);

void BM_KendallW(benchmark::State& state) {
  const auto m = judges(static_cast<std::size_t>(state.range(0)), 20, 1);
  for (auto _ : state) benchmark::DoNotOptimize(kendall_w(m).W);
}
BENCHMARK(BM_KendallW)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

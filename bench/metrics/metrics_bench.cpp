// Google Benchmark timings of the metrics on 2048×2048 textures (both cores unless
// --benchmark_filter picks the */threads:1 variants). compare_skimage.py runs this binary
// and scikit-image side by side and reports the ratios.
#include <benchmark/benchmark.h>

#include "bench_images.hpp"
#include "percept/metrics/ace.hpp"
#include "percept/metrics/glcm.hpp"
#include "percept/metrics/iqa.hpp"
#include "percept/metrics/registry.hpp"

namespace {
using namespace percept::metrics;

const LumaImage& image_a() {
  static const auto img = percept::bench::bench_image("PERCEPT_BENCH_A", 1);
  return img;
}
const LumaImage& image_b() {
  static const auto img = percept::bench::bench_image("PERCEPT_BENCH_B", 2);
  return img;
}

// The 2 × 40 matrices alone (what graycomatrix builds), from quantisation on.
void BM_Glcm40Pair(benchmark::State& state) {
  const auto set = thesis_displacements(4, 4);
  const unsigned threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const auto qa = quantise(image_a(), 32), qb = quantise(image_b(), 32);
    auto sets = glcm_sets(
        {{&qa, image_a().width, image_a().height}, {&qb, image_b().width, image_b().height}}, 32,
        set, false, threads);
    benchmark::DoNotOptimize(sets);
  }
}
BENCHMARK(BM_Glcm40Pair)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Ace(benchmark::State& state) {
  AceOptions o;
  o.levels = static_cast<int>(state.range(0));
  o.tnx = static_cast<int>(state.range(1));
  o.tny = static_cast<int>(state.range(2));
  for (auto _ : state) benchmark::DoNotOptimize(ace(image_a(), image_b(), o));
}
BENCHMARK(BM_Ace)
    ->Args({32, 4, 4})
    ->Args({8, 4, 4})
    ->Args({16, 4, 4})
    ->Args({64, 4, 4})
    ->Args({128, 4, 4})
    ->Args({256, 4, 4})
    ->Args({32, 1, 1})
    ->Args({32, 2, 2})
    ->Args({32, 8, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Ssim(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ssim(image_a(), image_b()));
}
BENCHMARK(BM_Ssim)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Quality(benchmark::State& state) {
  static const char* names[] = {"psnr", "msssim", "uqi",  "vifp",       "vif",       "ifc",
                                "nqm",  "wsnr",   "vsnr", "vif_metrix", "ifc_metrix"};
  const MetricSpec* spec = find_metric(names[state.range(0)]);
  state.SetLabel(spec->name);
  for (auto _ : state) benchmark::DoNotOptimize(spec->compute(image_a(), image_b()));
}
BENCHMARK(BM_Quality)->DenseRange(0, 10)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  image_a(), image_b();  // generate or read the textures before any timing
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}

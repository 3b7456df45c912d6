// Speed of the fractalization study's stimuli (issue #7): each gallery class at 512², the
// fractalization of one texture, and building both sets end to end (gallery + fractalization +
// pairs + PNG + SHA-256 + manifest), single-threaded and on every hardware thread.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "percept/render/patterns/fractalization_stimuli.hpp"
#include "percept/render/patterns/fractalize.hpp"
#include "percept/render/patterns/gabor_noise.hpp"
#include "percept/render/patterns/gallery.hpp"

namespace pt = percept::render::patterns;
namespace fs = std::filesystem;

static void BM_Medium(benchmark::State& state) {
  const auto medium = static_cast<pt::MediumClass>(state.range(0));
  const int variant = static_cast<int>(state.range(1));
  state.SetLabel(pt::class_name(medium) + " S" + std::to_string(variant));
  for (auto _ : state) benchmark::DoNotOptimize(pt::make_medium({medium, variant, 512, 1}));
}
BENCHMARK(BM_Medium)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 9, 1), {1, 2}})
    ->Unit(benchmark::kMillisecond);

static void BM_GaborTile512(benchmark::State& state) {
  pt::GaborParams p;
  p.frequency = 1.0 / 12;
  p.bandwidth = p.frequency / 4;
  const pt::GaborNoise2D noise(p, 1, 512);
  for (auto _ : state) benchmark::DoNotOptimize(noise.render_tile(512));
}
BENCHMARK(BM_GaborTile512)->Unit(benchmark::kMillisecond);

static void BM_Fractalize512(benchmark::State& state) {
  const pt::Image t = pt::make_medium({pt::MediumClass::hatching, 1, 512, 1});
  pt::FractalizeOptions o;
  o.blend = state.range(0) ? pt::Blend::variance_preserving : pt::Blend::linear;
  for (auto _ : state) benchmark::DoNotOptimize(pt::fractalize(t, o));
}
BENCHMARK(BM_Fractalize512)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_BuildBothSets512(benchmark::State& state) {
  pt::FractalizationConfig config;
  config.sets = {{"S1", 2009, 1}, {"S2", 2011, 2}};
  config.classes = pt::all_classes();
  config.config_hash = "bench";
  std::random_device rd;
  const fs::path out = fs::temp_directory_path() / ("percept_bench_study_" + std::to_string(rd()));
  pt::FractalizationBuildOptions options;
  options.out = out;
  options.force = true;
  options.contact_sheet = false;
  options.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(pt::build_fractalization_stimuli(config, options).built);
  fs::remove_all(out);
}
BENCHMARK(BM_BuildBothSets512)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);

BENCHMARK_MAIN();

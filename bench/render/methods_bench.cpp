// Frame time of each stylization method against the plain Gouraud render of the same frames in
// the same run, at 640×480 and 1280×720, on the indoor scene (stimuli_configs/indoor.json: the
// complex stimuli, colour cross-hatching). Counter "ratio" = method time / plain time.
// Advection's offline pass over its first regeneration cycle runs in the warm-up and is
// excluded (its per-frame cost inside a cycle is the upload and the style).
// Run: build/release/bench/render/methods_bench [--benchmark_filter=...]
#include <chrono>
#include <string>

#include <benchmark/benchmark.h>

#include "percept/render/context.hpp"
#include "percept/render/frame_renderer.hpp"
#include "percept/render/scene.hpp"

using namespace percept::render;

namespace {

Context& context() {
  static auto c = create_context({default_backend()});
  c->make_current();
  return *c;
}

void method_frame(benchmark::State& state, const std::string& method, int width, int height) {
  context();
  Scene scene = load_scene(std::string(PERCEPT_SOURCE_DIR) + "/stimuli_configs/indoor.json");
  scene.width = width;
  scene.height = height;
  scene.duration = method == "advection" ? 0.4 : scene.duration;  // keep the offline pass short
  scene.loop = false;
  scene.methods = {
      {"plain", nlohmann::json::object(), "/methods/0"},
      {method, {{"style", {{"name", "cross_hatching"}, {"color", true}}}}, "/methods/1"}};
  FrameRenderer renderer(scene);
  renderer.render(0);  // warm-up: shader compilation (llvmpipe JIT) and first-use allocations
  FrameRenderer::finish_gl();
  double plain = 0, stylized = 0;
  int frame = 0;
  for (auto _ : state) {
    const double t = scene.frame_time(frame++ % std::max(1, scene.frame_count()));
    renderer.render_gbuffer(t);
    FrameRenderer::finish_gl();
    auto start = std::chrono::steady_clock::now();
    renderer.render_method(0, t);
    FrameRenderer::finish_gl();
    auto middle = std::chrono::steady_clock::now();
    renderer.render_method(1, t);
    FrameRenderer::finish_gl();
    auto end = std::chrono::steady_clock::now();
    plain += std::chrono::duration<double>(middle - start).count();
    stylized += std::chrono::duration<double>(end - middle).count();
    state.SetIterationTime(std::chrono::duration<double>(end - middle).count());
  }
  state.counters["plain_ms"] = 1e3 * plain / static_cast<double>(state.iterations());
  state.counters["ratio"] = stylized / plain;
}

void register_all() {
  for (const char* m :
       {"shower_door", "texture_mapping", "dynamic_2d", "advection", "solid_texture", "npr_gabor"})
    for (auto [w, h] : {std::pair{640, 480}, std::pair{1280, 720}})
      benchmark::RegisterBenchmark(
          (std::string(m) + "/" + std::to_string(w) + "x" + std::to_string(h)).c_str(),
          [m, w, h](benchmark::State& s) { method_frame(s, m, w, h); })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond)
          ->Iterations(5);
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

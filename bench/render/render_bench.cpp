// Frame time per pass (G-buffer, each optional buffer, outlines, read-back, PNG, video) for the
// three shipped scenes at 640x480 and 1280x720, each as a ratio to a plain Gouraud render of
// the same scene measured in the same run (counter x_plain). llvmpipe: set LP_NUM_THREADS.
//   render_bench --benchmark_filter=pitcher --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>

#include "output/video.hpp"
#include "percept/render/context.hpp"
#include "percept/render/frame_renderer.hpp"
#include "percept/render/image.hpp"
#include "percept/render/scene.hpp"

namespace percept::render {
namespace {

const char* kScenes[] = {"sphere_plane", "pitcher_rotation", "indoor"};
const int kSizes[][2] = {{640, 480}, {1280, 720}};

Context& context() {
  static auto c = create_context({default_backend()});
  return *c;
}

Scene load(int scene, int size, bool outlines) {
  auto s = load_scene(std::filesystem::path(PERCEPT_SOURCE_DIR) / "stimuli_configs" /
                      (std::string(kScenes[scene]) + ".json"));
  s.width = kSizes[size][0];
  s.height = kSizes[size][1];
  s.outlines.enabled = outlines;
  s.output.exr_buffers.clear();
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The plain Gouraud render of (scene, size), timed once per run: the ratios' denominator.
double plain_seconds(int scene, int size) {
  static std::map<std::pair<int, int>, double> cache;
  const auto key = std::make_pair(scene, size);
  if (auto found = cache.find(key); found != cache.end()) return found->second;
  context().make_current();
  const auto s = load(scene, size, false);
  FrameRenderer renderer(s);
  renderer.render_method(0, 0);
  FrameRenderer::finish_gl();
  const int n = 20;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    renderer.render_method(0, s.frame_time(i % s.frame_count()));
    FrameRenderer::finish_gl();
  }
  return cache[key] = seconds_since(start) / n;
}

void report(benchmark::State& state, int scene, int size, double seconds_per_frame) {
  state.counters["ms"] = seconds_per_frame * 1e3;
  state.counters["x_plain"] = seconds_per_frame / plain_seconds(scene, size);
}

// Everything a benchmark needs for one scene and size.
struct Setup {
  Setup(int scene_, int size_, BufferSet buffers, bool outlines)
      : scene(scene_), size(size_), s(load(scene_, size_, outlines)) {
    context().make_current();
    renderer = std::make_unique<FrameRenderer>(s, buffers);
    renderer->render(0);  // compiles the programs outside the timed loops
    FrameRenderer::finish_gl();
  }
  int scene, size;
  Scene s;
  std::unique_ptr<FrameRenderer> renderer;
};

void plain(benchmark::State& state) {
  const int scene = static_cast<int>(state.range(0)), size = static_cast<int>(state.range(1));
  Setup setup(scene, size, {}, false);
  int frame = 0;
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    setup.renderer->render_method(0, setup.s.frame_time(frame++ % setup.s.frame_count()));
    FrameRenderer::finish_gl();
    total += seconds_since(start);
  }
  report(state, scene, size, total / static_cast<double>(state.iterations()));
}

// One buffer (range 2 = Buffer index) or all of them (range 2 = −1).
void gbuffer(benchmark::State& state) {
  const int scene = static_cast<int>(state.range(0)), size = static_cast<int>(state.range(1));
  BufferSet buffers;
  const auto which = state.range(2);
  for (std::uint32_t b = 0; b < static_cast<std::uint32_t>(Buffer::count); ++b)
    if (which < 0 || static_cast<std::uint32_t>(which) == b) buffers.add(static_cast<Buffer>(b));
  if (load(scene, size, false).still()) {
    buffers.remove(Buffer::motion_prev);
    buffers.remove(Buffer::motion_next);
  }
  if (buffers.empty()) {
    state.SkipWithError("a still has no motion buffers");
    return;
  }
  Setup setup(scene, size, buffers, false);
  state.SetLabel(which < 0 ? "all" : to_string(static_cast<Buffer>(which)));
  int frame = 0;
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    setup.renderer->render_gbuffer(setup.s.frame_time(frame++ % setup.s.frame_count()));
    FrameRenderer::finish_gl();
    total += seconds_since(start);
  }
  report(state, scene, size, total / static_cast<double>(state.iterations()));
}

void outlines(benchmark::State& state) {
  const int scene = static_cast<int>(state.range(0)), size = static_cast<int>(state.range(1));
  Setup setup(scene, size, {}, true);
  setup.renderer->render(0);
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    setup.renderer->render_outlines(0);
    FrameRenderer::finish_gl();
    total += seconds_since(start);
  }
  report(state, scene, size, total / static_cast<double>(state.iterations()));
}

// Output: read-back of the colour image, then the PNG file.
void output(benchmark::State& state) {
  const int scene = static_cast<int>(state.range(0)), size = static_cast<int>(state.range(1));
  Setup setup(scene, size, {}, false);
  setup.renderer->render(0);
  const auto file = std::filesystem::temp_directory_path() / "percept-bench-frame.png";
  double readback = 0, png = 0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    const auto image = setup.renderer->read_color(0);
    readback += seconds_since(start);
    start = std::chrono::steady_clock::now();
    write_png(file, image);
    png += seconds_since(start);
  }
  std::filesystem::remove(file);
  const auto n = static_cast<double>(state.iterations());
  state.counters["readback_ms"] = readback / n * 1e3;
  state.counters["png_ms"] = png / n * 1e3;
  report(state, scene, size, (readback + png) / n);
}

// Video encoding per frame (25 frames of the scene), for each codec.
void encode(benchmark::State& state) {
  const int scene = static_cast<int>(state.range(0)), size = static_cast<int>(state.range(1));
  const auto kind = static_cast<VideoKind>(state.range(2));
  Setup setup(scene, size, {}, false);
  const auto dir = std::filesystem::temp_directory_path() / "percept-bench-video";
  std::filesystem::create_directories(dir);
  const int frames = 25;
  for (int f = 0; f < frames; ++f) {
    setup.renderer->render(setup.s.frame_time(f % setup.s.frame_count()));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f);
    write_png(dir / name, setup.renderer->read_color(0));
  }
  state.SetLabel(kind == VideoKind::mp4 ? "h264" : kind == VideoKind::webm ? "vp9" : "ffv1");
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    encode_video(kind, dir / "frame_%04d.png", 25, setup.s.output.video,
                 dir / (kind == VideoKind::webm  ? "v.webm"
                        : kind == VideoKind::mp4 ? "v.mp4"
                                                 : "v.mkv"));
    total += seconds_since(start);
  }
  std::filesystem::remove_all(dir);
  report(state, scene, size, total / static_cast<double>(state.iterations()) / frames);
}

void scenes_and_sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"scene", "size"});
  for (int scene = 0; scene < 3; ++scene)
    for (int size = 0; size < 2; ++size) b->Args({scene, size});
}

void with_buffers(benchmark::internal::Benchmark* b) {
  b->ArgNames({"scene", "size", "buffer"});
  for (int scene = 0; scene < 3; ++scene)
    for (int size = 0; size < 2; ++size)
      for (int buffer = -1; buffer < static_cast<int>(Buffer::count); ++buffer)
        b->Args({scene, size, buffer});
}

void with_codecs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"scene", "size", "codec"});
  for (int size = 0; size < 2; ++size)
    for (int codec = 0; codec < 3; ++codec) b->Args({1, size, codec});
}

BENCHMARK(plain)->Apply(scenes_and_sizes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(gbuffer)->Apply(with_buffers)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(outlines)->Apply(scenes_and_sizes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(output)->Apply(scenes_and_sizes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(encode)->Apply(with_codecs)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace percept::render

BENCHMARK_MAIN();

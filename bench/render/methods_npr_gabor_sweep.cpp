// NPR Gabor noise: run time against error (RMS against the procedural reference, in units of
// the noise's standard deviation) as the kernels per pixel (impulses per kernel) go from 8 to
// 128 and the truncation from 1 % to 10 % of the peak, on the pitcher at 256×192. Prints a
// table for docs/methods.md.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "methods/npr_gabor_noise.hpp"
#include "percept/render/context.hpp"
#include "percept/render/frame_renderer.hpp"

using namespace percept::render;

int main() {
  auto context = create_context({default_backend()});
  Scene scene =
      load_scene(std::string(PERCEPT_SOURCE_DIR) + "/stimuli_configs/pitcher_rotation.json");
  scene.width = 256;
  scene.height = 192;
  const BufferSet ids = {Buffer::object_id, Buffer::triangle_id, Buffer::depth};
  FrameRenderer renderer(scene, ids);
  renderer.render_gbuffer(0.3);
  const auto gb = renderer.read_gbuffer(ids);
  std::printf("impulses_per_kernel truncation splat_ms rms_error\n");
  for (double kernels : {8.0, 16.0, 32.0, 64.0, 128.0}) {
    for (double truncation : {0.01, 0.02, 0.05, 0.1}) {
      NprGaborSettings s;
      s.gabor.frequency = 0.0625;
      s.gabor.bandwidth = 0.03;
      s.gabor.impulses_per_kernel = kernels;
      s.gabor.truncation = truncation;
      const auto points = npr_gabor_points(scene, 0.3, s, 1);
      const auto start = std::chrono::steady_clock::now();
      const auto splat = npr_gabor_render(points, gb, s);
      const double ms =
          1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      s.reference = true;
      const auto reference = npr_gabor_render(points, gb, s);
      double sum = 0;
      std::size_t n = 0;
      for (std::size_t i = 0; i < splat.size(); ++i)
        if (gb.object_id[i]) {
          sum += (splat[i] - reference[i]) * (splat[i] - reference[i]);
          ++n;
        }
      std::printf("%g %g %.1f %.4f\n", kernels, truncation, ms,
                  std::sqrt(sum / static_cast<double>(n)));
    }
  }
  return 0;
}

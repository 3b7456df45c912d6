// NPR Gabor noise (thesis ch. 7) on real G-buffers: screen-space variance and dominant
// frequency constant over a 16× zoom, no jump at power-of-two crossings of N, splatting against
// the procedural reference (no truncation, exact per-kernel visibility).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "methods/npr_gabor_noise.hpp"
#include "methods_gl_support.hpp"

namespace percept::render::methods_test {
namespace {

const BufferSet kIds = {Buffer::object_id, Buffer::triangle_id, Buffer::depth};

NprGaborSettings settings() {
  NprGaborSettings s;
  s.gabor.frequency = 0.125;
  s.gabor.bandwidth = 0.06;
  s.gabor.orientation = 0.6;
  s.gabor.impulses_per_kernel = 32;
  s.gabor.truncation = 0.05;
  return s;
}

// A 24-unit plane of 32×32 quads facing the camera at distance z (a still): one quad spans
// about 230 pixels at z = 1 (N ≈ 1000 kernels per triangle) and 14 at z = 16 (N ≈ 4).
Scene plane_at(double z) {
  char json[1024];
  std::snprintf(json, sizeof json, R"({"name": "npr", "resolution": [128, 96],
    "camera": {"eye": [0, 0, %.17g], "target": [0, 0, 0], "fov": 35, "near": %.17g, "far": %.17g},
    "objects": [{"name": "plane", "mesh": {"type": "plane", "size": [24, 24], "subdivisions": 32},
                 "rotate": [90, 0, 0]}]})",
                z, z * 0.1, z * 10);
  return scene_from(json);
}

// The ids and depth of a scene at time t, read back for the CPU splatter.
GBufferImages id_buffers(const Scene& scene, double t) {
  FrameRenderer renderer(scene, kIds);
  renderer.render_gbuffer(t);
  return renderer.read_gbuffer(kIds);
}

// The pitcher turning about its vertical axis (self-occlusions), at 128×96.
Scene small_pitcher() {
  Scene scene =
      load_scene(std::string(PERCEPT_SOURCE_DIR) + "/stimuli_configs/pitcher_rotation.json");
  scene.width = 128;
  scene.height = 96;
  return scene;
}

std::vector<double> npr_at(double z, const NprGaborSettings& s, std::uint64_t seed = 9) {
  const Scene scene = plane_at(z);
  const auto gb = id_buffers(scene, 0);
  return npr_gabor_render(npr_gabor_points(scene, 0, s, seed), gb, s);
}

TEST(NprGabor, VarianceAndFrequencyConstantOverA16xZoom) {
  gl_context();
  // One realisation holds only ~40 independent kernel footprints, so its variance fluctuates by
  // ~20 %: the test averages 16 seeds (fixed), which leaves ~5 % of sampling error, and uses
  // E[n²] over the whole frame (the noise has zero mean).
  constexpr int kSeeds = 16;
  std::vector<double> variance, centroid;
  for (int i = 0; i <= 8; ++i) {
    // The plane fills the view at every distance; its triangles shrink 16× on screen.
    const double z = std::pow(16.0, i / 8.0);
    const Scene scene = plane_at(z);
    const auto gb = id_buffers(scene, 0);
    double v = 0, c = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      const auto n = npr_gabor_render(
          npr_gabor_points(scene, 0, settings(), static_cast<std::uint64_t>(seed)), gb, settings());
      double sum = 0;
      for (double x : n) sum += x * x;
      v += sum / static_cast<double>(n.size()) / kSeeds;
      c += spectrum(n, 128, 96, 64).centroid / kSeeds;
    }
    variance.push_back(v);
    centroid.push_back(c);
  }
  auto check = [](const std::vector<double>& v, const char* what) {
    double mean = 0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    for (double x : v) {
      std::printf("%s %.4f (mean %.4f)\n", what, x, mean);
      EXPECT_NEAR(x, mean, 0.1 * mean) << what;
    }
  };
  check(variance, "variance");
  check(centroid, "centroid");
}

TEST(NprGabor, NoJumpAtPowerOfTwoCrossings) {
  gl_context();
  // Distances in small steps; N per triangle ∝ 1/z² crosses powers of two along the way.
  const auto s = settings();
  std::vector<double> z, diff;
  std::vector<double> previous;
  for (int i = 0; i <= 40; ++i) {
    z.push_back(2.0 * std::pow(4.0, i / 40.0));
    const auto n = npr_at(z.back(), s);
    if (!previous.empty()) {
      double sum = 0;
      for (std::size_t k = 0; k < n.size(); ++k) sum += (n[k] - previous[k]) * (n[k] - previous[k]);
      diff.push_back(std::sqrt(sum / static_cast<double>(n.size())));
    }
    previous = n;
  }
  // N of one grid triangle at each distance, from the scene's own points (the count is 2M).
  auto m_at = [&](double zz) {
    Scene scene = plane_at(zz);
    const auto points = npr_gabor_points(scene, 0, s, 9);
    std::uint64_t count = 0;
    for (const auto& p : points) count += p.triangle == 0 ? 1 : 0;
    return count;
  };
  double crossing = 0, inside = 0;
  for (std::size_t i = 0; i < diff.size(); ++i) {
    const bool crosses = m_at(z[i]) != m_at(z[i + 1]);
    (crosses ? crossing : inside) = std::max(crosses ? crossing : inside, diff[i]);
  }
  std::printf("largest frame difference at a crossing %.4f, inside an octave %.4f\n", crossing,
              inside);
  EXPECT_GT(crossing, 0.0) << "no power-of-two crossing in the range";
  EXPECT_LE(crossing, 1.1 * inside);
}

TEST(NprGabor, SplattingMatchesTheProceduralReference) {
  gl_context();
  // Pitcher with its self-occlusions, default truncation 5 % of the peak: the truncated tail
  // holds e^(−2πa²r²) = 0.25 % of a kernel's energy, so the RMS error is about 0.05σ.
  const Scene scene = small_pitcher();
  const auto gb = id_buffers(scene, 0.3);
  auto s = settings();
  const auto points = npr_gabor_points(scene, 0.3, s, 4);
  const auto splat = npr_gabor_render(points, gb, s);
  s.reference = true;
  const auto reference = npr_gabor_render(points, gb, s);
  double sum = 0, var = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < splat.size(); ++i) {
    if (gb.object_id[i] == 0) continue;
    sum += (splat[i] - reference[i]) * (splat[i] - reference[i]);
    var += reference[i] * reference[i];
    ++count;
  }
  const double rms = std::sqrt(sum / static_cast<double>(count));
  std::printf("splat vs reference RMS %.4f sigma (reference sd %.3f) over %zu pixels\n", rms,
              std::sqrt(var / static_cast<double>(count)), count);
  EXPECT_LT(rms, 0.08);
  // Tighter truncation (1 % of the peak) lowers the error.
  s.reference = false;
  s.gabor.truncation = 0.01;
  const auto tight = npr_gabor_render(points, gb, s);
  s.reference = true;
  const auto reference_tight = npr_gabor_render(points, gb, s);
  double sum_tight = 0;
  for (std::size_t i = 0; i < tight.size(); ++i)
    if (gb.object_id[i] != 0)
      sum_tight += (tight[i] - reference_tight[i]) * (tight[i] - reference_tight[i]);
  EXPECT_LT(std::sqrt(sum_tight / static_cast<double>(count)), rms);
}

TEST(NprGabor, VisibilityTestsAreSwitchable) {
  gl_context();
  const Scene scene = small_pitcher();
  const auto gb = id_buffers(scene, 0.0);
  auto s = settings();
  const auto points = npr_gabor_points(scene, 0, s, 4);
  const auto object = npr_gabor_render(points, gb, s);
  s.triangle_test = true;
  const auto triangle = npr_gabor_render(points, gb, s);
  s.triangle_test = false;
  s.depth_test = true;
  const auto depth = npr_gabor_render(points, gb, s);
  // The triangle test keeps each kernel inside its triangle: lower energy than the object test.
  double e_object = 0, e_triangle = 0, e_depth = 0;
  for (std::size_t i = 0; i < object.size(); ++i) {
    e_object += object[i] * object[i];
    e_triangle += triangle[i] * triangle[i];
    e_depth += depth[i] * depth[i];
  }
  EXPECT_LT(e_triangle, 0.8 * e_object);
  EXPECT_NE(e_depth, e_object);
  // Off surfaces nothing is written.
  for (std::size_t i = 0; i < object.size(); ++i) {
    if (gb.object_id[i] == 0) {
      ASSERT_EQ(object[i], 0.0);
    }
  }
}

}  // namespace
}  // namespace percept::render::methods_test

// Precision of the G-buffer pass far from the origin and at extreme scales (issue #6, numerical
// stability): the same framing (a plane, a camera panning past it) shifted 1e5 units from the
// origin and scaled from 1e-6 to 1e6 must give the same buffers as at the origin and scale 1 —
// depth in units of the scale; object position (object space), ids, diffuse and motion vectors
// in pixels unchanged.
// Every matrix is composed in double on the CPU (relative to the eye) and rounded once.
#include <cmath>
#include <cstdio>

#include "methods_gl_support.hpp"

namespace percept::render::methods_test {
namespace {

const BufferSet kAll = {Buffer::depth,      Buffer::object_id,       Buffer::triangle_id,
                        Buffer::diffuse,    Buffer::object_position, Buffer::motion_next,
                        Buffer::motion_prev};

// A 3×3 plane (scaled by `scale`, mesh in units of 1) 2·scale in front of a camera that pans
// sideways, everything shifted by `offset` along x.
GBufferImages buffers_at(double offset, double scale) {
  char json[2048];
  std::snprintf(json, sizeof json, R"({"name": "precision", "resolution": [96, 72], "fps": 25,
    "duration": 1, "lighting": {"enabled": true},
    "camera": {"fov": 35, "near": %.17g, "far": %.17g, "interpolation": "linear", "keys": [
      {"time": 0, "eye": [%.17g, %.17g, %.17g], "target": [%.17g, 0, 0]},
      {"time": 1, "eye": [%.17g, %.17g, %.17g], "target": [%.17g, 0, 0]}]},
    "objects": [{"name": "plane", "mesh": {"type": "plane", "size": [3, 3], "subdivisions": 4},
                 "rotate": [80, 10, 0], "scale": [%.17g, %.17g, %.17g], "translate": [%.17g, 0, 0]}]})",
                0.1 * scale, 10 * scale, offset - 0.2 * scale, 0.1 * scale, 2 * scale,
                offset - 0.2 * scale, offset + 0.2 * scale, 0.1 * scale, 2 * scale,
                offset + 0.2 * scale, scale, scale, scale, offset);
  const Scene scene = scene_from(json);
  FrameRenderer renderer(scene, kAll);
  renderer.render_gbuffer(scene.frame_time(12));
  return renderer.read_gbuffer(kAll);
}

struct Difference {
  double depth = 0, position = 0, motion = 0, diffuse = 0;  // largest absolute differences
  std::size_t ids = 0, masks = 0, pixels = 0;               // mismatching pixels, compared
};

Difference compare(const GBufferImages& a, const GBufferImages& b, double scale) {
  Difference d;
  for (std::size_t i = 0; i < a.object_id.size(); ++i) {
    d.ids += a.object_id[i] != b.object_id[i] || a.triangle_id[i] != b.triangle_id[i];
    if (a.object_id[i] == 0 || b.object_id[i] == 0) continue;
    ++d.pixels;
    d.depth = std::max(d.depth, std::abs(a.depth[i] - b.depth[i] / scale) / a.depth[i]);
    d.diffuse = std::max(d.diffuse, static_cast<double>(std::abs(a.diffuse[i] - b.diffuse[i])));
    for (int c = 0; c < 3; ++c) {
      const auto k = 3 * i + static_cast<std::size_t>(c);
      // Object space: the scale is in the model matrix.
      d.position = std::max(
          d.position, static_cast<double>(std::abs(a.object_position[k] - b.object_position[k])));
      if (c < 2) {
        d.motion =
            std::max(d.motion, static_cast<double>(std::abs(a.motion_next[k] - b.motion_next[k])));
        d.motion =
            std::max(d.motion, static_cast<double>(std::abs(a.motion_prev[k] - b.motion_prev[k])));
      } else {
        d.masks += a.motion_next[k] != b.motion_next[k] || a.motion_prev[k] != b.motion_prev[k];
      }
    }
  }
  return d;
}

TEST(GBufferPrecision, FarFromTheOriginAndFromMicroToMegaScales) {
  gl_context();
  const auto reference = buffers_at(0, 1);
  for (double offset : {0.0, 1e5})
    for (double scale : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
      const auto d = compare(reference, buffers_at(offset, scale), scale);
      std::printf(
          "offset %g scale %g: depth %.2e (relative) position %.2e motion %.2e px diffuse %.2e, "
          "%zu id / %zu mask mismatches over %zu pixels\n",
          offset, scale, d.depth, d.position, d.motion, d.diffuse, d.ids, d.masks, d.pixels);
      EXPECT_GT(d.pixels, 3000u);
      // Float rounding of the composed matrices: relative 1e-6 on depth, 1e-5 units of the
      // plane's size on positions, 1e-3 px on motion; a few edge pixels may flip their triangle.
      EXPECT_LT(d.depth, 1e-5) << offset << " " << scale;
      EXPECT_LT(d.position, 1e-5) << offset << " " << scale;
      EXPECT_LT(d.motion, 2e-3) << offset << " " << scale;
      EXPECT_LT(d.diffuse, 1e-3) << offset << " " << scale;
      EXPECT_LE(d.ids, 8u) << offset << " " << scale;
      EXPECT_LE(d.masks, 8u) << offset << " " << scale;
    }
}

}  // namespace
}  // namespace percept::render::methods_test

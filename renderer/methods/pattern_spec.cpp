#include "methods/pattern_spec.hpp"

#include <cmath>
#include <numbers>

#include "percept/render/patterns/random.hpp"

namespace percept::render {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;
}

patterns::GaborParams PatternSpec::layer(int l, bool isotropic) const {
  patterns::GaborParams p = gabor;
  p.orientation += l * layer_rotation;
  if (isotropic) p.orientation_spread = std::numbers::pi;
  return p;
}

PatternSpec read_pattern(config::Node& params) {
  PatternSpec spec;
  auto node = params.optional("pattern");
  if (!node) return spec;
  auto& g = spec.gabor;
  g.frequency = node->number_in("frequency", 1e-4, 0.5, g.frequency);
  g.bandwidth = node->number_in("bandwidth", 1e-4, 1.0, g.bandwidth);
  g.orientation = node->number_in("orientation", -360.0, 360.0, g.orientation / kDegree) * kDegree;
  g.orientation_spread =
      node->number_in("orientation_spread", 0.0, 180.0, g.orientation_spread / kDegree) * kDegree;
  g.impulses_per_kernel =
      node->number_in("impulses_per_kernel", 1.0, 1024.0, g.impulses_per_kernel);
  g.truncation = node->number_in("truncation", 1e-4, 0.5, g.truncation);
  spec.tile = static_cast<int>(node->integer("tile", spec.tile));
  if (spec.tile < 16 || spec.tile > 4096) node->fail_at("tile", "expected 16 to 4096 pixels");
  spec.layer_rotation =
      node->number_in("layer_rotation", -360.0, 360.0, spec.layer_rotation / kDegree) * kDegree;
  node->finish();
  return spec;
}

std::vector<float> pattern_tile(const PatternSpec& spec, int layers, bool isotropic,
                                std::uint64_t seed) {
  const auto n = static_cast<std::size_t>(spec.tile) * static_cast<std::size_t>(spec.tile);
  std::vector<float> rgba(4 * n, 0.0f);
  for (int l = 0; l < layers && l < 4; ++l) {
    const patterns::GaborNoise2D noise(
        spec.layer(l, isotropic),
        patterns::hash_combine({seed, 0x7061747465726eull, static_cast<std::uint64_t>(l)}),
        spec.tile);
    const auto values = noise.render_tile(spec.tile);
    double mean = 0, squares = 0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(n);
    for (double v : values) squares += (v - mean) * (v - mean);
    const double sd = std::sqrt(squares / static_cast<double>(n));
    const double scale = sd > 0 ? 1.0 / sd : 0.0;
    for (std::size_t i = 0; i < n; ++i)
      rgba[4 * i + static_cast<std::size_t>(l)] = static_cast<float>((values[i] - mean) * scale);
  }
  return rgba;
}

}  // namespace percept::render

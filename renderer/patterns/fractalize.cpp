#include "percept/render/patterns/fractalize.hpp"

#include <cmath>
#include <stdexcept>

namespace percept::render::patterns {
namespace {

// One line of the extended texture (period W, or 2W mirrored: T[0..W) then reversed) and its
// prefix sums; integral(u) = ∫_0^u E for the piecewise-constant E, any u >= 0.
class LineIntegral {
 public:
  LineIntegral(const float* values, int count, std::ptrdiff_t stride, Addressing addressing) {
    const int period = addressing == Addressing::mirrored ? 2 * count : count;
    line_.resize(period);
    for (int i = 0; i < count; ++i) {
      const float v = values[i * stride];
      line_[i] = v;
      if (addressing == Addressing::mirrored) line_[period - 1 - i] = v;
    }
    prefix_.assign(period + 1, 0.0);
    for (int i = 0; i < period; ++i) prefix_[i + 1] = prefix_[i] + line_[i];
  }

  double integral(double u) const {
    const double period = static_cast<double>(line_.size());
    const double turns = std::floor(u / period);
    const double v = u - turns * period;
    auto m = static_cast<std::size_t>(v);
    if (m >= line_.size()) m = line_.size() - 1;
    return turns * prefix_.back() + prefix_[m] + (v - static_cast<double>(m)) * line_[m];
  }

  double sample(double u) const {  // nearest pixel of the extension
    const double period = static_cast<double>(line_.size());
    double v = u - std::floor(u / period) * period;
    auto m = static_cast<std::size_t>(v);
    if (m >= line_.size()) m = line_.size() - 1;
    return line_[m];
  }

 private:
  std::vector<double> line_;
  std::vector<double> prefix_;
};

// Minifies along one axis: out[x] = (1/f) ∫_{f x}^{f x + f} E, for every line of the image.
// `out_length` samples along that axis (the other axis keeps its size).
Image minify_axis(const Image& in, double f, Addressing addressing, Minification minification,
                  bool along_x, int out_length) {
  Image out(along_x ? out_length : in.width, along_x ? in.height : out_length);
  const int length = along_x ? in.width : in.height;
  const int lines = along_x ? in.height : in.width;
  for (int l = 0; l < lines; ++l) {
    const float* start =
        along_x ? &in.pixels[static_cast<std::size_t>(l) * in.width] : &in.pixels[l];
    const std::ptrdiff_t stride = along_x ? 1 : in.width;
    const LineIntegral line(start, length, stride, addressing);
    for (int i = 0; i < out_length; ++i) {
      double value;
      if (minification == Minification::point) {
        value = line.sample(f * (i + 0.5));
      } else {
        value = (line.integral(f * (i + 1)) - line.integral(f * i)) / f;
      }
      const int x = along_x ? i : l, y = along_x ? l : i;
      out.at(x, y) = static_cast<float>(value);
    }
  }
  return out;
}

}  // namespace

Image minify(const Image& texture, double factor, Addressing addressing,
             Minification minification) {
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw std::invalid_argument("a minification factor must be a positive finite number");
  if (texture.empty()) return texture;
  // The box filter is separable, and so are the periodic and mirrored extensions.
  const Image rows = minify_axis(texture, factor, addressing, minification, true, texture.width);
  return minify_axis(rows, factor, addressing, minification, false, texture.height);
}

Image resize_area(const Image& image, int width, int height) {
  if (width < 1 || height < 1) throw std::invalid_argument("a resized image needs a positive size");
  const Image rows = minify_axis(image, static_cast<double>(image.width) / width,
                                 Addressing::periodic, Minification::area, true, width);
  return minify_axis(rows, static_cast<double>(image.height) / height, Addressing::periodic,
                     Minification::area, false, height);
}

void validate(const FractalizeOptions& options) {
  if (options.scales.empty())
    throw std::invalid_argument("fractalization needs at least one scale");
  if (options.scales.size() != options.weights.size())
    throw std::invalid_argument("fractalization needs as many weights as scales (got " +
                                std::to_string(options.weights.size()) + " weights for " +
                                std::to_string(options.scales.size()) + " scales)");
  double sum = 0.0;
  for (double s : options.scales)
    if (!(s > 0.0) || !std::isfinite(s))
      throw std::invalid_argument("fractalization scales must be positive finite numbers");
  for (double w : options.weights) {
    if (!(w >= 0.0) || !std::isfinite(w))
      throw std::invalid_argument("fractalization weights must be non-negative finite numbers");
    sum += w;
  }
  if (std::abs(sum - 1.0) > 1e-6)
    throw std::invalid_argument("fractalization weights must sum to 1 (they sum to " +
                                std::to_string(sum) + ")");
}

Image fractalize(const Image& texture, const FractalizeOptions& options) {
  validate(options);
  Image out(texture.width, texture.height, 0.0f);
  std::vector<double> acc(texture.pixels.size(), 0.0);
  const double mean = moments(texture).mean;
  double sum_w2 = 0.0;
  for (double w : options.weights) sum_w2 += w * w;
  const double norm = options.blend == Blend::variance_preserving ? 1.0 / std::sqrt(sum_w2) : 1.0;
  for (std::size_t i = 0; i < options.scales.size(); ++i) {
    const Image octave =
        options.scales[i] == 1.0 && options.minification == Minification::area
            ? texture
            : minify(texture, options.scales[i], options.addressing, options.minification);
    const double w = options.weights[i];
    if (options.blend == Blend::linear) {
      for (std::size_t p = 0; p < acc.size(); ++p) acc[p] += w * octave.pixels[p];
    } else {
      for (std::size_t p = 0; p < acc.size(); ++p) acc[p] += w * (octave.pixels[p] - mean);
    }
  }
  for (std::size_t p = 0; p < acc.size(); ++p)
    out.pixels[p] =
        static_cast<float>(options.blend == Blend::linear ? acc[p] : acc[p] * norm + mean);
  return out;
}

std::string to_string(Blend blend) {
  return blend == Blend::linear ? "linear" : "variance-preserving";
}

Blend blend_from_string(const std::string& name) {
  if (name == "linear") return Blend::linear;
  if (name == "variance-preserving") return Blend::variance_preserving;
  throw std::invalid_argument("unknown blend '" + name +
                              "' (expected linear or variance-preserving)");
}

}  // namespace percept::render::patterns

// Near-regular pattern: a lattice of motifs, each jittered in position, rotation, scale and ink
// (Liu et al.'s near-regular textures). S1 a square lattice of five-petal rosettes; S2 a
// hexagonal lattice of rings around a dot. Lattice sizes are integers (rows even for the
// hexagonal one), so the motifs wrap exactly.
#include "media/media_common.hpp"

namespace percept::render::patterns::media {
namespace {

struct Motif {
  double x, y;  // centre, pixels (unwrapped for this lattice site)
  double angle, scale, ink;
};

// Ink coverage of the motif at offset (dx, dy) from its centre; R the nominal radius.
double motif_cover(int variant, const Motif& m, double dx, double dy, double radius) {
  const double c = std::cos(m.angle), s = std::sin(m.angle);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double r = std::sqrt(lx * lx + ly * ly), phi = std::atan2(ly, lx);
  const double R = radius * m.scale;
  if (variant == 1) {
    const double edge = R * (0.5 + 0.5 * std::pow(std::abs(std::cos(2.5 * phi)), 0.8));
    const double petals = std::clamp(edge - r + 0.5, 0.0, 1.0);
    const double hole = std::clamp(0.16 * R - r + 0.5, 0.0, 1.0);
    return petals * (1.0 - hole);
  }
  const double ring = std::clamp(0.09 * R - std::abs(r - 0.78 * R) + 0.5, 0.0, 1.0);
  const double dot = std::clamp(0.28 * R - r + 0.5, 0.0, 1.0);
  return std::max(ring, dot);
}

}  // namespace

Image make_near_regular(int size, int variant, std::uint64_t seed) {
  const int nx = variant == 1 ? 8 : 9, ny = variant == 1 ? 8 : 10;
  const double sx = static_cast<double>(size) / nx, sy = static_cast<double>(size) / ny;
  const double radius = (variant == 1 ? 0.36 : 0.40) * std::min(sx, sy * (variant == 1 ? 1 : 1.15));
  const double jitter = variant == 1 ? 0.06 : 0.05;
  auto site = [&](long long i, long long j) {
    const int wi = wrap_index(i, nx), wj = wrap_index(j, ny);
    Rng rng(hash_combine({seed, static_cast<std::uint64_t>(wi), static_cast<std::uint64_t>(wj)}));
    Motif m;
    const double offset = variant == 2 && (wj % 2 == 1) ? 0.5 : 0.0;
    m.x = (static_cast<double>(i) + 0.5 + offset + jitter * rng.normal()) * sx;
    m.y = (static_cast<double>(j) + 0.5 + jitter * rng.normal()) * sy;
    m.angle = (variant == 1 ? 0.25 : 0.15) * rng.normal();
    m.scale = 1.0 + 0.07 * rng.normal();
    m.ink = rng.uniform(0.72, 0.9);
    return m;
  };
  // Draw every lattice site once; the pixel loop only looks them up.
  std::vector<Motif> motifs(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) motifs[static_cast<std::size_t>(j) * nx + i] = site(i, j);
  auto motif_at = [&](long long i, long long j) {
    Motif m = motifs[static_cast<std::size_t>(wrap_index(j, ny)) * nx + wrap_index(i, nx)];
    m.x += static_cast<double>(i - wrap_index(i, nx)) * sx;  // the copy in this tile
    m.y += static_cast<double>(j - wrap_index(j, ny)) * sy;
    return m;
  };
  Image image(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const auto j0 = static_cast<long long>(std::floor(cy / sy));
      double white = 1.0;
      for (long long j = j0 - 1; j <= j0 + 1; ++j) {
        const auto i0 = static_cast<long long>(std::floor(cx / sx));
        for (long long i = i0 - 1; i <= i0 + 1; ++i) {
          const Motif m = motif_at(i, j);
          const double cover = motif_cover(variant, m, cx - m.x, cy - m.y, radius);
          white = std::min(white, 1.0 - m.ink * cover);
        }
      }
      image.at(x, y) = static_cast<float>(0.95 * white);
    }
  }
  return image;
}

}  // namespace percept::render::patterns::media

#include "percept/render/patterns/contact_sheet.hpp"

#include <algorithm>

#include "percept/render/patterns/fractalize.hpp"

namespace percept::render::patterns {
namespace {

void blit(Image& target, const Image& source, int x0, int y0) {
  for (int y = 0; y < source.height; ++y)
    for (int x = 0; x < source.width; ++x) target.at(x0 + x, y0 + y) = source.at(x, y);
}

}  // namespace

Image contact_sheet(const std::vector<std::vector<const Image*>>& rows, int thumb, int gap,
                    float background) {
  std::size_t columns = 0;
  for (const auto& row : rows) columns = std::max(columns, row.size());
  const int n_rows = static_cast<int>(rows.size()), n_cols = static_cast<int>(columns);
  Image sheet(gap + n_cols * (thumb + gap), gap + n_rows * (thumb + gap), background);
  for (int r = 0; r < n_rows; ++r) {
    for (int c = 0; c < static_cast<int>(rows[r].size()); ++c) {
      const Image* image = rows[r][c];
      if (!image || image->empty()) continue;
      const Image small = image->width == thumb && image->height == thumb
                              ? *image
                              : resize_area(*image, thumb, thumb);
      blit(sheet, small, gap + c * (thumb + gap), gap + r * (thumb + gap));
    }
  }
  return sheet;
}

Image side_by_side(const Image& left, const Image& right, int gap, float background) {
  Image pair(left.width + gap + right.width, std::max(left.height, right.height), background);
  blit(pair, left, 0, 0);
  blit(pair, right, left.width + gap, 0);
  return pair;
}

}  // namespace percept::render::patterns

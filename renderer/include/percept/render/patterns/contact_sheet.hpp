#pragma once
// A contact sheet: rows of thumbnails (area-averaged) on a background, for looking at a whole
// gallery or study at once.
#include <vector>

#include "percept/render/patterns/image.hpp"

namespace percept::render::patterns {

// rows[r][c] may be null (an empty slot). thumb: thumbnail side in pixels.
Image contact_sheet(const std::vector<std::vector<const Image*>>& rows, int thumb, int gap,
                    float background = 1.0f);

// Two images side by side with a gap between them (the study's close-up pair).
Image side_by_side(const Image& left, const Image& right, int gap, float background = 1.0f);

}  // namespace percept::render::patterns

#pragma once
// The self-contained HTML report of `percept metric temporal`: a table of the per-stimulus
// measures and one SVG line plot over time per measure (no scripts, no external files), drawn
// with formats/svg.hpp.
#include <string>
#include <vector>

#include "percept/metrics/temporal.hpp"

namespace percept::metrics::temporal {
std::string report_html(const std::vector<StimulusMeasures>& all);
}

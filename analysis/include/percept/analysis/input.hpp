#pragma once
// Readers of the `percept stats` inputs (docs/formats.md): the ranking CSV and sample files.
// Bad input is a RuntimeError naming the file, row and column (1-based, header = row 1).
#include <string>
#include <vector>

#include "percept/analysis/ranking.hpp"

namespace percept::analysis {

RankingMatrix read_ranking_csv(const std::string& path);
RankingMatrix parse_ranking_csv(const std::string& text, const std::string& name);

// Numbers separated by newlines, commas or white space.
std::vector<double> read_samples(const std::string& path);
std::vector<double> parse_samples(const std::string& text, const std::string& name);

}  // namespace percept::analysis

#include "percept/analysis/input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "percept/analysis/plackett_luce.hpp"
#include "percept/core/errors.hpp"
#include "percept/formats/csv.hpp"

namespace percept::analysis {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RuntimeError("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A finite number or a sentence saying what is wrong with it.
bool parse_number(const std::string& cell, double& value, std::string& why) {
  if (cell.empty()) {
    why = "is empty";
    return false;
  }
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) {
    why = "is not a number ('" + cell + "')";
    return false;
  }
  if (std::isnan(value)) {
    why = "is NaN";
    return false;
  }
  if (std::isinf(value)) {
    why = "is infinite or out of range ('" + cell + "')";
    return false;
  }
  return true;
}

}  // namespace

RankingMatrix parse_ranking_csv(const std::string& text, const std::string& name) {
  std::vector<std::string> header;
  RankingMatrix matrix;
  std::vector<double> pos;
  for (auto& [row, cells] : formats::csv::parse(text, name, {.trim = true})) {
    if (header.empty()) {
      header = cells;
      for (std::size_t c = 0; c < header.size(); ++c)
        if (header[c].empty())
          throw RuntimeError(name + ": row " + std::to_string(row) + ", column " +
                             std::to_string(c + 1) + ": the item name is empty");
      if (header.size() < 2) throw RuntimeError(name + ": the header names fewer than 2 items");
      matrix = RankingMatrix(header);
      continue;
    }
    if (cells.size() != header.size())
      throw RuntimeError(name + ": row " + std::to_string(row) + " has " +
                         std::to_string(cells.size()) + " cells, the header has " +
                         std::to_string(header.size()));
    pos.resize(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      std::string why;
      if (!parse_number(cells[c], pos[c], why))
        throw RuntimeError(name + ": row " + std::to_string(row) + ", column " +
                           std::to_string(c + 1) + " (" + header[c] + ") " + why);
    }
    matrix.add_positions(pos);
  }
  if (header.empty()) throw RuntimeError(name + " is empty: expected a header row of item names");
  if (matrix.judges() == 0) throw RuntimeError(name + " has a header but no judge");
  return matrix;
}

RankingMatrix read_ranking_csv(const std::string& path) {
  return parse_ranking_csv(slurp(path), path);
}

PartialRankings parse_partial_ranking_csv(const std::string& text, const std::string& name) {
  PartialRankings out;
  for (const auto& [row, cells] : formats::csv::parse(text, name, {.trim = true})) {
    if (out.items.empty()) {
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (cells[c].empty())
          throw RuntimeError(name + ": row " + std::to_string(row) + ", column " +
                             std::to_string(c + 1) + ": the item name is empty");
      if (cells.size() < 2) throw RuntimeError(name + ": the header names fewer than 2 items");
      out.items = cells;
      continue;
    }
    if (cells.size() != out.items.size())
      throw RuntimeError(name + ": row " + std::to_string(row) + " has " +
                         std::to_string(cells.size()) + " cells, the header has " +
                         std::to_string(out.items.size()));
    std::vector<std::pair<double, std::size_t>> ranked;  // (position, item)
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (cells[c].empty()) continue;  // not ranked by this judge
      double v = 0;
      std::string why;
      if (!parse_number(cells[c], v, why) || v < 0)
        throw RuntimeError(name + ": row " + std::to_string(row) + ", column " +
                           std::to_string(c + 1) + " (" + out.items[c] + ") " +
                           (why.empty() ? "is negative" : why));
      if (v != 0) ranked.emplace_back(v, c);
    }
    std::sort(ranked.begin(), ranked.end());
    TiedRanking r;
    for (std::size_t k = 0; k < ranked.size(); ++k) {
      if (k == 0 || ranked[k].first != ranked[k - 1].first) r.emplace_back();
      r.back().push_back(ranked[k].second);
    }
    if (!r.empty()) out.rankings.push_back(std::move(r));
  }
  if (out.items.empty())
    throw RuntimeError(name + " is empty: expected a header row of item names");
  if (out.rankings.empty()) throw RuntimeError(name + " has a header but no judge ranks an item");
  return out;
}

PartialRankings read_partial_ranking_csv(const std::string& path) {
  return parse_partial_ranking_csv(slurp(path), path);
}

std::vector<double> parse_samples(const std::string& text, const std::string& name) {
  std::vector<double> out;
  std::string token;
  std::size_t line = 1, token_line = 1;
  auto flush = [&] {
    if (token.empty()) return;
    double v = 0;
    std::string why;
    if (!parse_number(token, v, why))
      throw RuntimeError(name + ": value " + std::to_string(out.size() + 1) + " (line " +
                         std::to_string(token_line) + ") " + why);
    out.push_back(v);
    token.clear();
  };
  for (char c : text) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      flush();
      if (c == '\n') ++line;
    } else {
      if (token.empty()) token_line = line;
      token += c;
    }
  }
  flush();
  if (out.empty()) throw RuntimeError(name + " holds no number");
  return out;
}

std::vector<double> read_samples(const std::string& path) {
  return parse_samples(slurp(path), path);
}

}  // namespace percept::analysis

#pragma once
// Finds the byte offset of the value at a JSON pointer in a JSON text that already parsed.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace percept::config::detail {

std::optional<std::size_t> locate(std::string_view text, const std::vector<std::string>& tokens);

// 1-based line and column (in bytes) of `offset`.
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset);

}  // namespace percept::config::detail

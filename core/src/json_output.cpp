#include "percept/core/json_output.hpp"

#include <cmath>
#include <ostream>

namespace percept::json_output {
namespace {

std::string describe(double v) {
  if (std::isnan(v)) return "is NaN";
  return v > 0 ? "is +infinity" : "is -infinity";
}

void replace_non_finite(nlohmann::json& node, const nlohmann::json::json_pointer& where,
                        std::vector<std::string>& warnings) {
  if (node.is_number_float()) {
    const double v = node.get<double>();
    if (!std::isfinite(v)) {
      warnings.push_back(where.to_string() + " " + describe(v) + "; written as null");
      node = nullptr;
    }
  } else if (node.is_object()) {
    for (auto& [key, child] : node.items()) replace_non_finite(child, where / key, warnings);
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) replace_non_finite(node[i], where / i, warnings);
  }
}

}  // namespace

void add_warning(nlohmann::json& value, std::string warning) {
  auto& list = value["warnings"];
  if (!list.is_array()) list = nlohmann::json::array();
  list.push_back(std::move(warning));
}

void sanitize(nlohmann::json& value) {
  std::vector<std::string> warnings;
  replace_non_finite(value, nlohmann::json::json_pointer{}, warnings);
  for (auto& w : warnings) add_warning(value, std::move(w));
}

void emit(std::ostream& out, nlohmann::json value) {
  sanitize(value);
  out << value.dump() << '\n';
  out.flush();
}

}  // namespace percept::json_output

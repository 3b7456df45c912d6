#include "percept/formats/method_labels.hpp"

#include <array>
#include <utility>

namespace percept::formats {

std::optional<std::string_view> method_label(std::string_view method) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 7> labels = {{
      {"plain", "Plain"},
      {"shower_door", "Shower Door"},
      {"texture_mapping", "Texture Mapping"},
      {"solid_texture", "Dynamic Solid Textures"},
      {"dynamic_2d", "Dynamic 2D Patterns"},
      {"npr_gabor", "NPR Gabor"},
      {"advection", "Advection"},
  }};
  for (const auto& [name, label] : labels)
    if (name == method) return label;
  return std::nullopt;
}

}  // namespace percept::formats

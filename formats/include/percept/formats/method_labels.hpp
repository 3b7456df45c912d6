#pragma once
// The thesis's names of the built-in methods (docs/formats.md): `render` writes them as the items'
// labels, and the report prints them for items whose label is only the method id capitalised.
#include <optional>
#include <string_view>

namespace percept::formats {

// "Shower Door" for "shower_door"; nothing for a name that is not a built-in method.
std::optional<std::string_view> method_label(std::string_view method);

}  // namespace percept::formats

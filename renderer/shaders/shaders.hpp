#pragma once
// The embedded GLSL sources (renderer/shaders/NAME.glsl), by file name without extension.
#include <string>
#include <string_view>

namespace percept::render {
const std::string& shader_source(std::string_view name);
}  // namespace percept::render

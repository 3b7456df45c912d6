#pragma once
// The back-end constructors behind create_context (one file each).
#include <memory>

#include "percept/render/context.hpp"

namespace percept::render {
std::unique_ptr<Context> create_osmesa_context(const ContextOptions& options);
std::unique_ptr<Context> create_egl_context(const ContextOptions& options);
std::unique_ptr<Context> create_glfw_window(const ContextOptions& options);
}  // namespace percept::render

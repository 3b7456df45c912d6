#include "percept/render/context.hpp"

#include <cstdlib>
#include <string>

#include "gl/backends.hpp"
#include "gl/gl.hpp"
#include "percept/core/errors.hpp"

namespace percept::render {

std::string to_string(Backend backend) {
  switch (backend) {
    case Backend::osmesa:
      return "osmesa";
    case Backend::egl:
      return "egl";
    case Backend::glfw:
      return "glfw";
  }
  return "?";
}

Backend parse_backend(const std::string& name) {
  if (name == "osmesa") return Backend::osmesa;
  if (name == "egl") return Backend::egl;
  if (name == "glfw") return Backend::glfw;
  throw UsageError("unknown GL back end '" + name + "'; choose osmesa, egl or glfw");
}

Backend default_backend() {
  const char* env = std::getenv("PERCEPT_GL_BACKEND");
  if (env && *env) return parse_backend(env);
  return Backend::osmesa;
}

void Context::load_gl(void* (*get_proc)(const char*), const std::string& backend_name) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc));
  if (version == 0 || !glGetString)
    throw RuntimeError(backend_name + " context: loading the OpenGL entry points failed");
  const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
  const auto* gl_version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  description_ =
      backend_name + ": " + (gl_version ? gl_version : "?") + " / " + (renderer ? renderer : "?");
  if (major < 4 || (major == 4 && minor < 5))
    throw RuntimeError(backend_name + " context offers OpenGL " + std::to_string(major) + "." +
                       std::to_string(minor) + ", the renderer needs 4.5 core");
}

std::unique_ptr<Context> create_context(const ContextOptions& options) {
  const std::string others = options.backend == Backend::osmesa ? "egl or glfw"
                             : options.backend == Backend::egl  ? "osmesa or glfw"
                                                                : "osmesa or egl";
  try {
    switch (options.backend) {
      case Backend::osmesa:
        return create_osmesa_context(options);
      case Backend::egl:
        return create_egl_context(options);
      case Backend::glfw:
        return create_glfw_window(options);
    }
  } catch (const RuntimeError& e) {
    throw RuntimeError(std::string(e.what()) + "; try another back end with --gl " + others +
                       " (or PERCEPT_GL_BACKEND)");
  }
  throw RuntimeError("unknown GL back end");
}

}  // namespace percept::render

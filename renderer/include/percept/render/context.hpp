#pragma once
// One interface for the OpenGL contexts the renderer runs on (Filament's Platform, Magnum's
// Windowless*Application): OSMesa (headless default), EGL (surfaceless or device; GPUs and
// Mesa >= 25.1) and a GLFW window (preview). All rendering goes to framebuffer objects, so the
// same code runs on each; a window only shows the final image.
#include <memory>
#include <string>

namespace percept::render {

enum class Backend { osmesa, egl, glfw };

std::string to_string(Backend backend);
// Parses "osmesa", "egl" or "glfw"; throws UsageError naming the choices otherwise.
Backend parse_backend(const std::string& name);
// The back end named by $PERCEPT_GL_BACKEND, else OSMesa.
Backend default_backend();

struct ContextOptions {
  Backend backend = Backend::osmesa;
  // GLFW only: a visible window of this size (hidden when false).
  bool visible = false;
  int width = 640;
  int height = 480;
  std::string title = "percept";
};

class Context {
 public:
  virtual ~Context() = default;
  virtual Backend backend() const = 0;
  // Makes the context current on this thread and (re)binds the GL loader to it.
  virtual void make_current() = 0;
  // "OSMesa: 4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string description() const { return description_; }

 protected:
  // Loads every GL entry point through `get_proc` and fills the description; throws
  // RuntimeError when the context offers less than GL 4.5 core.
  void load_gl(void* (*get_proc)(const char*), const std::string& backend_name);

 private:
  std::string description_;
};

// Creates a context and makes it current. Failure throws RuntimeError naming the back end that
// failed and how to pick another one (--gl / $PERCEPT_GL_BACKEND).
std::unique_ptr<Context> create_context(const ContextOptions& options);

}  // namespace percept::render

// GLFW: a window with an OpenGL 4.5 core context (preview; hidden for tests). Needs X.
#include "gl/gl.hpp"
// glad first; GLFW must not include a system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

#include "gl/backends.hpp"
#include "percept/core/errors.hpp"
#include "percept/render/window.hpp"

namespace percept::render {
namespace {

std::string last_glfw_error() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown error";
}

void* glfw_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

class GlfwWindow final : public Window {
 public:
  explicit GlfwWindow(const ContextOptions& options) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
      throw RuntimeError("GLFW needs an X display and $DISPLAY is not set (run under Xvfb)");
    if (!glfwInit()) throw RuntimeError("GLFW could not initialise: " + last_glfw_error());
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    window_ =
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window_) {
      const std::string why = last_glfw_error();
      glfwTerminate();
      throw RuntimeError("GLFW could not open an OpenGL 4.5 core window: " + why);
    }
    glfwSetWindowUserPointer(window_, this);
    make_current();
    glfwSwapInterval(1);
    load_gl(glfw_proc, "GLFW");
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
      auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
      if (action != GLFW_RELEASE && self->input_.on_key) self->input_.on_key(key);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
      auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
      if (self->input_.on_scroll) self->input_.on_scroll(dy);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
      const bool held = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
      if (held && self->has_cursor_ && self->input_.on_drag)
        self->input_.on_drag(x - self->cursor_x_, y - self->cursor_y_);
      self->cursor_x_ = x;
      self->cursor_y_ = y;
      self->has_cursor_ = true;
    });
  }
  ~GlfwWindow() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  Backend backend() const override { return Backend::glfw; }
  void make_current() override { glfwMakeContextCurrent(window_); }
  bool should_close() const override { return glfwWindowShouldClose(window_); }
  void poll_events() override { glfwPollEvents(); }
  void swap_buffers() override { glfwSwapBuffers(window_); }
  void framebuffer_size(int& width, int& height) const override {
    glfwGetFramebufferSize(window_, &width, &height);
  }
  void set_title(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }
  void set_input(Input input) override { input_ = std::move(input); }

 private:
  GLFWwindow* window_ = nullptr;
  Input input_;
  double cursor_x_ = 0, cursor_y_ = 0;
  bool has_cursor_ = false;
};

}  // namespace

std::unique_ptr<Context> create_glfw_window(const ContextOptions& options) {
  return std::make_unique<GlfwWindow>(options);
}

std::unique_ptr<Window> create_window(const ContextOptions& options) {
  try {
    return std::make_unique<GlfwWindow>(options);
  } catch (const RuntimeError& e) {
    throw RuntimeError(std::string(e.what()) +
                       "; the preview needs a display, render headless with 'percept render'");
  }
}

}  // namespace percept::render

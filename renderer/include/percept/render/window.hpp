#pragma once
// The GLFW back end as a window (preview): a Context plus events and a swap. Needs an X display.
#include <functional>
#include <memory>

#include "percept/render/context.hpp"

namespace percept::render {

class Window : public Context {
 public:
  struct Input {
    std::function<void(int key)> on_key;                // GLFW key codes, on press/repeat
    std::function<void(double dx, double dy)> on_drag;  // left button held, in pixels
    std::function<void(double steps)> on_scroll;        // vertical wheel steps
  };
  virtual bool should_close() const = 0;
  virtual void poll_events() = 0;
  virtual void swap_buffers() = 0;
  virtual void framebuffer_size(int& width, int& height) const = 0;
  virtual void set_title(const std::string& title) = 0;
  virtual void set_input(Input input) = 0;
};

// A visible (or hidden) GLFW window with an OpenGL 4.5 core context, made current.
std::unique_ptr<Window> create_window(const ContextOptions& options);

}  // namespace percept::render

#include "percept/render/preview.hpp"

#include "gl/gl.hpp"
// glad first; GLFW must not include a system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "percept/core/log.hpp"
#include "percept/render/frame_renderer.hpp"
#include "percept/render/window.hpp"
#include "shaders/shaders.hpp"

namespace percept::render {
namespace {

Curve constant(const Vec3& v) {
  return Curve({0.0}, {Eigen::VectorXd(v)}, Interpolation::linear, false, 0);
}

}  // namespace

int run_preview(Scene scene, const PreviewOptions& options) {
  auto window = create_window(
      {Backend::glfw, true, scene.width, scene.height, "percept preview: " + scene.name});
  const Camera original = scene.camera;
  FrameRenderer renderer(scene);
  gl::Program blit("blit", shader_source("fullscreen_vert"), shader_source("blit_frag"));
  gl::VertexArray empty = gl::make_empty_vertex_array();
  int frame = 0, method = 0, shown = 0;
  bool playing = !scene.still();
  // Orbit state (spherical about the target), taken from the camera at the current frame.
  std::optional<Vec3> orbit_target;
  double yaw = 0, pitch = 0, distance = 1;
  auto start_orbit = [&] {
    const double t = scene.frame_time(frame);
    const Vec3 eye = original.eye_at(t), target = original.target.at(t).head<3>();
    const Vec3 d = eye - target;
    distance = d.norm();
    yaw = std::atan2(d.x(), d.z());
    pitch = std::asin(d.y() / distance);
    orbit_target = target;
  };
  auto apply_orbit = [&] {
    const Vec3 d(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    scene.camera.eye = constant(*orbit_target + distance * d);
    scene.camera.target = constant(*orbit_target);
  };
  Window::Input input;
  input.on_key = [&](int key) {
    if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q)
      glfwSetWindowShouldClose(glfwGetCurrentContext(), 1);
    if (key == GLFW_KEY_SPACE) playing = !playing;
    if (key == GLFW_KEY_RIGHT) frame = (frame + 1) % scene.frame_count();
    if (key == GLFW_KEY_LEFT) frame = (frame + scene.frame_count() - 1) % scene.frame_count();
    if (key == GLFW_KEY_M) method = (method + 1) % static_cast<int>(renderer.method_count());
    if (key == GLFW_KEY_R) {
      scene.camera = original;
      orbit_target.reset();
    }
  };
  input.on_drag = [&](double dx, double dy) {
    if (!orbit_target) start_orbit();
    yaw -= dx * 0.01;
    pitch = std::clamp(pitch + dy * 0.01, -1.5, 1.5);
    apply_orbit();
  };
  input.on_scroll = [&](double steps) {
    if (!orbit_target) start_orbit();
    distance *= std::pow(0.9, steps);
    apply_orbit();
  };
  window->set_input(input);
  auto last = std::chrono::steady_clock::now();
  while (!window->should_close()) {
    window->poll_events();
    const auto now = std::chrono::steady_clock::now();
    if (playing && std::chrono::duration<double>(now - last).count() >= 1.0 / scene.fps) {
      frame = (frame + 1) % scene.frame_count();
      last = now;
    }
    renderer.render(scene.frame_time(frame));
    int w = 0, h = 0;
    window->framebuffer_size(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);  // the window: only the finished image is shown
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    blit.use();
    blit.set("u_image", 0);
    blit.set("u_window", Eigen::Vector2f(static_cast<float>(w), static_cast<float>(h)));
    glBindTextureUnit(0, renderer.color_texture(static_cast<std::size_t>(method)));
    glBindVertexArray(empty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    window->swap_buffers();
    window->set_title("percept preview: " + scene.name + " · " +
                      renderer.method_name(static_cast<std::size_t>(method)) + " · frame " +
                      std::to_string(frame) + "/" + std::to_string(scene.frame_count()));
    ++shown;
    if (options.exit_after_frames > 0 && shown >= options.exit_after_frames) break;
  }
  return shown;
}

}  // namespace percept::render

#pragma once
// `percept preview`: a GLFW window on a scene. Drag to orbit the camera about its target, wheel
// to dolly, left/right to step in time, space to play/pause, M to switch method, R to reset the
// camera, Q or Esc to quit.
#include "percept/render/scene.hpp"

namespace percept::render {

struct PreviewOptions {
  int exit_after_frames = 0;  // > 0: close after this many displayed frames (tests)
};

// Returns the number of frames displayed.
int run_preview(Scene scene, const PreviewOptions& options);

}  // namespace percept::render

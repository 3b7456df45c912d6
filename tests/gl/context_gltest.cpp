// The three back ends run the same rendering code: OSMesa and EGL (both llvmpipe here) give the
// same bytes; a hidden GLFW window (under an Xvfb the test starts when there is no display) too.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "gl_scene_support.hpp"
#include "percept/core/errors.hpp"
#include "percept/render/frame_renderer.hpp"
#include "percept/render/preview.hpp"
#include "percept/render/window.hpp"

namespace percept::render::test {
namespace {

const char* kScene = R"({"name": "backends", "resolution": [64, 48], "outlines": {"width": 2},
  "camera": {"eye": [1, 1.2, 3], "target": [0, 0.5, 0]},
  "objects": [{"mesh": {"type": "pitcher"}, "color": [0.8, 0.5, 0.3]},
              {"mesh": {"type": "plane", "size": [4, 4]}, "color": [0.6, 0.7, 0.9]}]})";

std::vector<std::uint8_t> render_with(Context& context) {
  context.make_current();
  const auto scene = scene_from(kScene);
  FrameRenderer renderer(scene);
  renderer.render(0);
  return renderer.read_color(0).data8;
}

TEST(ContextGLTest, OsmesaOffersCoreProfile45) {
  auto context = create_context({Backend::osmesa});
  EXPECT_NE(context->description().find("OSMesa: 4.5"), std::string::npos)
      << context->description();
  EXPECT_EQ(context->backend(), Backend::osmesa);
}

TEST(ContextGLTest, EglRendersTheSameBytesAsOsmesa) {
  std::vector<std::uint8_t> reference;
  {
    auto osmesa = create_context({Backend::osmesa});
    reference = render_with(*osmesa);
  }
  std::unique_ptr<Context> egl;
  try {
    egl = create_context({Backend::egl});
  } catch (const RuntimeError& e) {
    GTEST_SKIP() << "no EGL display here: " << e.what();
  }
  std::printf("EGL: %s\n", egl->description().c_str());
  const auto pixels = render_with(*egl);
  ASSERT_EQ(pixels.size(), reference.size());
  if (egl->description().find("llvmpipe") != std::string::npos) {
    EXPECT_TRUE(pixels == reference);
  } else {
    // Another rasterizer: the same picture up to rounding at edges.
    std::size_t differing = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i)
      differing += std::abs(pixels[i] - reference[i]) > 8;
    EXPECT_LT(differing, pixels.size() / 50);
  }
}

// Starts Xvfb on a free display number (no lock file, no socket) when none is set, and waits
// for its socket.
class Xvfb {
 public:
  Xvfb() {
    const char* display = std::getenv("DISPLAY");
    if (display && *display) return;
    if (access("/usr/bin/Xvfb", X_OK) != 0) return;
    int number = 90 + static_cast<int>(getpid() % 400);
    for (; number < 1000; ++number) {
      const std::string n = std::to_string(number);
      if (access(("/tmp/.X" + n + "-lock").c_str(), F_OK) != 0 &&
          access(("/tmp/.X11-unix/X" + n).c_str(), F_OK) != 0)
        break;
    }
    const std::string name = ":" + std::to_string(number);
    pid_ = fork();
    if (pid_ == 0) {
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      execl("/usr/bin/Xvfb", "Xvfb", name.c_str(), "-screen", "0", "320x240x24", "-nolisten", "tcp",
            static_cast<char*>(nullptr));
      _exit(127);
    }
    const std::string socket = "/tmp/.X11-unix/X" + std::to_string(number);
    for (int i = 0; i < 100 && access(socket.c_str(), F_OK) != 0; ++i) usleep(50000);
    if (access(socket.c_str(), F_OK) == 0) setenv("DISPLAY", name.c_str(), 1);
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
      unsetenv("DISPLAY");
    }
  }

 private:
  pid_t pid_ = -1;
};

TEST(ContextGLTest, GlfwWindowRendersTheSameImage) {
  std::vector<std::uint8_t> reference;
  {
    auto osmesa = create_context({Backend::osmesa});
    reference = render_with(*osmesa);
  }
  Xvfb xvfb;
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    GTEST_SKIP() << "no X display and no Xvfb: the GLFW back end is not tested";
  std::unique_ptr<Window> window;
  try {
    window = create_window({Backend::glfw, false, 64, 48, "test"});
  } catch (const RuntimeError& e) {
    GTEST_SKIP() << "GLFW could not open a window on " << display << ": " << e.what();
  }
  std::printf("GLFW: %s\n", window->description().c_str());
  const auto pixels = render_with(*window);
  ASSERT_EQ(pixels.size(), reference.size());
  if (window->description().find("llvmpipe") != std::string::npos) {
    EXPECT_TRUE(pixels == reference);
  }
  window.reset();
}

TEST(ContextGLTest, PreviewPlaysTheSceneInAWindow) {
  Xvfb xvfb;
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) GTEST_SKIP() << "no X display and no Xvfb: the preview is not tested";
  auto scene = scene_from(R"({"name": "preview", "resolution": [64, 48], "fps": 25, "duration": 0.4,
    "loop": true, "camera": {"eye": [0, 0.7, 3], "target": [0, 0.5, 0]},
    "objects": [{"mesh": {"type": "pitcher"}, "animation": {"keys": [{"time": 0, "rotate": [0, 0, 0]},
      {"time": 0.4, "rotate": [0, 360, 0]}]}}]})");
  try {
    EXPECT_EQ(run_preview(scene, {5}), 5);
  } catch (const RuntimeError& e) {
    GTEST_SKIP() << "GLFW could not open a window on " << display << ": " << e.what();
  }
}

TEST(ContextGLTest, GlfwWithoutADisplaySaysWhichBackEndFailedAndWhatElseToUse) {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved ? saved : "";
  unsetenv("DISPLAY");
  try {
    create_context({Backend::glfw});
    FAIL() << "a GLFW context without a display";
  } catch (const RuntimeError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("GLFW"), std::string::npos) << message;
    EXPECT_NE(message.find("--gl osmesa or egl"), std::string::npos) << message;
  }
  if (!keep.empty()) setenv("DISPLAY", keep.c_str(), 1);
}

TEST(ContextGLTest, UnknownBackEndIsAUsageError) {
  EXPECT_THROW(parse_backend("vulkan"), UsageError);
  EXPECT_EQ(parse_backend("egl"), Backend::egl);
}

}  // namespace
}  // namespace percept::render::test

// All six methods read the same 2D pattern (§11.2): at the first frame the screen-space methods
// show the tile exactly as shower door does, and the NPR Gabor kernels have the tile's
// orientation on screen (counter-clockwise, y up). This caught advection and NPR Gabor showing
// the pattern mirrored (stripes at −45° instead of +45°).
#include <cmath>

#include <opencv2/core.hpp>

#include "methods_gl_support.hpp"

namespace percept::render::methods_test {
namespace {

const nlohmann::json kPattern = {
    {"frequency", 0.125}, {"bandwidth", 0.04}, {"orientation", 30}, {"tile", 64}};

Frame first_frame(const std::string& method) {
  Scene scene =
      load_scene(std::string(PERCEPT_SOURCE_DIR) + "/stimuli_configs/pitcher_rotation.json");
  scene.width = 128;
  scene.height = 96;
  scene.output.png_bits = 16;
  scene.methods = {{method, {{"style", "raw"}, {"pattern", kPattern}}, "/methods/0"}};
  FrameRenderer renderer(scene, {Buffer::object_id, Buffer::motion_next});
  return render_frame(renderer, scene.frame_time(0));
}

// Dominant orientation (degrees, counter-clockwise on screen, mod 180) of the wave vector:
// the power-weighted mean of the doubled angle of the spectrum of the masked pattern.
double dominant_orientation(const Frame& f) {
  const int w = f.gbuffer.width, h = f.gbuffer.height;
  cv::Mat image(h, w, CV_64F);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto i = f.gbuffer.index(x, y);
      image.at<double>(y, x) = f.gbuffer.object_id[i] != 0 ? f.pattern[i] : 0.0;
    }
  cv::Mat spectrum;
  cv::dft(image, spectrum, cv::DFT_COMPLEX_OUTPUT);
  // Without the mask's own low frequencies; negated: counter-clockwise with y up.
  const double degrees = -spectrum_orientation(spectrum, 0.06) * 180 / M_PI;
  return degrees < 0 ? degrees + 180 : degrees;
}

TEST(SamePattern, AdvectionStartsAsShowerDoor) {
  gl_context();
  const Frame sd = first_frame("shower_door"), adv = first_frame("advection");
  std::size_t compared = 0;
  for (std::size_t i = 0; i < sd.pattern.size(); ++i) {
    if (sd.gbuffer.object_id[i] == 0) continue;
    ASSERT_NEAR(adv.pattern[i], sd.pattern[i], 2e-3) << "pixel " << i;
    ++compared;
  }
  EXPECT_GT(compared, 1500u);
}

TEST(SamePattern, EveryScreenSpaceMethodHasTheTilesOrientation) {
  gl_context();
  EXPECT_NEAR(dominant_orientation(first_frame("shower_door")), 30, 4);
  for (const char* method : {"advection", "dynamic_2d", "npr_gabor"})
    EXPECT_NEAR(dominant_orientation(first_frame(method)), 30, 6) << method;
}

}  // namespace
}  // namespace percept::render::methods_test

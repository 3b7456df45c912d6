// The optical flow algorithms OpenCV 4.6 offers, by name, on 8-bit luma.
#include <opencv2/optflow.hpp>
#include <opencv2/video.hpp>

#include "percept/core/errors.hpp"
#include "percept/metrics/temporal.hpp"

namespace percept::metrics::temporal {
namespace {

cv::Mat to_u8(const cv::Mat& luma) {
  cv::Mat u8;
  luma.convertTo(u8, CV_8U, 255.0);
  return u8;
}

cv::Mat dis(int preset, const cv::Mat& a, const cv::Mat& b) {
  cv::Mat flow;
  cv::DISOpticalFlow::create(preset)->calc(a, b, flow);
  return flow;
}

}  // namespace

const std::vector<std::string>& flow_algorithms() {
  static const std::vector<std::string> names = {
      "dis_ultrafast", "dis_fast", "dis_medium", "farneback", "deepflow", "dualtvl1", "pcaflow"};
  return names;
}

cv::Mat compute_flow(const std::string& algorithm, const cv::Mat& a_luma, const cv::Mat& b_luma) {
  const cv::Mat a = to_u8(a_luma), b = to_u8(b_luma);
  if (algorithm == "dis_ultrafast") return dis(cv::DISOpticalFlow::PRESET_ULTRAFAST, a, b);
  if (algorithm == "dis_fast") return dis(cv::DISOpticalFlow::PRESET_FAST, a, b);
  if (algorithm == "dis_medium") return dis(cv::DISOpticalFlow::PRESET_MEDIUM, a, b);
  cv::Mat flow;
  if (algorithm == "farneback") {
    // OpenCV's sample parameters (pyramid 0.5, 3 levels, 15 px window, 3 iterations, poly 5/1.2).
    cv::calcOpticalFlowFarneback(a, b, flow, 0.5, 3, 15, 3, 5, 1.2, 0);
  } else if (algorithm == "deepflow") {
    cv::optflow::createOptFlow_DeepFlow()->calc(a, b, flow);
  } else if (algorithm == "dualtvl1") {
    cv::optflow::createOptFlow_DualTVL1()->calc(a, b, flow);
  } else if (algorithm == "pcaflow") {
    cv::optflow::createOptFlow_PCAFlow()->calc(a, b, flow);
  } else {
    std::string list;
    for (const auto& name : flow_algorithms()) list += (list.empty() ? "" : ", ") + name;
    throw UsageError("unknown flow algorithm '" + algorithm + "' (one of " + list + ")");
  }
  return flow;
}

}  // namespace percept::metrics::temporal

// Popping is counted exactly: hand-made block energies (threshold, ratio, window, loop wrap,
// connectivity), then a synthetic frame sequence with pops injected at known frames and places
// through the whole measure (flow, warp, residual, blocks).
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "percept/metrics/temporal.hpp"

namespace t = percept::metrics::temporal;

namespace {

std::vector<std::vector<double>> flat_energies(int frames, int blocks, double v) {
  return std::vector<std::vector<double>>(static_cast<std::size_t>(frames),
                                          std::vector<double>(static_cast<std::size_t>(blocks), v));
}

TEST(TemporalPops, CountsIsolatedHighBlocksAndJoinsNeighbours) {
  const t::Options o;
  auto e = flat_energies(10, 6 * 4, 0.01);  // 6 × 4 blocks
  e[3][0] = 1.0;                            // one event
  e[5][7] = 1.0, e[5][14] = 1.0;            // diagonal neighbours (1,1) and (2,2): one event
  e[5][23] = 1.0;                           // far corner: a second event in frame 5
  e[8][10] = 0.2;                           // below pop_energy: none
  const auto events = t::detect_pops(e, 6, 4, false, o);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].frame, 3);
  EXPECT_EQ(events[1].frame, 5);
  EXPECT_EQ(events[1].blocks, 2);
  EXPECT_EQ(events[2].frame, 5);
  EXPECT_EQ(events[2].x, 5 * 8 + 4);
  EXPECT_EQ(events[2].y, 3 * 8 + 4);
}

TEST(TemporalPops, SustainedChangeIsNotAPop) {
  const t::Options o;
  auto e = flat_energies(10, 4, 0.01);
  for (int f = 2; f < 8; ++f) e[f][1] = 1.0;  // high for six frames: continuous, not sudden
  e[4][2] = 1.0;
  e[5][2] = 1.0;  // two frames: each sees one high neighbour of four (median 0.01)
  const auto events = t::detect_pops(e, 4, 1, false, o);
  // Block 1: every frame of the run has at least two high neighbours of four (median ≥ 0.505,
  // 1 < 4 × 0.505), so none pops.
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].frame, 4);
  EXPECT_EQ(events[0].x, 2 * 8 + 4);
  EXPECT_EQ(events[1].frame, 5);
}

TEST(TemporalPops, LoopWrapsTheWindowAndNaNBlocksNeverPop) {
  const t::Options o;
  auto e = flat_energies(5, 2, 0.01);
  e[0][0] = 1.0;
  e[3][0] = 2.0, e[4][0] = 2.0;
  e[2][1] = NAN;
  // Without loop: frame 0 sees frames 1, 2 (low): a pop; frame 3 sees 1, 2, 4 (median 0.01): a
  // pop; frame 4 sees 2, 3 (median 1.005): not.
  const auto open = t::detect_pops(e, 2, 1, false, o);
  ASSERT_EQ(open.size(), 2u);
  EXPECT_EQ(open[0].frame, 0);
  EXPECT_EQ(open[1].frame, 3);
  // With loop frame 0 also sees 3 and 4 (median 1.005), frame 3 sees 1, 2, 4, 0 (median
  // 0.505 × 4 > 2): nothing pops.
  EXPECT_EQ(t::detect_pops(e, 2, 1, true, o).size(), 0u);
}

// Smooth random noise in [0, 1] (blurred white noise, unit contrast ≈ 0.15).
cv::Mat noise(cv::Size size, std::mt19937& rng) {
  std::normal_distribution<float> n;
  cv::Mat m(size, CV_32F);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<float>(y, x) = n(rng);
  cv::GaussianBlur(m, m, {0, 0}, 1.2);
  cv::Scalar mean, sd;
  cv::meanStdDev(m, mean, sd);
  return (m - mean[0]) / sd[0];
}

TEST(TemporalPops, InjectedPopsInASequenceAreCountedExactly) {
  std::mt19937 rng(7);
  const cv::Size size(128, 96);
  const cv::Mat base = noise(size, rng);
  cv::Mat current = base.clone();
  // (frame where the new patch appears, x, y): it stays, so the change is in pair frame − 1.
  const std::vector<std::array<int, 3>> pops = {
      {4, 10, 10}, {7, 80, 20}, {7, 30, 60}, {11, 96, 64}};
  t::Sequence s;
  s.id = "synthetic";
  for (int f = 0; f < 14; ++f) {
    for (const auto& p : pops)
      if (p[0] == f) noise({12, 12}, rng).copyTo(current(cv::Rect(p[1], p[2], 12, 12)));
    // Continuous change: a slow contrast oscillation of ±10 % (not a pop).
    const double contrast = 0.15 * (1 + 0.1 * std::sin(2 * 3.14159265358979 * f / 14));
    cv::Mat frame = 0.5 + contrast * current;
    s.frames.push_back(frame);
  }
  const auto m = t::measure(s, nullptr, t::Options{});
  ASSERT_EQ(m.pop_events.size(), pops.size());
  for (std::size_t i = 0; i < pops.size(); ++i) {
    EXPECT_EQ(m.pop_events[i].frame, pops[i][0] - 1);
    EXPECT_NEAR(m.pop_events[i].x, pops[i][1] + 6, 12);
    EXPECT_NEAR(m.pop_events[i].y, pops[i][2] + 6, 12);
  }
  EXPECT_EQ(m.pops, 4);
  // The oscillation is continuous change: small but not zero.
  EXPECT_GT(m.continuous, 0.005);
  EXPECT_LT(m.continuous, 0.1);
}

}  // namespace

#include "percept/core/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

using percept::Progress;

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(Progress::format_duration(0), "0:00");
  EXPECT_EQ(Progress::format_duration(61.4), "1:01");
  EXPECT_EQ(Progress::format_duration(3725), "1:02:05");
  EXPECT_EQ(Progress::format_duration(NAN), "--:--");
  EXPECT_EQ(Progress::format_duration(-1), "--:--");
}

TEST(Progress, LinesModePrintsFinalCount) {
  testing::internal::CaptureStderr();
  {
    Progress p("Frames", 8, Progress::Mode::lines);
    for (int i = 0; i < 8; ++i) p.tick();
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("Frames: 8/8"), std::string::npos) << err;
  EXPECT_NE(err.find("done in"), std::string::npos) << err;
}

TEST(Progress, QuietPrintsNothingAndTicksFromThreads) {
  testing::internal::CaptureStderr();
  {
    Progress p("Work", 4000, Progress::Mode::quiet);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&p] {
        for (int i = 0; i < 1000; ++i) p.tick();
      });
    for (auto& t : threads) t.join();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

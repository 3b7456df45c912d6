#pragma once
// Stand-ins for ffmpeg and ffprobe that fail and leave a mark, for the tests that an unchanged
// input is not decoded again: while one lives, PERCEPT_FFMPEG points percept at it.
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace percept::test {

class FailingFfmpeg {
 public:
  explicit FailingFfmpeg(const std::filesystem::path& dir)
      : bin_(dir / "fake-ffmpeg"), mark_(dir / "ffmpeg-ran") {
    std::filesystem::create_directories(bin_);
    for (const char* tool : {"ffmpeg", "ffprobe"}) {
      std::ofstream(bin_ / tool) << "#!/bin/sh\ntouch '" << mark_.string() << "'\nexit 1\n";
      std::filesystem::permissions(bin_ / tool, std::filesystem::perms::owner_all);
    }
    ::setenv("PERCEPT_FFMPEG", (bin_ / "ffmpeg").c_str(), 1);
  }
  ~FailingFfmpeg() { ::unsetenv("PERCEPT_FFMPEG"); }
  FailingFfmpeg(const FailingFfmpeg&) = delete;
  FailingFfmpeg& operator=(const FailingFfmpeg&) = delete;

  bool ran() const { return std::filesystem::exists(mark_); }

 private:
  std::filesystem::path bin_, mark_;
};

}  // namespace percept::test

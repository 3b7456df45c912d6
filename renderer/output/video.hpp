#pragma once
// Video loops from PNG frames through ffmpeg: H.264 MP4 (yuv420p, +faststart) and VP9 WebM that
// chromium plays, at constant quality; and a lossless FFV1 MKV (RGB, bit exact) for metrics.
// yuv420p needs even sizes: odd widths/heights are padded by one pixel (edge colour).
#include <filesystem>
#include <string>

#include "percept/render/scene.hpp"

namespace percept::render {

enum class VideoKind { mp4, webm, lossless };

// `pattern` is an ffmpeg image pattern such as DIR/frame_%04d.png (frames from 0).
void encode_video(VideoKind kind, const std::filesystem::path& pattern, double fps,
                  const VideoSettings& settings, const std::filesystem::path& out);

// The ffmpeg executable ($PERCEPT_FFMPEG or "ffmpeg" on PATH).
std::string ffmpeg_program();

}  // namespace percept::render

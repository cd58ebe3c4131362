// Images out: PNG stills (libpng) and videos through an ffmpeg child fed raw RGB frames on a
// pipe (PNG compression is the bottleneck of a frame loop, x264 on raw frames is not).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace solobench::render {

// An RGB8 picture, rows top-down (row 0 is the top of the picture), no padding.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // (height × width × 3)

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}
  const uint8_t* pixel(int x, int y) const {
    return &rgb[(static_cast<size_t>(y) * width + x) * 3];
  }
  uint8_t* pixel(int x, int y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// Writes an 8-bit RGB PNG at zlib level 1 (fast; stills are many and big). Throws
// std::runtime_error naming the file when it cannot be written.
void WritePng(const std::filesystem::path& file, const Image& image);

// The images side by side, left to right, top-aligned; a shorter one is padded black.
Image TileHorizontally(const std::vector<Image>& images);

enum class VideoFormat { kMp4, kGif };

// Streams frames to `ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - ...`: H.264 in MP4
// (yuv420p, so width and height must be even), or a GIF with a palette made from the clip.
// ffmpeg's messages go to a log beside the output, kept only when it fails.
class VideoWriter {
 public:
  // Starts ffmpeg. Throws std::runtime_error when ffmpeg is not on PATH (or at $SOLOBENCH_FFMPEG)
  // or cannot start, std::invalid_argument for odd MP4 sizes or fps ≤ 0.
  VideoWriter(const std::filesystem::path& file, int width, int height, double fps,
              VideoFormat format);
  ~VideoWriter();  // closes without throwing; Close() first to learn whether it worked
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Sends one frame (its size must be the writer's). Throws when ffmpeg has gone away.
  void Write(const Image& frame);
  // Ends the stream and waits for ffmpeg; throws std::runtime_error with ffmpeg's exit status
  // and the end of its log when it failed.
  void Close();

  int frames() const { return frames_; }

 private:
  std::filesystem::path file_, log_;
  int width_, height_;
  int fd_ = -1;  // write end of ffmpeg's stdin
  pid_t pid_ = -1;
  int frames_ = 0;
};

// The ffmpeg executable: $SOLOBENCH_FFMPEG when set, else "ffmpeg" looked up on PATH.
std::string FfmpegExecutable();

}  // namespace solobench::render

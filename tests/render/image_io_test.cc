#include "render/image_io.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace solobench::render {
namespace {

std::filesystem::path ImageDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("solobench_image_io_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// reads an 8-bit RGB PNG with libpng, independently of WritePng
Image ReadPngRgb(const std::filesystem::path& file) {
  FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + file.string());
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    throw std::runtime_error("libpng cannot read " + file.string());
  }
  png_init_io(png, f);
  png_read_info(png, info);
  EXPECT_EQ(png_get_color_type(png, info), PNG_COLOR_TYPE_RGB);
  EXPECT_EQ(png_get_bit_depth(png, info), 8);
  Image im(static_cast<int>(png_get_image_width(png, info)),
           static_cast<int>(png_get_image_height(png, info)));
  for (int y = 0; y < im.height; ++y) png_read_row(png, im.pixel(0, y), nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return im;
}

TEST(ImageIo, PngRoundTrip) {
  Image im(37, 21);  // odd sizes: no row padding may creep in
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      uint8_t* p = im.pixel(x, y);
      p[0] = static_cast<uint8_t>(7 * x);
      p[1] = static_cast<uint8_t>(11 * y);
      p[2] = static_cast<uint8_t>((x * y) ^ 0x5a);
    }
  const auto file = ImageDir("png") / "round_trip.png";
  WritePng(file, im);
  const Image back = ReadPngRgb(file);
  EXPECT_EQ(back.width, im.width);
  EXPECT_EQ(back.height, im.height);
  EXPECT_EQ(back.rgb, im.rgb);
  std::filesystem::remove_all(file.parent_path());
}

TEST(ImageIo, PngErrorsNameTheFile) {
  Image im(4, 4);
  try {
    WritePng("/nonexistent-dir/x.png", im);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
}

TEST(ImageIo, TileHorizontally) {
  Image a(2, 1), b(1, 2);
  a.pixel(1, 0)[0] = 10;
  b.pixel(0, 1)[2] = 20;
  const Image t = TileHorizontally({a, b});
  EXPECT_EQ(t.width, 3);
  EXPECT_EQ(t.height, 2);
  EXPECT_EQ(t.pixel(1, 0)[0], 10);
  EXPECT_EQ(t.pixel(2, 1)[2], 20);
  EXPECT_EQ(t.pixel(0, 1)[0], 0);  // padding under the shorter image
}

TEST(ImageIo, VideoWriterChecksItsArguments) {
  EXPECT_THROW(VideoWriter("/tmp/x.mp4", 641, 480, 30, VideoFormat::kMp4), std::invalid_argument);
  EXPECT_THROW(VideoWriter("/tmp/x.mp4", 640, 480, 0, VideoFormat::kMp4), std::invalid_argument);
}

TEST(ImageIo, MissingFfmpegIsAClearError) {
  setenv("SOLOBENCH_FFMPEG", "/nonexistent/ffmpeg", 1);
  try {
    VideoWriter w(ImageDir("missing") / "x.mp4", 64, 48, 30, VideoFormat::kMp4);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("\"/nonexistent/ffmpeg\" not found"), std::string::npos)
        << e.what();
  }
  unsetenv("SOLOBENCH_FFMPEG");
}

TEST(ImageIo, FfmpegFailureReportsItsLog) {
  EXPECT_THROW(VideoWriter("/nonexistent-dir/x.mp4", 64, 48, 30, VideoFormat::kMp4),
               std::runtime_error);
  // ffmpeg knows no container for this name: its exit status and message come back
  const auto dir = ImageDir("fail");
  try {
    VideoWriter w(dir / "x.unknown_container", 64, 48, 30, VideoFormat::kMp4);
    w.Write(Image(64, 48));
    w.Close();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg exited with status"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace solobench::render

#include "render/image_io.h"
#include "harness/core/output_file.h"

#include <fcntl.h>
#include <png.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace solobench::render {
namespace {

std::string FormatFps(double fps) {
  std::ostringstream s;
  s.precision(10);
  s << fps;
  return s.str();
}

// the last lines of ffmpeg's log, for an error message
std::string LogTail(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.size() > 1500) text = "..." + text.substr(text.size() - 1500);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text.empty() ? "(no output)" : text;
}

// write(2) with SIGPIPE blocked: a dead ffmpeg becomes EPIPE, not the death of this process
bool WriteAll(int fd, const uint8_t* data, size_t size) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  if (!ok && errno == EPIPE) {
    // consume the pending SIGPIPE so that unblocking does not deliver it
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

}  // namespace

void WritePng(const std::filesystem::path& file, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("WritePng: " + file.string() + ": image is " +
                                std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " with " + std::to_string(image.rgb.size()) + " bytes");
  // written beside and renamed into place: a failed write keeps the old image
  core::WriteThroughTemporary(file, [&](const std::filesystem::path& tmp) {
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw core::WriteError(file.string() + ": cannot write (" + std::strerror(errno) + ")");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
      png_destroy_write_struct(&png, nullptr);
      std::fclose(f);
      throw std::runtime_error("cannot write " + file.string() + ": libpng initialisation failed");
    }
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::fclose(f);
      throw core::WriteError(file.string() + ": cannot write (libpng error)");
    }
    png_init_io(png, f);
    png_set_compression_level(png, 1);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
                 static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y)
      png_write_row(png, const_cast<png_bytep>(image.pixel(0, y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fclose(f) != 0)
      throw core::WriteError(file.string() + ": cannot write (" + std::strerror(errno) + ")");
  });
}

Image TileHorizontally(const std::vector<Image>& images) {
  int width = 0, height = 0;
  for (const Image& im : images) {
    width += im.width;
    height = std::max(height, im.height);
  }
  Image out(width, height);
  int x0 = 0;
  for (const Image& im : images) {
    for (int y = 0; y < im.height; ++y)
      std::memcpy(out.pixel(x0, y), im.pixel(0, y), static_cast<size_t>(im.width) * 3);
    x0 += im.width;
  }
  return out;
}

std::string FfmpegExecutable() {
  const char* env = std::getenv("SOLOBENCH_FFMPEG");
  return env && *env ? env : "ffmpeg";
}

VideoWriter::VideoWriter(const std::filesystem::path& file, int width, int height, double fps,
                         VideoFormat format)
    : file_(file), log_(file.string() + ".ffmpeg.log"), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || !(fps > 0))
    throw std::invalid_argument("VideoWriter: " + file.string() + ": bad size " +
                                std::to_string(width) + "x" + std::to_string(height) + " or fps " +
                                FormatFps(fps));
  if (format == VideoFormat::kMp4 && (width % 2 || height % 2))
    throw std::invalid_argument("VideoWriter: " + file.string() + ": H.264 yuv420p needs an even " +
                                "width and height, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  const auto folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  if (!std::filesystem::is_directory(folder))
    throw std::runtime_error("cannot write " + file.string() + ": folder " + folder.string() +
                             " does not exist");
  const std::string exe = FfmpegExecutable();
  std::vector<std::string> args = {
      exe,         "-hide_banner",
      "-loglevel", "error",
      "-f",        "rawvideo",
      "-pix_fmt",  "rgb24",
      "-s",        std::to_string(width) + "x" + std::to_string(height),
      "-r",        FormatFps(fps),
      "-i",        "-"};
  if (format == VideoFormat::kMp4) {
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p"});
  } else {
    // one palette for the whole clip: better colours than ffmpeg's default 256-colour cube
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse",
                             "-loop", "0", "-f", "gif"});
  }
  args.insert(args.end(), {"-y", file.string()});

  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw std::runtime_error("VideoWriter: pipe: " + std::string(std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[0]);
  if (rc != 0) {
    ::close(pipe_fds[1]);
    pid_ = -1;
    std::error_code ec;
    std::filesystem::remove(log_, ec);
    if (rc == ENOENT)
      throw std::runtime_error("cannot write " + file.string() + ": \"" + exe +
                               "\" not found (MP4 and GIF output need ffmpeg on PATH, or its path "
                               "in SOLOBENCH_FFMPEG)");
    throw std::runtime_error("cannot write " + file.string() + ": starting " + exe + ": " +
                             std::strerror(rc));
  }
  fd_ = pipe_fds[1];
}

VideoWriter::~VideoWriter() {
  try {
    if (pid_ > 0) Close();
  } catch (const std::exception&) {
    // the destructor of an abandoned video: nothing to report to
  }
}

void VideoWriter::Write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("VideoWriter: " + file_.string() + ": frame is " +
                                std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                ", the video " + std::to_string(width_) + "x" +
                                std::to_string(height_));
  if (fd_ < 0) throw std::logic_error("VideoWriter: " + file_.string() + " is closed");
  if (!WriteAll(fd_, frame.rgb.data(), frame.rgb.size())) {
    const std::string why = std::strerror(errno);
    try {
      Close();
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string(e.what()) + " (frame " + std::to_string(frames_) + ": " +
                               why + ")");
    }
    throw std::runtime_error("cannot write " + file_.string() +
                             ": ffmpeg stopped reading at frame " + std::to_string(frames_) + ": " +
                             why);
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (pid_ <= 0) return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  pid_t r;
  while ((r = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (r < 0)
    throw std::runtime_error("cannot write " + file_.string() +
                             ": waiting for ffmpeg: " + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    std::error_code ec;
    std::filesystem::remove(log_, ec);
    return;
  }
  const std::string how = WIFEXITED(status)
                              ? "exited with status " + std::to_string(WEXITSTATUS(status))
                              : "was killed by signal " + std::to_string(WTERMSIG(status));
  throw std::runtime_error("cannot write " + file_.string() + ": ffmpeg " + how + ": " +
                           LogTail(log_) + " (log: " + log_.string() + ")");
}

}  // namespace solobench::render

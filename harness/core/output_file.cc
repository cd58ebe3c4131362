#include "harness/core/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace solobench::core {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void Fail(const fs::path& path, const std::string& what, int error) {
  throw WriteError(path.string() + ": " + what + " (" + std::strerror(error) + ")");
}

// Every byte of `content` into the new file `tmp`; errno on failure, 0 on success. No fsync:
// the threat is a killed process or a full disk, not a lost machine, and a sync per episode's
// trajectory would cost more than the episode.
int WriteAll(const fs::path& tmp, std::string_view content) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  int error = 0;
  for (size_t done = 0; done < content.size() && error == 0;) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno != EINTR) error = errno;
    if (n > 0) done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;  // some file systems report only here
  return error;
}

}  // namespace

fs::path TemporaryBeside(const fs::path& path) {
  // the extension stays last: ffmpeg chooses its container by it
  fs::path tmp = path;
  tmp.replace_filename(path.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                       path.extension().string());
  return tmp;
}

void CommitTemporary(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(tmp, ec);
  if (ec || size == 0) {
    fs::remove(tmp, ec);
    throw WriteError(path.string() + ": cannot write (the program writing it left no output)");
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    fs::remove(tmp, ec);
    Fail(path, "cannot write", error);
  }
}

void WriteFileAtomically(const fs::path& path, std::string_view content) {
  const fs::path tmp = TemporaryBeside(path);
  if (const int error = WriteAll(tmp, content); error != 0) {
    std::error_code ec;
    fs::remove(tmp, ec);
    Fail(path, "cannot write", error);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::error_code ec;
    fs::remove(tmp, ec);
    Fail(path, "cannot write", error);
  }
}

void OutputFile::Commit() { WriteFileAtomically(path_, text_.view()); }

void CopyFileAtomically(const fs::path& from, const fs::path& to) {
  WriteThroughTemporary(to, [&](const fs::path& tmp) {
    std::error_code ec;
    fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
    if (ec) Fail(to, "cannot copy " + from.string() + " here", ec.value());
  });
}

void CreateDirectories(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) Fail(dir, "cannot create the folder", ec.value());
  if (!fs::is_directory(dir, ec)) Fail(dir, "cannot create the folder", ENOTDIR);
}

}  // namespace solobench::core

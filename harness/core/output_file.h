// Every file solobench writes is written whole or not at all: its content goes to a temporary
// file beside it, which is renamed over the destination only once every byte is written. A
// full disk, a read-only folder or a kill mid-write leaves what was there before (a good
// report is never replaced by a truncated one), and the failure is an error, never silence.
#pragma once

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace solobench::core {

// An output could not be written: "PATH: cannot write (No space left on device)". Commands
// exit with their own code for it (3), apart from bad input (2).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `content` to `path` through "STEM.tmp-PID.EXT" in the same folder, then renames it into
// place. The folder must exist. Throws WriteError naming `path` and the system's reason; the
// temporary file is removed on failure.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// The same for writers that take a stream: text goes to memory and reaches `path` on Commit().
// Destroyed without Commit(), it writes nothing (an exception on the way leaves the old file).
class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path path) : path_(std::move(path)) {}
  std::ostream& stream() { return text_; }
  void Commit();  // throws WriteError
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::ostringstream text_;
};

// create_directories, throwing WriteError "DIR: cannot create the folder (Permission denied)".
void CreateDirectories(const std::filesystem::path& dir);

// Copies `from` to `to` the same way (an old copy stays until the new one is whole).
void CopyFileAtomically(const std::filesystem::path& from, const std::filesystem::path& to);

// Runs `write`, which fills `path` through an external program or library (gnuplot, ffmpeg,
// libpng) given the temporary name, then renames it into place; throws WriteError when the
// temporary file is missing or empty afterwards, and removes it.
template <class Write>
void WriteThroughTemporary(const std::filesystem::path& path, Write&& write);

// ---- implementation --------------------------------------------------------------------------

// "STEM.tmp-PID.EXT": unique per process, so concurrent runs never write into each other's file.
std::filesystem::path TemporaryBeside(const std::filesystem::path& path);
void CommitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path);

template <class Write>
void WriteThroughTemporary(const std::filesystem::path& path, Write&& write) {
  const std::filesystem::path tmp = TemporaryBeside(path);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  CommitTemporary(tmp, path);
}

}  // namespace solobench::core

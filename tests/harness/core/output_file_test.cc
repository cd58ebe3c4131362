#include "harness/core/output_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/temp_dir.h"

namespace solobench::core {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t FilesIn(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

// While alive, files this process writes may not grow beyond `bytes`: write() then fails with
// EFBIG, as on a full disk (SIGXFSZ, which would kill the process, is ignored meanwhile).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(OutputFile, WritesAndReplacesWholeLeavingNoTemporary) {
  const fs::path dir = testing::ProcessTempDir("solobench_output_file_") / "replace";
  CreateDirectories(dir);
  WriteFileAtomically(dir / "a.txt", "first");
  WriteFileAtomically(dir / "a.txt", "second, longer");
  EXPECT_EQ(Read(dir / "a.txt"), "second, longer");
  OutputFile f(dir / "b.csv");
  f.stream() << "x,y\n1,2\n";
  EXPECT_FALSE(fs::exists(dir / "b.csv")) << "nothing reaches the file before Commit";
  f.Commit();
  EXPECT_EQ(Read(dir / "b.csv"), "x,y\n1,2\n");
  EXPECT_EQ(FilesIn(dir), 2u);
}

TEST(OutputFile, AFailedWriteKeepsTheOldFileAndSaysWhy) {
  const fs::path dir = testing::ProcessTempDir("solobench_output_file_") / "full";
  CreateDirectories(dir);
  WriteFileAtomically(dir / "report.md", "the good report\n");
  const std::string big(1 << 20, 'x');
  try {
    FileSizeLimit limit(4096);
    WriteFileAtomically(dir / "report.md", big);
    ADD_FAILURE() << "a write past the limit succeeded";
  } catch (const WriteError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "report.md").string() + ": cannot write (File too large)");
  }
  EXPECT_EQ(Read(dir / "report.md"), "the good report\n");
  EXPECT_EQ(FilesIn(dir), 1u) << "the temporary file is removed";
}

TEST(OutputFile, AMissingFolderIsAWriteErrorNamingThePath) {
  const fs::path file = testing::ProcessTempDir("solobench_output_file_") / "no" / "such" / "f";
  try {
    WriteFileAtomically(file, "x");
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const WriteError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": cannot write (No such file or directory)");
  }
}

TEST(OutputFile, CreateDirectoriesRefusesAFileInTheWay) {
  const fs::path dir = testing::ProcessTempDir("solobench_output_file_") / "blocked";
  CreateDirectories(dir);
  WriteFileAtomically(dir / "trajectories", "a file, not a folder");
  EXPECT_THROW(CreateDirectories(dir / "trajectories"), WriteError);
  EXPECT_THROW(CreateDirectories(dir / "trajectories" / "below"), WriteError);
}

TEST(OutputFile, ThroughTemporaryRenamesWhatTheWriterMadeAndRefusesNothing) {
  const fs::path dir = testing::ProcessTempDir("solobench_output_file_") / "external";
  CreateDirectories(dir);
  WriteFileAtomically(dir / "plot.svg", "<svg>old</svg>");
  fs::path used;
  WriteThroughTemporary(dir / "plot.svg", [&](const fs::path& tmp) {
    used = tmp;
    std::ofstream(tmp) << "<svg>new</svg>";
  });
  EXPECT_EQ(used.extension(), ".svg") << "the extension stays last, for ffmpeg";
  EXPECT_EQ(Read(dir / "plot.svg"), "<svg>new</svg>");
  // a program that wrote nothing leaves the old file, and says so
  EXPECT_THROW(WriteThroughTemporary(dir / "plot.svg", [](const fs::path&) {}), WriteError);
  EXPECT_EQ(Read(dir / "plot.svg"), "<svg>new</svg>");
  EXPECT_EQ(FilesIn(dir), 1u);
  CopyFileAtomically(dir / "plot.svg", dir / "copy.svg");
  EXPECT_EQ(Read(dir / "copy.svg"), "<svg>new</svg>");
}

}  // namespace
}  // namespace solobench::core

#include "render/episode_render.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

namespace solobench::render {
namespace {

using solobench::testing::kRobots;

// A robot standing under PD for `duration_s` on `terrain`.
RenderSubject Stand(const std::string& robot, double duration_s, sim::TerrainKind terrain) {
  RenderSubject s;
  s.spec.duration_s = duration_s;
  s.spec.sim.terrain.kind = terrain;
  s.spec.policy.backend = "pd_hold";
  s.seed = 7;
  s.model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(kRobots, robot));
  s.policy = episode::MakePolicy(s.spec.policy, *s.model);
  return s;
}

std::filesystem::path RenderDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("solobench_render_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// stdout of a command, or "" when it cannot run
std::string Capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  std::array<char, 256> buf;
  while (fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  return out;
}

// outputs stay for a look when SOLOBENCH_KEEP_RENDERS is set
void Clean(const std::filesystem::path& dir) {
  if (!std::getenv("SOLOBENCH_KEEP_RENDERS")) std::filesystem::remove_all(dir);
}

class EpisodeRenderTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }
};

TEST_F(EpisodeRenderTest, FrameCount) {
  EXPECT_EQ(VideoFrameCount(1.0, 30), 30);
  EXPECT_EQ(VideoFrameCount(15.0, 30), 450);
  EXPECT_EQ(VideoFrameCount(0.72, 30), 21);
  EXPECT_EQ(VideoFrameCount(0.0, 30), 1);
}

TEST_F(EpisodeRenderTest, FramesAreTheNearestSamplesAndReplayExactly) {
  const RenderSubject subject = Stand("solo8", 1.0, sim::TerrainKind::kUneven);
  const RecordedEpisode a = RecordEpisode(subject, 30, {0.5, 99});
  ASSERT_EQ(a.frames.size(), 30u);
  const double dt = a.outcome.trajectory.control_dt_s;
  for (size_t k = 0; k < a.frames.size(); ++k)
    EXPECT_LE(std::abs(a.frames[k].t_s - k / 30.0), dt / 2 + 1e-9) << k;
  EXPECT_NEAR(a.stills[0].t_s, 0.5, 1e-9);
  EXPECT_NEAR(a.stills[1].t_s, a.outcome.trajectory.end_time_s, 1e-9);  // past the end: last
  ASSERT_TRUE(a.ground.terrain);
  EXPECT_EQ(a.trail_W.size(), a.outcome.trajectory.samples.size());
  // the same job again gives the same poses, bit for bit
  const RecordedEpisode b = RecordEpisode(subject, 30, {});
  ASSERT_EQ(b.frames.size(), a.frames.size());
  for (size_t k = 0; k < a.frames.size(); ++k) {
    ASSERT_EQ(a.frames[k].primitives.size(), b.frames[k].primitives.size());
    for (size_t i = 0; i < a.frames[k].primitives.size(); ++i)
      EXPECT_EQ(a.frames[k].primitives[i].X_WS.matrix(), b.frames[k].primitives[i].X_WS.matrix());
  }
}

TEST_F(EpisodeRenderTest, OneSecondToMp4GifStillsAndPaths) {
  const RenderSubject subject = Stand("solo8", 1.0, sim::TerrainKind::kFlat);
  RenderRequest req;
  req.raster.width = 320;
  req.raster.height = 240;
  req.out_dir = RenderDir("video");
  req.stem = "solo8";
  req.mp4 = req.gif = req.paths = true;
  req.stills_s = {0.0, 0.5};
  const RenderResult res = RenderEpisodes({subject}, req);
  EXPECT_EQ(res.frames, 30);
  for (const char* name :
       {"solo8.mp4", "solo8.gif", "solo8_t0.00s.png", "solo8_t0.50s.png", "solo8_paths.png"})
    EXPECT_TRUE(std::filesystem::exists(req.out_dir / name)) << name;
  EXPECT_EQ(res.written.size(), 5u);

  // what ffprobe counts in the file: episode time × fps frames, lasting the episode
  const std::string probe = Capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,duration,width,height -of csv=p=0 " +
      (req.out_dir / "solo8.mp4").string());
  int width = 0, height = 0, frames = 0;
  double duration = 0;
  ASSERT_EQ(std::sscanf(probe.c_str(), "%d,%d,%lf,%d", &width, &height, &duration, &frames), 4)
      << probe;
  EXPECT_EQ(width, 320);
  EXPECT_EQ(height, 240);
  EXPECT_EQ(frames, 30);
  EXPECT_NEAR(duration, 1.0, 1e-3);
  const std::string gif = Capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 " +
      (req.out_dir / "solo8.gif").string());
  EXPECT_EQ(std::atoi(gif.c_str()), 30) << gif;
  Clean(req.out_dir);
}

TEST_F(EpisodeRenderTest, SideBySideTilesTheJobs) {
  RenderRequest req;
  req.raster.width = 160;
  req.raster.height = 120;
  req.out_dir = RenderDir("side");
  req.stem = "pair";
  req.mp4 = true;
  const RenderResult res = RenderEpisodes(
      {Stand("solo8", 0.4, sim::TerrainKind::kFlat), Stand("solo9", 0.4, sim::TerrainKind::kFlat)},
      req);
  EXPECT_EQ(res.frames, 12);
  ASSERT_EQ(res.outcomes.size(), 2u);
  const std::string probe = Capture(
      "ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 " +
      (req.out_dir / "pair.mp4").string());
  EXPECT_EQ(probe, "320,120\n");
  Clean(req.out_dir);
}

TEST_F(EpisodeRenderTest, BasePathsShowTheCircle) {
  // a synthetic circle of radius 1 m about (1, 0): its far side (2, 0) is drawn
  metrics::Trajectory traj;
  for (int i = 0; i <= 200; ++i) {
    metrics::TrajectorySample s;
    s.t_s = 0.02 * i;
    const double a = M_PI * i / 200;  // half a lap
    s.p_WR = Eigen::Vector3d(1 - std::cos(a), std::sin(a), 0.25);
    traj.samples.push_back(s);
  }
  RasterOptions raster;
  raster.width = 200;
  raster.height = 200;
  const Image im = DrawBasePaths({&traj}, 0.0, raster);
  // the circle's bottom (1, −1) lies on the fit only, the path's top (1, 1) on both
  size_t coloured = 0;
  for (size_t i = 0; i < im.rgb.size(); i += 3)
    coloured += im.rgb[i] > 200 && im.rgb[i + 1] < 120 && im.rgb[i + 2] < 120;  // the red path
  EXPECT_GT(coloured, 100u);
}

// Not a timed test: prints the figures (run with --gtest_also_run_disabled_tests).
TEST_F(EpisodeRenderTest, DISABLED_Benchmark) {
  std::ostringstream out;
  RenderBenchmark(kRobots, RenderDir("bench"), out);
  std::cout << out.str();
  std::filesystem::remove_all(RenderDir("bench"));
}

}  // namespace
}  // namespace solobench::render

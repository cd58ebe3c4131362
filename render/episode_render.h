// Episode replays: one or more episodes (a model, a policy, an EpisodeSpec and a seed) run again
// through RunEpisode (same spec, same seed, same bits as the stored run) with an observer that
// keeps the scene at the video frame times, then drawn to PNG stills, an MP4 and/or a GIF; several
// jobs side by side, tiled left to right in one frame; and a top-down picture of the base paths
// with their fitted turning circles.
//
// Frame times: frame k of a video at fps shows t_k = k / fps, for k = 0 … N−1 with
// N = floor(end_time · fps) (at least 1), so a 1 s episode at 30 fps is 30 frames and a 1 s
// clip. Each frame shows the control sample nearest t_k (ties to the earlier one); at 50 Hz
// control and 30 fps no sample shows twice. A still at time t shows the sample nearest t (the
// last one when t is past the end) with the follow camera snapped onto the base.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <memory>

#include "harness/episode/episode.h"
#include "harness/episode/policy.h"
#include "render/camera.h"
#include "render/rasterizer.h"
#include "render/scene.h"

namespace solobench::render {

// What to replay: everything that decides an episode. A stored run's job gives the same spec
// and seed, so the replay is that episode, bit for bit.
struct RenderSubject {
  std::shared_ptr<const sim::RobotModel> model;
  std::shared_ptr<const episode::Policy> policy;
  episode::EpisodeSpec spec;
  uint64_t seed = 0;
};

// The scene of one control sample.
struct FrameScene {
  double t_s = 0;                                          // the sample's time
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  // root pose (camera)
  std::vector<ScenePrimitive> primitives;                  // robot, then contact markers
  size_t trail_samples = 0;                                // base path samples up to here
};

// An episode replayed and kept for drawing.
struct RecordedEpisode {
  Scene ground;                          // terrain mesh only (empty: the plane)
  std::vector<FrameScene> frames;        // one per video frame
  std::vector<FrameScene> stills;        // one per requested still time, in request order
  std::vector<Eigen::Vector3d> trail_W;  // base path on the ground, one point per sample
  episode::EpisodeOutcome outcome;
};

// Number of video frames of an episode that ended at end_time_s: floor(end · fps + 1e-9), ≥ 1.
int VideoFrameCount(double end_time_s, double fps);

// Replays the subject's job and keeps the frames (contact markers when `contacts`).
RecordedEpisode RecordEpisode(const RenderSubject& subject, double fps,
                              const std::vector<double>& stills_s, bool contacts = true);

struct RenderRequest {
  RasterOptions raster;  // the size of one tile: side by side frames are (n · width) × height
  CameraSpec camera;
  double fps = 30;
  std::filesystem::path out_dir = ".";
  std::string stem = "episode";  // files: STEM.mp4, STEM.gif, STEM_t1.50s.png, STEM_paths.png
  bool mp4 = false;
  bool gif = false;
  std::vector<double> stills_s;
  bool paths = false;    // the top-down base path picture
  bool contacts = true;  // markers under feet in contact
  bool trail = true;     // the base path so far, on the ground
};

struct RenderResult {
  std::vector<std::filesystem::path> written;     // in the order written
  int frames = 0;                                 // video frames (the longest episode's)
  std::vector<episode::EpisodeOutcome> outcomes;  // per subject
  double simulate_s = 0;                          // wall time replaying the episodes
  double draw_s = 0;                              // wall time drawing and encoding the frames
};

// Replays every subject and writes what the request asks for. Several subjects are drawn side
// by side; one that ended earlier holds its last frame.
RenderResult RenderEpisodes(const std::vector<RenderSubject>& subjects,
                            const RenderRequest& request);

// Draws the frames of recorded episodes side by side, frame by frame, calling `sink` with each
// tiled frame (the benchmark's and RenderEpisodes' loop).
void DrawRecorded(const std::vector<const RecordedEpisode*>& episodes, const RasterOptions& raster,
                  const CameraSpec& camera, bool trail, double fps,
                  const std::function<void(const Image&)>& sink);

// The base paths seen from above, orthographic, framed on the paths: each path a line strip in
// its own colour, and its fitted circle (metrics::FitCircle over t ≥ steady_start_s) as a loop
// in a lighter shade when the fit is a finite circle.
Image DrawBasePaths(const std::vector<const metrics::Trajectory*>& trajectories,
                    double steady_start_s, const RasterOptions& raster, const Scene& ground = {});

// Renders solo9 standing on uneven ground (15 s, pd_hold) at 640×480, 450 frames, and prints
// frames/s for drawing alone and drawing + MP4 encoding to `out` (a temporary MP4 in tmp_dir).
void RenderBenchmark(const std::filesystem::path& robots_dir, const std::filesystem::path& tmp_dir,
                     std::ostream& out, int frames = 450);

}  // namespace solobench::render

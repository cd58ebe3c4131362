#include "render/episode_render.h"
#include "harness/core/output_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "metrics/turning.h"
#include "render/image_io.h"

namespace solobench::render {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// one colour per side-by-side subject: the paths picture tells them apart
const Eigen::Vector4d kPathRgba[] = {{0.85, 0.15, 0.1, 1}, {0.1, 0.35, 0.9, 1},
                                     {0.1, 0.65, 0.2, 1},  {0.75, 0.3, 0.85, 1},
                                     {0.95, 0.6, 0.05, 1}, {0.1, 0.7, 0.75, 1}};
const Eigen::Vector4d kContactRgba{0.9, 0.1, 0.1, 1};
const Eigen::Vector4d kTrailRgba{1.0, 0.85, 0.1, 1};
constexpr double kMarkerRadius_m = 0.028;
constexpr double kMarkerThickness_m = 0.004;
constexpr double kTrailLift_m = 0.004;  // above the ground, clear of its triangles

double GroundHeight(const sim::HeightField& field, double x, double y) {
  return field.empty() ? 0.0 : field.HeightAt(x, y);
}

// the radius of a foot link's sphere, where contact markers sit below the foot centre
double FootRadius(const sim::RobotModel& model, int link) {
  for (const sim::Primitive& v : model.links[static_cast<size_t>(link)].visuals)
    if (v.kind == sim::Primitive::Kind::kSphere) return v.size.x();
  return 0.0;
}

std::string TimeTag(double t_s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2fs", t_s);
  return buf;
}

}  // namespace

int VideoFrameCount(double end_time_s, double fps) {
  return std::max(1, static_cast<int>(std::floor(end_time_s * fps + 1e-9)));
}

namespace {

// The terrain's tile as a mesh: only the samples off z = 0 and one cell around them, since the
// flat border is the plane's to draw and meshing it would multiply the triangles tenfold. None
// for a flat world.
std::optional<TerrainMesh> MeshTile(const sim::HeightField& field) {
  int x0 = field.nx, x1 = -1, y0 = field.ny, y1 = -1;
  for (int iy = 0; iy < field.ny; ++iy)
    for (int ix = 0; ix < field.nx; ++ix)
      if (field.at(ix, iy) != 0.0) {
        x0 = std::min(x0, ix), x1 = std::max(x1, ix);
        y0 = std::min(y0, iy), y1 = std::max(y1, iy);
      }
  if (x1 < 0) return std::nullopt;
  const double c = field.cell_m, ox = field.origin_x_m, oy = field.origin_y_m;
  TerrainMesh mesh = MeshHeightField(field, ox + (x0 - 1) * c, ox + (x1 + 1) * c, oy + (y0 - 1) * c,
                                     oy + (y1 + 1) * c);
  if (mesh.indices.empty()) return std::nullopt;
  return mesh;
}

// The robot at one sample; with `foot_radius`, a flat disc on the ground under each foot in
// contact.
FrameScene SceneOf(const sim::RobotModel& model, const sim::World& world,
                   const sim::RobotState& state, const std::vector<double>* foot_radius) {
  FrameScene fs;
  fs.t_s = state.t_s;
  fs.X_WR = Eigen::Isometry3d::Identity();
  fs.X_WR.translation() = state.p_WR;
  fs.X_WR.linear() = state.q_WR.toRotationMatrix();
  Scene scene;
  AddRobot(model, world.LinkPoses(), &scene);
  for (size_t f = 0; foot_radius && f < state.foot_contact.size() && f < state.p_WF.size(); ++f) {
    if (!state.foot_contact[f]) continue;
    ScenePrimitive d;
    d.kind = sim::Primitive::Kind::kCylinder;
    d.X_WS.translation() =
        state.p_WF[f] - Eigen::Vector3d(0, 0, f < foot_radius->size() ? (*foot_radius)[f] : 0.0);
    d.size = Eigen::Vector3d(kMarkerRadius_m, kMarkerThickness_m, 0);
    d.rgba = kContactRgba;
    scene.primitives.push_back(d);
  }
  fs.primitives = std::move(scene.primitives);
  return fs;
}

}  // namespace

RecordedEpisode RecordEpisode(const RenderSubject& subject, double fps,
                              const std::vector<double>& stills_s, bool contacts) {
  if (!subject.model || !subject.policy)
    throw std::invalid_argument("RecordEpisode: the subject lacks a model or policy");
  if (!(fps > 0)) throw std::invalid_argument("RecordEpisode: fps must be > 0");
  const sim::RobotModel& model = *subject.model;
  RecordedEpisode rec;
  std::vector<double> foot_radius;
  for (int f : model.foot_links) foot_radius.push_back(FootRadius(model, f));
  std::vector<bool> still_done(stills_s.size(), false);
  rec.stills.resize(stills_s.size());
  FrameScene last;
  bool meshed = false;

  // the scene of the sample the observer sees; frames and stills copy it when it is nearest
  auto observe = [&](const sim::Simulation& sim) {
    const sim::World& world = sim.world();
    const sim::RobotState& state = sim.state();
    const double dt = sim.control_dt_s();
    if (!meshed) {
      rec.ground.terrain = MeshTile(world.terrain());
      meshed = true;
    }
    const Eigen::Vector3d p = state.p_WR;
    rec.trail_W.emplace_back(p.x(), p.y(),
                             GroundHeight(world.terrain(), p.x(), p.y()) + kTrailLift_m);
    FrameScene fs = SceneOf(model, world, state, contacts ? &foot_radius : nullptr);
    fs.trail_samples = rec.trail_W.size();

    // frames whose time is nearer this sample than the next (ties to this, the earlier one)
    const double reach = fs.t_s + dt / 2 + 1e-9;
    while (static_cast<double>(rec.frames.size()) / fps <= reach) rec.frames.push_back(fs);
    for (size_t i = 0; i < stills_s.size(); ++i) {
      if (!still_done[i] && stills_s[i] <= reach) {
        rec.stills[i] = fs;
        still_done[i] = true;
      }
    }
    last = std::move(fs);
  };
  episode::SimulationObserver observer(observe);
  rec.outcome = episode::RunEpisode(model, *subject.policy, subject.spec, subject.seed,
                                    {.observer = &observer});
  // frames past the end were taken at the last sample; stills past it show that sample
  const int n = VideoFrameCount(rec.outcome.trajectory.end_time_s, fps);
  if (static_cast<int>(rec.frames.size()) > n) rec.frames.resize(static_cast<size_t>(n));
  while (static_cast<int>(rec.frames.size()) < n) rec.frames.push_back(last);
  for (size_t i = 0; i < stills_s.size(); ++i)
    if (!still_done[i]) rec.stills[i] = last;
  return rec;
}

namespace {

// one subject's rasterizer, camera and reusable scene
struct Tile {
  std::unique_ptr<Rasterizer> raster;
  std::unique_ptr<CameraRig> rig;
  Scene scene;
};

std::vector<Polyline> TrailLines(const RecordedEpisode& e, const FrameScene& f, bool trail) {
  std::vector<Polyline> lines;
  if (!trail || f.trail_samples < 2) return lines;
  Polyline l;
  l.points_W.assign(e.trail_W.begin(), e.trail_W.begin() + static_cast<long>(f.trail_samples));
  l.rgba = kTrailRgba;
  l.width_px = 2;
  lines.push_back(std::move(l));
  return lines;
}

std::vector<Tile> MakeTiles(const std::vector<const RecordedEpisode*>& episodes,
                            const RasterOptions& raster, const CameraSpec& camera) {
  std::vector<Tile> tiles(episodes.size());
  for (size_t i = 0; i < episodes.size(); ++i) {
    tiles[i].raster = std::make_unique<Rasterizer>(raster);
    tiles[i].rig = std::make_unique<CameraRig>(camera, tiles[i].raster->aspect());
    tiles[i].scene.terrain = episodes[i]->ground.terrain;
  }
  return tiles;
}

Image Compose(std::vector<Image> images) {
  return images.size() == 1 ? std::move(images.front()) : TileHorizontally(images);
}

}  // namespace

void DrawRecorded(const std::vector<const RecordedEpisode*>& episodes, const RasterOptions& raster,
                  const CameraSpec& camera, bool trail, double fps,
                  const std::function<void(const Image&)>& sink) {
  std::vector<Tile> tiles = MakeTiles(episodes, raster, camera);
  size_t n = 0;
  for (const RecordedEpisode* e : episodes) n = std::max(n, e->frames.size());
  for (size_t k = 0; k < n; ++k) {
    std::vector<Image> images;
    for (size_t i = 0; i < episodes.size(); ++i) {
      const RecordedEpisode& e = *episodes[i];
      const FrameScene& f = e.frames[std::min(k, e.frames.size() - 1)];
      tiles[i].scene.primitives = f.primitives;
      // the video clock, not the held sample's, so a finished tile's camera settles
      const Camera cam = tiles[i].rig->Update(f.X_WR, static_cast<double>(k) / fps);
      images.push_back(tiles[i].raster->Draw(tiles[i].scene, cam, TrailLines(e, f, trail)));
    }
    sink(Compose(std::move(images)));
  }
}

Image DrawBasePaths(const std::vector<const metrics::Trajectory*>& trajectories,
                    double steady_start_s, const RasterOptions& raster, const Scene& ground) {
  std::vector<Polyline> lines;
  Eigen::AlignedBox2d box;
  for (size_t i = 0; i < trajectories.size(); ++i) {
    const metrics::Trajectory& traj = *trajectories[i];
    const Eigen::Vector4d rgba = kPathRgba[i % std::size(kPathRgba)];
    Polyline path;
    path.rgba = rgba;
    path.width_px = 3;
    std::vector<Eigen::Vector2d> steady;
    for (const metrics::TrajectorySample& s : traj.samples) {
      // high above the ground: the view is orthographic, height only keeps it in front
      path.points_W.emplace_back(s.p_WR.x(), s.p_WR.y(), 1.0);
      box.extend(s.p_WR.head<2>());
      if (s.t_s >= steady_start_s) steady.push_back(s.p_WR.head<2>());
    }
    lines.push_back(std::move(path));
    const metrics::CircleFit fit = metrics::FitCircle(steady);
    if (!fit.straight && std::isfinite(fit.radius_m) && fit.radius_m < 100) {
      Polyline circle;
      circle.rgba = 0.5 * rgba + Eigen::Vector4d(0.5, 0.5, 0.5, 0.5);
      circle.loop = true;
      circle.width_px = 2;
      for (int k = 0; k < 180; ++k) {
        const double a = 2 * M_PI * k / 180;
        circle.points_W.emplace_back(fit.center_W.x() + fit.radius_m * std::cos(a),
                                     fit.center_W.y() + fit.radius_m * std::sin(a), 0.9);
      }
      // frame the circle too unless it dwarfs the paths (a nearly straight walk)
      if (fit.radius_m < 10) {
        box.extend(fit.center_W - Eigen::Vector2d::Constant(fit.radius_m));
        box.extend(fit.center_W + Eigen::Vector2d::Constant(fit.radius_m));
      }
      lines.push_back(std::move(circle));
    }
  }
  if (box.isEmpty()) box.extend(Eigen::Vector2d::Zero());
  Rasterizer r(raster);
  const Eigen::Vector2d size = box.sizes();
  const double half = std::max({0.5, 0.55 * size.y(), 0.55 * size.x() / r.aspect()});
  CameraSpec spec;
  const Camera cam = TopCamera(box.center(), half, r.aspect(), spec);
  Scene scene;
  scene.terrain = ground.terrain;
  return r.Draw(scene, cam, lines);
}

RenderResult RenderEpisodes(const std::vector<RenderSubject>& subjects,
                            const RenderRequest& request) {
  if (subjects.empty()) throw std::invalid_argument("RenderEpisodes: no episode to render");
  RenderResult result;
  core::CreateDirectories(request.out_dir);

  // replay: the same job and seed give the same episode as the stored run
  auto t0 = Clock::now();
  std::vector<RecordedEpisode> recorded;
  for (const RenderSubject& s : subjects)
    recorded.push_back(RecordEpisode(s, request.fps, request.stills_s, request.contacts));
  result.simulate_s = Seconds(t0);
  std::vector<const RecordedEpisode*> episodes;
  for (const auto& r : recorded) episodes.push_back(&r);

  t0 = Clock::now();
  // stills: a snapped camera per still, every subject at the same time
  for (size_t i = 0; i < request.stills_s.size(); ++i) {
    std::vector<Image> images;
    for (const RecordedEpisode& e : recorded) {
      Rasterizer r(request.raster);
      CameraRig rig(request.camera, r.aspect());
      Scene scene = e.ground;
      const FrameScene& f = e.stills[i];
      scene.primitives = f.primitives;
      images.push_back(r.Draw(scene, rig.Update(f.X_WR, f.t_s), TrailLines(e, f, request.trail)));
    }
    const auto file =
        request.out_dir / (request.stem + "_t" + TimeTag(request.stills_s[i]) + ".png");
    WritePng(file, Compose(std::move(images)));
    result.written.push_back(file);
  }

  // videos: every frame to every writer
  if (request.mp4 || request.gif) {
    const int width = request.raster.width * static_cast<int>(subjects.size());
    const int height = request.raster.height;
    std::vector<std::unique_ptr<VideoWriter>> writers;
    std::vector<std::filesystem::path> files;
    // encoded under temporary names and renamed once whole: a failed encode keeps old videos
    if (request.mp4) {
      files.push_back(request.out_dir / (request.stem + ".mp4"));
      writers.push_back(std::make_unique<VideoWriter>(core::TemporaryBeside(files.back()), width,
                                                      height, request.fps, VideoFormat::kMp4));
    }
    if (request.gif) {
      files.push_back(request.out_dir / (request.stem + ".gif"));
      writers.push_back(std::make_unique<VideoWriter>(core::TemporaryBeside(files.back()), width,
                                                      height, request.fps, VideoFormat::kGif));
    }
    DrawRecorded(episodes, request.raster, request.camera, request.trail, request.fps,
                 [&](const Image& frame) {
                   for (auto& w : writers) w->Write(frame);
                   ++result.frames;
                 });
    for (auto& w : writers) w->Close();
    for (const auto& f : files) {
      core::CommitTemporary(core::TemporaryBeside(f), f);
      result.written.push_back(f);
    }
  }

  if (request.paths) {
    std::vector<const metrics::Trajectory*> trajs;
    for (const RecordedEpisode& e : recorded) trajs.push_back(&e.outcome.trajectory);
    RasterOptions top = request.raster;
    const auto file = request.out_dir / (request.stem + "_paths.png");
    WritePng(file, DrawBasePaths(trajs, subjects.front().spec.metrics.steady_start_s, top,
                                 recorded.front().ground));
    result.written.push_back(file);
  }
  result.draw_s = Seconds(t0);
  for (auto& e : recorded) result.outcomes.push_back(std::move(e.outcome));
  return result;
}

void RenderBenchmark(const std::filesystem::path& robots_dir, const std::filesystem::path& tmp_dir,
                     std::ostream& out, int frames) {
  const double fps = 30;
  RenderSubject subject;
  subject.spec.sim.terrain.kind = sim::TerrainKind::kUneven;
  subject.spec.duration_s = frames / fps;
  subject.spec.policy.backend = "pd_hold";
  subject.seed = 1;
  subject.model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(robots_dir, "solo9"));
  subject.policy = episode::MakePolicy(subject.spec.policy, *subject.model);

  auto t0 = Clock::now();
  const RecordedEpisode rec = RecordEpisode(subject, fps, {});
  const double simulate_s = Seconds(t0);
  size_t triangles = rec.ground.terrain ? rec.ground.terrain->indices.size() / 3 : 0;
  RasterOptions raster;
  CameraSpec camera;
  std::string context;
  {
    Rasterizer probe(raster);
    context = probe.context_description();
  }

  // drawing alone (frames discarded), then drawing and encoding
  int drawn = 0;
  t0 = Clock::now();
  DrawRecorded({&rec}, raster, camera, true, fps, [&](const Image&) { ++drawn; });
  const double draw_s = Seconds(t0);
  std::filesystem::create_directories(tmp_dir);
  const auto file = tmp_dir / "render_benchmark.mp4";
  t0 = Clock::now();
  {
    VideoWriter writer(file, raster.width, raster.height, fps, VideoFormat::kMp4);
    DrawRecorded({&rec}, raster, camera, true, fps, [&](const Image& f) { writer.Write(f); });
    writer.Close();
  }
  const double encode_s = Seconds(t0);
  const auto bytes = std::filesystem::file_size(file);
  std::filesystem::remove(file);

  char line[512];
  std::snprintf(line, sizeof(line),
                "render benchmark: solo9 on uneven ground, %dx%d, %d frames, terrain %zu "
                "triangles (%s)\n"
                "  replay (simulate %.1f s):      %.2f s\n"
                "  draw alone:                   %.2f s  %.0f frames/s\n"
                "  draw + MP4 (libx264):         %.2f s  %.0f frames/s  (%.0f kB)\n",
                raster.width, raster.height, drawn, triangles, context.c_str(),
                subject.spec.duration_s, simulate_s, draw_s, drawn / draw_s, encode_s,
                drawn / encode_s, bytes / 1e3);
  out << line;
}

}  // namespace solobench::render

// Cameras: where the eye is and how it projects, as view and projection matrices (OpenGL
// conventions: right-handed eye frame looking down −z, clip space [−1, 1]³).
//
// Three kinds: follow (behind and above the base along its heading, smoothed with a time
// constant so that the gait's sway does not shake the picture), fixed (an eye and a target in
// the world) and top (orthographic, straight down, centred on the base). Pixel coordinates put
// (0, 0) at the top-left corner of the top row, x right, y down, pixel centres at +0.5, matching
// the top-down rows of render::Image.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace solobench::render {

enum class CameraMode { kFollow, kFixed, kTop };

// The allowed strings, in enum order: "follow", "fixed", "top".
const std::vector<std::string>& CameraModeNames();
// Throws std::invalid_argument naming the bad value and listing the allowed ones.
CameraMode ParseCameraMode(const std::string& name);

struct CameraSpec {
  CameraMode mode = CameraMode::kFollow;
  double fov_y_deg = 45.0;  // vertical field of view (follow, fixed)
  double near_m = 0.02;     // clip planes
  double far_m = 60.0;
  // follow: the eye sits distance behind and height above the base along its heading and looks
  // at the base lifted by target_height; both are low-pass filtered (first order, tau)
  double follow_distance_m = 1.0;
  double follow_height_m = 0.45;
  double follow_target_height_m = 0.05;
  double follow_side_m = 0.35;  // to the robot's left, so the legs on one side do not hide
  double follow_time_constant_s = 0.4;
  // fixed
  Eigen::Vector3d fixed_eye_W{1.5, -1.5, 0.9};
  Eigen::Vector3d fixed_target_W{0.0, 0.0, 0.15};
  // top: orthographic, half_height_m of world shown from the centre to the top edge
  double top_half_height_m = 1.5;
  double top_eye_height_m = 10.0;
};

// One camera for one frame.
struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // X_CW as a 4×4 (C: eye frame)
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // eye to clip space
  Eigen::Vector3d eye_W = Eigen::Vector3d::Zero();           // eye position (lighting, fog)
};

// Right-handed look-at: the eye at eye_W, −z towards target_W, y as close to up_W as it goes.
// Throws std::invalid_argument when eye and target coincide or up is parallel to the view.
Eigen::Matrix4d LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                       const Eigen::Vector3d& up_W);
// gluPerspective: fov_y in radians, aspect = width / height.
Eigen::Matrix4d Perspective(double fov_y_rad, double aspect, double near_m, double far_m);
// glOrtho.
Eigen::Matrix4d Orthographic(double left, double right, double bottom, double top, double near_m,
                             double far_m);

// A camera looking from eye to target with the spec's perspective.
Camera FixedCamera(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W, double aspect,
                   const CameraSpec& spec);
// Straight down on centre_W (x right, y up in the picture), half_height_m of world above the
// centre, orthographic.
Camera TopCamera(const Eigen::Vector2d& center_W, double half_height_m, double aspect,
                 const CameraSpec& spec);

// The pixel (x right, y down from the top-left corner) where p_W lands; nullopt when it is
// behind the eye or outside the near/far range. Points outside the picture give coordinates
// outside [0, width) × [0, height).
std::optional<Eigen::Vector2d> ProjectToPixel(const Camera& camera, const Eigen::Vector3d& p_W,
                                              int width, int height);

// The camera of a sequence of frames: keeps the follow camera's filter state.
class CameraRig {
 public:
  CameraRig(const CameraSpec& spec, double aspect);

  // The camera at time t_s for the base at X_WR (its heading is the yaw of R's x axis). The
  // first call snaps to the target; later calls filter with exp(−Δt / tau).
  Camera Update(const Eigen::Isometry3d& X_WR, double t_s);

 private:
  CameraSpec spec_;
  double aspect_;
  bool started_ = false;
  double last_t_s_ = 0;
  Eigen::Vector3d eye_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_W_ = Eigen::Vector3d::Zero();
};

}  // namespace solobench::render

#include "render/camera.h"

#include <cmath>
#include <stdexcept>

namespace solobench::render {

const std::vector<std::string>& CameraModeNames() {
  static const std::vector<std::string> names = {"follow", "fixed", "top"};
  return names;
}

CameraMode ParseCameraMode(const std::string& name) {
  const auto& names = CameraModeNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<CameraMode>(i);
  std::string allowed;
  for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown camera \"" + name + "\" (allowed: " + allowed + ")");
}

Eigen::Matrix4d LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                       const Eigen::Vector3d& up_W) {
  const Eigen::Vector3d forward = target_W - eye_W;
  if (forward.norm() < 1e-12) throw std::invalid_argument("LookAt: eye and target coincide");
  const Eigen::Vector3d f = forward.normalized();
  const Eigen::Vector3d side = f.cross(up_W);
  if (side.norm() < 1e-9 * up_W.norm() || up_W.norm() < 1e-12)
    throw std::invalid_argument("LookAt: up is parallel to the view direction");
  const Eigen::Vector3d s = side.normalized();
  const Eigen::Vector3d u = s.cross(f);
  // rows of R_CW are the eye axes in the world: x = s, y = u, z = −f
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye_W);
  m(1, 3) = -u.dot(eye_W);
  m(2, 3) = f.dot(eye_W);
  return m;
}

Eigen::Matrix4d Perspective(double fov_y_rad, double aspect, double near_m, double far_m) {
  const double f = 1.0 / std::tan(fov_y_rad / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2 * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1;
  return m;
}

Eigen::Matrix4d Orthographic(double left, double right, double bottom, double top, double near_m,
                             double far_m) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2 / (right - left);
  m(1, 1) = 2 / (top - bottom);
  m(2, 2) = -2 / (far_m - near_m);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

Camera FixedCamera(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W, double aspect,
                   const CameraSpec& spec) {
  Camera c;
  c.eye_W = eye_W;
  c.view = LookAt(eye_W, target_W, Eigen::Vector3d::UnitZ());
  c.projection = Perspective(spec.fov_y_deg * M_PI / 180, aspect, spec.near_m, spec.far_m);
  return c;
}

Camera TopCamera(const Eigen::Vector2d& center_W, double half_height_m, double aspect,
                 const CameraSpec& spec) {
  Camera c;
  c.eye_W = Eigen::Vector3d(center_W.x(), center_W.y(), spec.top_eye_height_m);
  c.view =
      LookAt(c.eye_W, Eigen::Vector3d(center_W.x(), center_W.y(), 0), Eigen::Vector3d::UnitY());
  const double hw = half_height_m * aspect;
  c.projection =
      Orthographic(-hw, hw, -half_height_m, half_height_m, 0.1, spec.top_eye_height_m + 10);
  return c;
}

std::optional<Eigen::Vector2d> ProjectToPixel(const Camera& camera, const Eigen::Vector3d& p_W,
                                              int width, int height) {
  const Eigen::Vector4d clip = camera.projection * camera.view * p_W.homogeneous();
  if (clip.w() <= 0) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  if (ndc.z() < -1 || ndc.z() > 1) return std::nullopt;
  // ndc y up; image rows go down from the top
  return Eigen::Vector2d((ndc.x() + 1) / 2 * width, (1 - ndc.y()) / 2 * height);
}

CameraRig::CameraRig(const CameraSpec& spec, double aspect) : spec_(spec), aspect_(aspect) {}

Camera CameraRig::Update(const Eigen::Isometry3d& X_WR, double t_s) {
  const Eigen::Vector3d p_WR = X_WR.translation();
  switch (spec_.mode) {
    case CameraMode::kFixed:
      return FixedCamera(spec_.fixed_eye_W, spec_.fixed_target_W, aspect_, spec_);
    case CameraMode::kTop:
      return TopCamera(p_WR.head<2>(), spec_.top_half_height_m, aspect_, spec_);
    case CameraMode::kFollow:
      break;
  }
  // heading from R's x axis projected on the ground (a pitched base keeps its heading)
  Eigen::Vector3d x_W = X_WR.linear().col(0);
  x_W.z() = 0;
  const Eigen::Vector3d heading = x_W.norm() > 1e-6 ? x_W.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(heading);
  const Eigen::Vector3d eye_goal = p_WR - spec_.follow_distance_m * heading +
                                   spec_.follow_side_m * left +
                                   Eigen::Vector3d(0, 0, spec_.follow_height_m);
  const Eigen::Vector3d target_goal = p_WR + Eigen::Vector3d(0, 0, spec_.follow_target_height_m);
  if (!started_ || spec_.follow_time_constant_s <= 0) {
    eye_W_ = eye_goal;
    target_W_ = target_goal;
  } else {
    // first-order filter, exact for any frame spacing; the target lags too so that the view
    // turns smoothly instead of snapping to the base
    const double a = 1 - std::exp(-std::max(0.0, t_s - last_t_s_) / spec_.follow_time_constant_s);
    eye_W_ += a * (eye_goal - eye_W_);
    target_W_ += a * (target_goal - target_W_);
  }
  started_ = true;
  last_t_s_ = t_s;
  return FixedCamera(eye_W_, target_W_, aspect_, spec_);
}

}  // namespace solobench::render

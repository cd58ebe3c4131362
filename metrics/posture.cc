#include "metrics/posture.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "metrics/statistics.h"
#include "metrics/window.h"

namespace solobench::metrics {

RollPitch BaseRollPitch(const Eigen::Quaterniond& q_WR) {
  const Eigen::Matrix3d R = q_WR.normalized().toRotationMatrix();
  // R(2, ·) = (−sin p, cos p sin r, cos p cos r) for R = Rz(y) Ry(p) Rx(r)
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0))};
}

PostureMetrics ComputePosture(const Trajectory& trajectory, double steady_start_s) {
  const auto window = SteadyWindow(trajectory, steady_start_s);
  PostureMetrics m;
  if (!IsUsable(window)) return m;
  std::vector<double> roll_sq, pitch_sq;
  for (const TrajectorySample& s : window) {
    const RollPitch rp = BaseRollPitch(s.q_WR);
    roll_sq.push_back(rp.roll_rad * rp.roll_rad);
    pitch_sq.push_back(rp.pitch_rad * rp.pitch_rad);
  }
  m.roll_rms_rad = std::sqrt(Mean(roll_sq));
  m.pitch_rms_rad = std::sqrt(Mean(pitch_sq));
  return m;
}

}  // namespace solobench::metrics

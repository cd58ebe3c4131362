#include "harness/policy/observation_builder.h"

#include <algorithm>
#include <stdexcept>

namespace solobench::policy {

const std::vector<std::string>& ObsTermNames() {
  static const std::vector<std::string> names = {
      "base_lin_vel", "base_ang_vel", "projected_gravity", "base_quat",        "commands",
      "dof_pos",      "dof_vel",      "actions",           "previous_targets", "previous_positions",
      "constant"};
  return names;
}

const std::vector<std::string>& CommandComponentNames() {
  static const std::vector<std::string> names = {"vx", "vy", "yaw_rate"};
  return names;
}

const std::vector<std::string>& QuatOrderNames() {
  static const std::vector<std::string> names = {"xyzw", "wxyz"};
  return names;
}

const std::vector<std::string>& QuatSignNames() {
  static const std::vector<std::string> names = {"continuous", "w_nonnegative"};
  return names;
}

const std::string& ObsTermName(ObsTerm term) {
  return ObsTermNames().at(static_cast<size_t>(term));
}

int ObsTermWidth(const ObsTermSpec& spec, int num_dofs) {
  switch (spec.term) {
    case ObsTerm::kBaseLinVel:
    case ObsTerm::kBaseAngVel:
    case ObsTerm::kProjectedGravity:
      return 3;
    case ObsTerm::kBaseQuat:
      return 4;
    case ObsTerm::kCommands:
      return static_cast<int>(spec.components.size());
    case ObsTerm::kConstant:
      return static_cast<int>(spec.values.size());
    default:
      return num_dofs;
  }
}

std::vector<ObsSlice> ObservationLayout(const std::vector<ObsTermSpec>& terms, int num_dofs) {
  std::vector<ObsSlice> out;
  int at = 0;
  for (const auto& t : terms) {
    const int w = ObsTermWidth(t, num_dofs);
    out.push_back({ObsTermName(t.term), at, at + w});
    at += w;
  }
  return out;
}

int ObservationWidth(const std::vector<ObsTermSpec>& terms, int num_dofs) {
  int n = 0;
  for (const auto& t : terms) n += ObsTermWidth(t, num_dofs);
  return n;
}

ObservationBuilder::ObservationBuilder(std::vector<ObsTermSpec> terms, Eigen::VectorXd q_default,
                                       double clip_observations, std::vector<int> joint_map)
    : terms_(std::move(terms)),
      q_default_(std::move(q_default)),
      joint_map_(std::move(joint_map)),
      clip_(clip_observations) {
  if (!joint_map_.empty()) {
    std::vector<int> sorted = joint_map_;
    std::sort(sorted.begin(), sorted.end());
    bool permutation = static_cast<int>(sorted.size()) == num_dofs();
    for (size_t i = 0; permutation && i < sorted.size(); ++i)
      permutation = sorted[i] == static_cast<int>(i);
    if (!permutation)
      throw std::invalid_argument("observation: joint_map is not a permutation of " +
                                  std::to_string(num_dofs()) + " joints");
  }
  for (const auto& t : terms_) {
    const int w = ObsTermWidth(t, num_dofs());
    if (t.scale.size() == 1) {
      scales_.push_back(Eigen::VectorXd::Constant(w, t.scale[0]));
    } else if (static_cast<int>(t.scale.size()) == w) {
      scales_.push_back(Eigen::Map<const Eigen::VectorXd>(t.scale.data(), w));
    } else {
      throw std::invalid_argument("observation term " + ObsTermName(t.term) + ": expected 1 or " +
                                  std::to_string(w) + " scales, got " +
                                  std::to_string(t.scale.size()));
    }
    size_ += w;
  }
}

namespace {

void CheckSize(const char* what, Eigen::Index got, int n) {
  if (got != n)
    throw std::invalid_argument(std::string("observation: expected ") + std::to_string(n) + " " +
                                what + " values, got " + std::to_string(got));
}

}  // namespace

void ObservationBuilder::Build(const sim::RobotState& state, const ObsInputs& inputs,
                               double* obs) const {
  const int n = num_dofs();
  double* at = obs;
  for (size_t i = 0; i < terms_.size(); ++i) {
    const Eigen::VectorXd& scale = scales_[i];
    Eigen::Map<Eigen::VectorXd> out(at, scale.size());
    switch (terms_[i].term) {
      case ObsTerm::kBaseLinVel:
        out = state.v_WB_R;
        break;
      case ObsTerm::kBaseAngVel:
        out = state.w_WB_R;
        break;
      case ObsTerm::kProjectedGravity:
        out = state.gravity_R;
        break;
      case ObsTerm::kBaseQuat: {
        Eigen::Vector4d xyzw = state.ContinuousQuaternionXyzw();
        if (terms_[i].quat_sign == QuatSign::kWNonnegative && xyzw[3] < 0) xyzw = -xyzw;
        if (terms_[i].quat_order == QuatOrder::kWxyz) {
          out << xyzw[3], xyzw[0], xyzw[1], xyzw[2];
        } else {
          out = xyzw;
        }
        break;
      }
      case ObsTerm::kCommands:
        for (size_t c = 0; c < terms_[i].components.size(); ++c) {
          switch (terms_[i].components[c]) {
            case CommandComponent::kVx:
              out[c] = inputs.command.vx_m_s;
              break;
            case CommandComponent::kVy:
              out[c] = 0.0;  // solobench commands no lateral speed
              break;
            case CommandComponent::kYawRate:
              out[c] = inputs.command.yaw_rate_rad_s;
              break;
          }
        }
        break;
      case ObsTerm::kConstant:
        out = Eigen::Map<const Eigen::VectorXd>(terms_[i].values.data(), out.size());
        break;
      case ObsTerm::kDofPos:
        CheckSize("joint position", state.q.size(), n);
        if (joint_map_.empty()) {
          out = state.q - q_default_;
        } else {
          for (int j = 0; j < n; ++j) out[j] = state.q[joint_map_[j]] - q_default_[j];
        }
        break;
      case ObsTerm::kDofVel:
        CheckSize("joint velocity", state.dq.size(), n);
        if (joint_map_.empty()) {
          out = state.dq;
        } else {
          for (int j = 0; j < n; ++j) out[j] = state.dq[joint_map_[j]];
        }
        break;
      case ObsTerm::kActions:
        CheckSize("previous action", inputs.previous_action ? inputs.previous_action->size() : 0,
                  n);
        out = *inputs.previous_action;
        break;
      case ObsTerm::kPreviousTargets:
        CheckSize("previous target", inputs.previous_targets ? inputs.previous_targets->size() : 0,
                  n);
        out = *inputs.previous_targets;
        break;
      case ObsTerm::kPreviousPositions:
        CheckSize("previous position",
                  inputs.previous_positions ? inputs.previous_positions->size() : 0, n);
        out = *inputs.previous_positions;
        break;
    }
    out = out.cwiseProduct(scale).cwiseMax(-clip_).cwiseMin(clip_);
    at += scale.size();
  }
}

}  // namespace solobench::policy

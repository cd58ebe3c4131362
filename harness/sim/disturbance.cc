#include "harness/sim/disturbance.h"

#include <stdexcept>

namespace solobench::sim {

const std::vector<std::string>& PushKindNames() {
  static const std::vector<std::string> names = {"set_velocity", "add_velocity", "force"};
  return names;
}

PushKind ParsePushKind(const std::string& name) {
  const auto& names = PushKindNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<PushKind>(i);
  std::string allowed;
  for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown push kind \"" + name + "\" (allowed: " + allowed + ")");
}

Pusher::Pusher(const PushSpec& spec, core::Rng rng)
    : spec_(spec), rng_(rng), next_s_(spec.start_s) {}

void Pusher::BeforeControlStep(World& world, double control_dt_s) {
  const double t = world.time_s();
  // half a physics step of slack: times are sums of dt and must not miss a boundary
  if (t + 0.5 * world.options().physics_dt_s < next_s_) return;
  const double x = spec_.x.Sample(rng_);
  const double y = spec_.y.Sample(rng_);
  const double interval = spec_.interval_s.Sample(rng_);
  next_s_ += interval > 0 ? interval : control_dt_s;
  events_.push_back({t, x, y});
  switch (spec_.kind) {
    case PushKind::kSetVelocity: {
      Eigen::Vector3d v = world.v_WB_W();
      world.SetBaseLinearVelocity({x, y, v.z()});
      break;
    }
    case PushKind::kAddVelocity:
      world.SetBaseLinearVelocity(world.v_WB_W() + Eigen::Vector3d(x, y, 0));
      break;
    case PushKind::kForce:
      force_W_ = {x, y, 0};
      force_until_s_ = t + spec_.duration_s;
      break;
  }
}

void Pusher::BeforePhysicsStep(World& world) {
  if (world.time_s() + 0.5 * world.options().physics_dt_s < force_until_s_)
    world.ApplyBaseForce(force_W_);
}

}  // namespace solobench::sim

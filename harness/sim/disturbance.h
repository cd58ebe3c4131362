// Pushes with explicit semantics; systems disagree on what "a push" is, so a scenario names one:
//   set_velocity  legged_gym _push_robots: overwrite the base x/y linear velocity (world frame)
//                 with a uniform draw; z and angular velocity are kept.
//   add_velocity  Isaac Lab push_by_setting_velocity: add the draw to the base x/y velocity.
//   force         an external force (N, world x/y) on the base COM held for duration_s.
// Pushes fire at control-step boundaries from start_s on, every interval_s (drawn per push, so
// Isaac Lab's 10–15 s random intervals are expressible); interval_s ≤ 0 means every control
// step (the paper's "at each time step").
#pragma once

#include <string>
#include <vector>

#include "harness/sim/randomization.h"
#include "harness/sim/world.h"

namespace solobench::sim {

enum class PushKind { kSetVelocity, kAddVelocity, kForce };
const std::vector<std::string>& PushKindNames();  // "set_velocity", "add_velocity", "force"
PushKind ParsePushKind(const std::string& name);  // throws listing the allowed names

struct PushSpec {
  PushKind kind = PushKind::kSetVelocity;
  double start_s = 0;                                   // first push not before this time
  Distribution interval_s = Distribution::Constant(0);  // ≤ 0: every control step
  Distribution x = Distribution::Constant(0);  // m/s (velocity kinds) or N (force), world x
  Distribution y = Distribution::Constant(0);  // world y
  double duration_s = 0.1;                     // force only
};

// What one push did, for tests and records.
struct PushEvent {
  double t_s = 0;
  double x = 0, y = 0;  // the draw
};

// Fires one PushSpec over an episode. Owns its own RNG stream.
class Pusher {
 public:
  Pusher(const PushSpec& spec, core::Rng rng);
  // At each control-step boundary, before the physics steps of that control step.
  void BeforeControlStep(World& world, double control_dt_s);
  // Before each physics step (holds an active force).
  void BeforePhysicsStep(World& world);
  const std::vector<PushEvent>& events() const { return events_; }

 private:
  PushSpec spec_;
  core::Rng rng_;
  double next_s_;
  double force_until_s_ = -1;
  Eigen::Vector3d force_W_ = Eigen::Vector3d::Zero();
  std::vector<PushEvent> events_;
};

}  // namespace solobench::sim

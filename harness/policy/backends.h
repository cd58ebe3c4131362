// The policy backends, together: "pd_hold" (hold the default pose), "replay" (recorded targets,
// for tests), "onnx" (a user's rsl_rl / legged_gym export behind its manifest, onnx_policy.h)
// and "tg" (the project's trained gait policies, tg_policy.h). The registry they join is
// episode/policy.h's; RegisterBackends adds all four, once, and every command calls it before
// it makes a policy (a Plan does so itself).
#pragma once

#include <memory>

#include "harness/episode/policy.h"

namespace solobench::policy {

// Registers every backend above; safe to call again and from several threads.
void RegisterBackends();

// The stand-ins' factories (RegisterBackends registers them under their names).
std::unique_ptr<episode::Policy> MakePdHold(const episode::PolicySpec& spec,
                                            const sim::RobotModel& model);
std::unique_ptr<episode::Policy> MakeReplay(const episode::PolicySpec& spec,
                                            const sim::RobotModel& model);

// The gains a stand-in holds with: the spec's when given (> 0), else the robot's standing gains.
void Gains(const episode::PolicySpec& spec, const sim::RobotModel& model, double* kp, double* kd);

}  // namespace solobench::policy

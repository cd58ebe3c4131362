// End-of-episode rules, checked once per control step (legged_gym checks after each policy
// step). Divergence is a status, never a crash: a NaN or a blow-up ends the episode as
// `diverged`, with what broke.
#pragma once

#include <string>

#include "harness/core/status.h"
#include "harness/sim/observation.h"

namespace solobench::sim {

struct TerminationSpec {
  bool on_contact = true;            // ground contact of robot.json's termination links
  std::string contacts = "base";     // which of robot.json's termination-contact sets
  double contact_force_N = 1.0;      // legged_gym: contact force > 1 N on the base
  double min_base_height_m = 0.0;    // above the terrain under the base; 0 disables
  double max_roll_rad = 0.0;         // |roll| limit; 0 disables
  double max_pitch_rad = 0.0;        // |pitch| limit; 0 disables
  double max_base_speed_m_s = 50.0;  // past this the physics has blown up
  double max_joint_speed_rad_s = 500.0;
};

struct Termination {
  core::EpisodeStatus status = core::EpisodeStatus::kRunning;
  std::string reason;  // which rule fired, with the values ("base_link contact 3.2 N")
  bool done() const { return status != core::EpisodeStatus::kRunning; }
};

// Checks the rules in the order divergence, contact, height, orientation.
Termination CheckTermination(const TerminationSpec& spec, const World& world,
                             const RobotState& state);

}  // namespace solobench::sim

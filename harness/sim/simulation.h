// Simulation: one episode's physical world driven at the control rate.
//
// It ties the pieces together in legged_gym's order: generate the terrain and draw the
// randomization from the episode's RNG, build the World, reset the robot at the spawn point;
// then each control step holds the joint commands for `decimation` physics steps, fires the
// pushes, observes and checks termination. Policies, recording and metrics sit above this.
#pragma once

#include <memory>
#include <vector>

#include "harness/sim/disturbance.h"
#include "harness/sim/observation.h"
#include "harness/sim/randomization.h"
#include "harness/sim/termination.h"
#include "harness/sim/terrain.h"
#include "harness/sim/world.h"

namespace solobench::sim {

struct SimulationSpec {
  double physics_dt_s = 0.001;  // physics step (1 kHz)
  int decimation = 20;          // physics steps per control step (50 Hz policy)
  std::string variant = "default";
  TerrainSpec terrain;
  RandomizationSpec randomization;
  std::vector<PushSpec> pushes;
  TerminationSpec termination;
  double spawn_clearance_m = 0.005;  // feet start this far above the highest ground below them
  // The pose the robot spawns and first stands in, joint order, rad; empty: robot.json's
  // default pose. A policy whose manifest names its own default pose sets it.
  Eigen::VectorXd default_pose_rad;
  int solver_iterations = 10;
};

// RNG streams of an episode: each part draws from its own, so they never shift each other.
enum RngStream : uint64_t { kTerrainStream = 1, kRandomizationStream = 2, kPushStream = 100 };

class Simulation {
 public:
  Simulation(const RobotModel& model, const SimulationSpec& spec, uint64_t seed);

  const SimulationSpec& spec() const { return spec_; }
  const EpisodeParams& params() const { return params_; }
  const TerrainInfo& terrain_info() const { return terrain_info_; }
  World& world() { return *world_; }
  const World& world() const { return *world_; }
  const RobotState& state() const { return state_; }
  double control_dt_s() const { return spec_.physics_dt_s * spec_.decimation; }
  const std::vector<Pusher>& pushers() const { return pushers_; }

  // Holds `commands` (joint_order) for one control step; returns the termination verdict.
  Termination ControlStep(const std::vector<JointCommand>& commands);

  // PD commands that hold the robot's default pose with its standing gains.
  std::vector<JointCommand> HoldDefaultPose() const;
  // Joint j's angle in the default pose: the spec's default_pose_rad, else robot.json's, rad.
  double DefaultAngle(int j) const;

 private:
  const RobotModel& model_;
  SimulationSpec spec_;
  TerrainInfo terrain_info_;
  EpisodeParams params_;
  std::unique_ptr<World> world_;
  std::vector<Pusher> pushers_;
  RobotState state_;
};

}  // namespace solobench::sim

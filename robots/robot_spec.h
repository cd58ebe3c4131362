// RobotSpec: what a robot's robot.json says beyond its URDF.
//
// robot.json sits beside the URDF in robots/<name>/. It fixes the joint order used by
// observations and actions (legged_gym order), the actuator model, the default standing pose,
// the feet, the bodies whose ground contact ends an episode, and named variants (solo9 `fixed`
// and `free`). All quantities are SI; field names in the file carry units where not obvious.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace solobench::robots {

// One actuated (or deliberately passive) joint's drive model.
struct ActuatorSpec {
  double torque_constant_Nm_per_A = 0;  // motor Kt, N·m/A
  double gear_ratio = 1;                // joint turns once per gear_ratio motor turns
  double max_current_A = 0;             // driver current limit, A
  int motors = 1;                       // motors driving this joint together (solo9 waist: 2)
  double velocity_limit_rad_s = 0;      // |dq| above which the drive gives no torque, rad/s
  double armature_kg_m2 = 0;            // reflected rotor inertia at the joint, kg·m²
  double damping_Nm_s_per_rad = 0;      // viscous joint damping, N·m·s/rad
  double friction_Nm = 0;               // Coulomb joint friction, N·m

  // Peak joint torque: Kt · gear · current · motors, N·m.
  double TorqueLimit() const {
    return torque_constant_Nm_per_A * gear_ratio * max_current_A * motors;
  }
};

// How a variant treats one joint.
enum class JointMode {
  kActuated,  // PD drive within the actuator's torque and velocity limits
  kLocked,    // held at a fixed angle by the solver (welded)
  kPassive,   // no drive torque at all; only damping and friction act
};

struct JointOverride {
  JointMode mode = JointMode::kActuated;
  double locked_angle_rad = 0;  // used when mode == kLocked
};

// A named variant of the robot (solo9 "fixed", "free"); joints not listed keep kActuated.
struct VariantSpec {
  std::string name;
  std::string description;
  std::map<std::string, JointOverride> joints;
};

struct FootSpec {
  std::string link;     // URDF link whose origin is the foot centre
  double radius_m = 0;  // collision sphere radius
};

struct RobotSpec {
  std::string name;                               // "solo8", "solo9", "solo12"
  std::filesystem::path dir;                      // folder holding robot.json (absolute after load)
  std::filesystem::path urdf;                     // absolute path of the URDF
  std::string source;                             // which published numbers the URDF uses, and why
  std::vector<std::string> joint_order;           // actuated joints, observation/action order
  std::map<std::string, ActuatorSpec> actuators;  // per joint in joint_order
  std::map<std::string, double> default_pose_rad;  // standing joint angles, per joint
  double default_base_height_m = 0;                // root link height when standing in default pose
  double standing_kp_Nm_per_rad = 0;  // PD gains that hold the default pose (stand checks)
  double standing_kd_Nm_s_per_rad = 0;
  std::vector<FootSpec> feet;                          // in leg order FL, FR, HL, HR
  // Named sets of links whose ground contact ends an episode, the scenario choosing one
  // (termination.contacts): "base" always, "base_and_upper_legs" for legged_gym's solo8 setup.
  std::map<std::string, std::vector<std::string>> termination_contact_sets;
  std::vector<VariantSpec> variants;     // always includes "default" first
  std::vector<std::string> assumptions;  // every modelling assumption, in words

  // The variant named `name`; throws std::runtime_error listing the known variants.
  const VariantSpec& Variant(const std::string& name) const;
};

// Reads and validates robots/<name>/robot.json. Errors (unreadable file, bad JSON, unknown or
// missing keys, wrong types, out-of-range values, a joint name that is not in joint_order, a
// missing URDF) throw std::runtime_error whose message starts with the file path and names the
// JSON path of the offending element, e.g.
//   ".../robot.json: /actuators/FL_HFE/gear_ratio: expected number > 0, got -9".
// All errors of a file are reported in one message, one per line, in file order.
RobotSpec LoadRobotSpec(const std::filesystem::path& robot_json);

// robots/<name>/robot.json under `robots_dir`; throws listing the robots found when missing.
RobotSpec LoadRobotByName(const std::filesystem::path& robots_dir, const std::string& name);

// Names of the robots under `robots_dir` (folders with a robot.json), sorted.
std::vector<std::string> ListRobots(const std::filesystem::path& robots_dir);

// The robots folder compiled into this build, overridable with SOLOBENCH_ROBOTS_DIR.
std::filesystem::path DefaultRobotsDir();

}  // namespace solobench::robots

// The "tg" policy backend: a Policies-Modulating-Trajectory-Generators (Iscen et al. 2018)
// controller, the project's own trained policy type. docs/policies.md explains it in full.
//
// Contract: each control step, Act maps the observed state and the velocity command to joint
// position targets q* = q_default + TG + feedback, tracked by PD (the file's kp, kd; no
// feed-forward). The TG makes per-leg joint offsets from one phase oscillator (frequency_hz,
// each leg lagging FL by its GaitShape lag, in cycles): joint-space sinusoids, or
// (foot_space "cartesian") foot paths in each leg's hip frame H solved by inverse kinematics.
// A heading loop (the yaw-rate command integrated into a heading target) makes the turn signal
// w, rad/s; leg odometry (stance feet's velocities under the root) closes a forward-speed loop.
// The linear feedback u = M · clip((x − mean) / std, ±5) + b reads x = the actor observation
// (base quaternion xyzw, commands vx m/s and yaw rate rad/s, q − q_default rad, dq rad/s,
// previous targets − q_default rad: 30 / 33 / 42 values), then sin and cos of 2π·phase; its
// first n outputs, clipped ±1 and times feedback_scale_rad, add to the joint targets, the last
// four (clipped ±1, times ModulationScales) modulate frequency, stride, lift and turn. Frames:
// W world (z up), R root link, H hip frame of a leg; SI units, angles in rad, phases in cycles.
// It reads only what the actor observation and its own state hold, so it needs no state a real
// robot lacks.
//
// Parameter file (JSON): {"format": "solobench-tg-policy", "robot", "gait", "joint_order",
// "gait_shape", "tg": {...}, "modulation": {...}, "feedback": {"rows", "cols", "matrix"
// (row-major), and "bias" (rows values) where there is one}, "normalizer": {"mean", "std"},
// "pd": {"kp_Nm_per_rad", "kd_Nm_s_per_rad"}, "feedback_scale_rad", "provenance": {...}}.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/episode/policy.h"
#include "harness/policy/leg_kinematics.h"
#include "harness/sim/robot_model.h"

namespace solobench::policy {

enum class Gait { kTrot, kLeap, kCrawl };
const char* ToString(Gait gait);          // "trot", "leap", "crawl"
Gait ParseGait(const std::string& name);  // throws std::invalid_argument listing the names

// The fixed (not trained) shape of a gait: per-foot phase lag behind FL in cycles, in
// kFootOrder (FL, FR, HL, HR), as metrics::GaitPattern's phase_offset_cycle; duty factor (stance
// fraction of a cycle).
struct GaitShape {
  std::array<double, 4> phase_offset{};
  double duty_factor = 0.5;
  // Extra lag of the turn's inner front and inner hind leg, cycles per rad/s of |yaw-rate
  // command| (the legs on the side the robot turns towards; none when going straight). A leg
  // without HAA turns by the stride split, which leaves the inner legs sweeping a short arc
  // while the outer legs drag the body round, and their touchdowns drift off the gait's grid:
  // solo8's crawl at −0.4 rad/s put FR's (inner front) touchdowns at 0.35 cycles after FL's
  // and HR's (inner hind) at 0.63, against 0.25 and 0.75 in its shape (40 held-out episodes).
  // A negative value moves the leg earlier. Zero for both in files and configs without it.
  std::array<double, 2> turn_phase_shift{};
  // Leg k's (kFootOrder; `left`: on the robot's left side) lag behind FL at the yaw-rate
  // command yaw_rate_rad_s, cycles: phase_offset[k], plus the shift when the leg is inside the
  // turn. It may leave [0, 1).
  double LagOf(int k, bool left, double yaw_rate_rad_s) const;
};
// trot: FL+HR at 0, FR+HL at 0.5; leap: front pair 0, hind pair 0.5; both with duty 0.6 (a
// little overlap of the pairs' stances: with exactly 0.5 the body rolls about the support
// diagonal and the swing feet strike early, which blurs the contact pattern); crawl: four-beat
// walk FL 0, HR 0.25, FR 0.5, HL 0.75 (lateral sequence) with duty 0.75. A lateral sequence
// swings each side's two feet one after the other, and a robot without HAA cannot shift its body
// over the support triangle, so it rolls onto the swing side: the solo8 and solo9 crawls set
// their config's gait_shape to FL 0, FR 0.25, HL 0.5, HR 0.75 instead, whose swings alternate
// sides (solo8 open loop at 3 Hz, duty 0.85, straight under Table I: walk recognised in 42 %
// against 7 % of 40 episodes, roll SD 0.037 against 0.061 rad over 10).
GaitShape GaitShapeFor(Gait gait);
// The feet (kFootOrder indices) a gait puts down together: trot FL+HR and FR+HL, leap FL+FR
// and HL+HR, crawl none (a four-beat walk has no pairs). The reward's pair term uses them.
std::vector<std::array<int, 2>> InPhasePairs(Gait gait);
// The "gait_shape" object of policy files and training configs:
// {"phase_offset_cycle": [FL, FR, HL, HR], "duty_factor": d, and, when either is non-zero,
// "turn_phase_shift_cycle_per_radps": [inner front, inner hind]}.
nlohmann::ordered_json GaitShapeToJson(const GaitShape& shape);
// Reads the object at `ptr` of `file` (by the visitor in train_fields.h); throws
// std::invalid_argument with a line "FILE: POINTER: expected ..., got ..." for each problem:
// other keys, not four lags, a lag outside [0, 1) cycles, FL's lag not 0, a duty factor outside
// [0.05, 0.95], or a turn phase shift that is not two values within ±0.5 cycles per rad/s.
GaitShape GaitShapeFromJson(const nlohmann::ordered_json& j, const std::string& file = "gait shape",
                            const std::string& ptr = "");

enum class FootSpace { kJoint, kCartesian };
const char* ToString(FootSpace space);              // "joint", "cartesian"
FootSpace ParseFootSpace(const std::string& name);  // throws std::invalid_argument

struct TgParams {
  FootSpace foot_space = FootSpace::kJoint;
  double frequency_hz = 2.5;
  double stride_rad = 0.05;      // HFE half-sweep at zero command
  double stride_per_mps = 0.25;  // extra half-sweep per m/s of commanded forward speed
  double lift_rad = 0.4;         // knee bend at mid-swing
  double turn_per_radps = 0.2;   // stride difference right − left per rad/s of yaw command / 2
  double waist_rad = 0;          // waist oscillation amplitude (solo9)
  double crouch_rad = 0;         // constant knee bend (crawl: lowered base)
  double heading_gain = 0;       // turn signal, rad/s per rad of heading error
  double speed_kp = 0;           // stride, rad per m/s of estimated forward-speed error
  double speed_ki = 0;           // stride integral, rad per m of accumulated speed error
  double odometry_scale = 1;     // leg-odometry speed → base speed
  double waist_twist_per_radps = 0;  // static waist twist, rad per rad/s of turn signal
  // Joint foot space: extra stride on every leg, rad per rad/s of |yaw-rate command|. A turn
  // splits the stride between the sides and the sliding feet lose speed; a linear feedback term
  // cannot make it up, since the loss is the same either way round.
  double stride_per_turn_radps = 0;
  // Joint foot space: share (0–1) of a stance foot's rise along its HFE arc that the knee and hip
  // take out (inverse kinematics on the leg), so the foot stays at the height it has at
  // mid-stance. A constant knee makes the foot swing about the hip, higher at the ends of a
  // sweep: on solo8's default crawl at 0.6 m/s by 7 mm, and by 17 mm on the outer legs of a
  // −0.4 rad/s turn. The body then rests on the legs nearest mid-stance and the others leave the
  // ground early and land late, which blurs a crawl's four beats. 0: the plain arc.
  double stance_hold = 0;
  // Cartesian foot space only (the joint-space stride, lift and crouch are unused there, and so
  // is turn_per_radps on legs with HAA; speed_kp is then m/s per m/s and speed_ki m/s per m).
  double step_m = 0;      // stance displacement added at any command, m
  double step_gain = 1;   // times the kinematic stance displacement
  double lift_m = 0.05;   // swing height, m
  double turn_gain = 1;   // times the turn signal's part of the displacement
  double crouch_m = 0;    // every foot this much closer to its hip, m
  double level_gain = 0;  // share of a hip's tilt-induced rise its stance foot follows
};

// How far the base's roll and pitch have raised each foot's default position (FL, FR, HL, HR)
// above where an upright base would hold it, m (the levelling loop's input).
struct HipTilt {
  std::array<double, 4> rise_m{};
};
inline constexpr double kMaxSpeedIntegralMps = 0.3;  // the cartesian speed loop's integral
// Cartesian paths grow from the default pose over this long at an episode's start, so the
// robot does not jump from standing into a full stride.
inline constexpr double kStartRampS = 0.5;
inline constexpr double kMaxHeadingErrorRad = 0.5;
inline constexpr double kMaxSpeedIntegralRad = 0.25;
inline constexpr double kSpeedFilterS = 0.25;

struct ModulationScales {
  double frequency_hz = 0.5;
  double stride_rad = 0.1;
  double lift_rad = 0.1;
  double turn_rad = 0.1;
  // Cartesian foot space: stance displacement, swing height, and the left/right displacement
  // difference, m.
  double step_m = 0.02;
  double lift_m = 0.02;
  double turn_m = 0.02;
};
inline constexpr int kNumModulations = 4;
inline constexpr int kPhaseFeatures = 2;

// Everything a tg policy file holds.
struct TgPolicyParams {
  std::string robot;
  Gait gait = Gait::kTrot;
  std::vector<std::string> joint_order;
  GaitShape shape;
  TgParams tg;
  ModulationScales modulation;
  double feedback_scale_rad = 0.3;
  Eigen::MatrixXd feedback;       // (n + kNumModulations) × (obs_dim + kPhaseFeatures)
  Eigen::VectorXd feedback_bias;  // num_outputs() entries added to u, or none (empty)
  Eigen::VectorXd obs_mean, obs_std;
  double kp_Nm_per_rad = 20, kd_Nm_s_per_rad = 0.5;
  nlohmann::ordered_json provenance = nlohmann::ordered_json::object();

  int num_outputs() const { return static_cast<int>(feedback.rows()); }
  int num_inputs() const { return static_cast<int>(feedback.cols()); }
};

// Actor observation size: 4 + 2 + 3·n.
inline int ActorObsDim(int num_joints) { return 6 + 3 * num_joints; }

// Default parameters for a robot and gait: zero feedback, unit normalizer, hand-set TG.
TgPolicyParams DefaultTgParams(const sim::RobotModel& model, Gait gait,
                               FootSpace space = FootSpace::kJoint);

nlohmann::ordered_json TgParamsToJson(const TgPolicyParams& p);
// Sets the TG parameter that policy files call tg.<name> (a number; not foot_space); throws
// std::invalid_argument listing the names for any other.
void SetTgParam(TgParams* tg, const std::string& name, double value);
// The names SetTgParam takes, in the order policy files write them.
const std::vector<std::string>& TgParamNames();
// Throws std::runtime_error naming the field on a malformed file.
TgPolicyParams TgParamsFromJson(const nlohmann::ordered_json& j);
void SaveTgPolicy(const TgPolicyParams& p, const std::filesystem::path& file);
TgPolicyParams LoadTgPolicy(const std::filesystem::path& file);

// Per-episode state: the TG phase, the previous joint targets, and the last step's swing flags.
struct TgState : episode::PolicyState {
  double phase = 0;
  double last_t_s = 0;
  double elapsed_s = 0;  // since the episode's first step
  bool started = false;
  Eigen::VectorXd prev_target;             // joint order
  std::array<bool, 4> swing{};             // per foot (FL, FR, HL, HR): in TG swing
  std::array<double, 4> swing_progress{};  // s ∈ [0, 1) within swing; 0 in stance
  Eigen::VectorXd last_input;              // the raw (unnormalized) policy input of the last step
  double heading_target_rad = 0;           // integrated yaw-rate command
  double speed_estimate_m_s = 0;           // low-passed leg odometry
  double speed_integral_rad = 0;           // speed-loop integral (rad; cartesian: m/s)
};

// The feedback's raw outputs u = M · clip((x − mean) / std, ±5) + b for one raw input x (the
// actor observation, then sin and cos of 2π·phase): n joint entries, then the Δf, ΔA, Δlift and
// Δturn modulations, before Act clips each to ±1 and scales it. Throws std::invalid_argument
// when x has not num_inputs() values.
Eigen::VectorXd FeedbackOutputs(const TgPolicyParams& p, const Eigen::VectorXd& input);

// Heading of the base x axis projected on the world xy plane, rad in (−π, π].
double HeadingOf(const Eigen::Quaterniond& q_WR);

class TgPolicy : public episode::Policy {
 public:
  // Throws std::invalid_argument when the parameters do not fit the robot.
  TgPolicy(TgPolicyParams params, const sim::RobotModel& model);
  std::string name() const override { return "tg"; }
  std::unique_ptr<episode::PolicyState> NewEpisode() const override;
  void Act(episode::PolicyState& state, const sim::RobotState& observed,
           const episode::CommandSample& command,
           std::vector<sim::JointCommand>* out) const override;
  const TgPolicyParams& params() const { return p_; }

  // The TG alone (no feedback) at global phase φ: joint offsets in joint order. speed_extra
  // is the speed loop's output: rad added to the stride (joint foot space) or m/s added to the
  // commanded speed (cartesian); turn_signal_rad_s replaces the yaw command in the turn terms
  // (the heading loop's w); NaN: the yaw command itself. amplitude ∈ [0, 1] scales the cartesian
  // paths (Act ramps it up over kStartRampS from the default pose; joint space ignores it);
  // tilt feeds the cartesian levelling (none: an upright base).
  Eigen::VectorXd TgOffsets(double phase, const episode::CommandSample& command,
                            const Eigen::Vector4d& modulation, std::array<bool, 4>* swing,
                            std::array<double, 4>* progress, double speed_extra = 0,
                            double turn_signal_rad_s = std::numeric_limits<double>::quiet_NaN(),
                            double amplitude = 1, const HipTilt* tilt = nullptr) const;
  // Cartesian foot space: leg k's foot target in its hip frame at leg phase ph ∈ [0, 1) (stance
  // first) for stance displacement d (x, y in H, m) and swing height lift (m).
  Eigen::Vector3d FootTarget(int k, double ph, const Eigen::Vector2d& d, double lift_m) const;
  const LegChain& leg_chain(int k) const { return chains_[k]; }

  // Leg odometry: the base's forward speed (root frame x, m/s) from joint angles and rates,
  // averaged over the feet flagged in `stance`; NaN when none is.
  double OdometrySpeed(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                       const std::array<bool, 4>& stance) const;

 private:
  struct Leg {
    int haa = -1, hfe = -1, kfe = -1;
    double knee_sign = -1;  // sign of the default knee angle
    bool left = true;
  };
  TgPolicyParams p_;
  int n_ = 0;
  int waist_ = -1;
  std::array<Leg, 4> legs_;
  // Joint foot space: re-solves stance leg k's joints in *off (offsets from the default pose,
  // its HFE sweep hfe included) so its foot rises stance_hold of the way back to mid-stance
  // height, keeping the foot's fore-aft position.
  void HoldStanceHeight(int k, double hfe, Eigen::VectorXd* off) const;
  Eigen::VectorXd CartesianOffsets(double phase, const episode::CommandSample& command,
                                   const Eigen::Vector4d& mod, std::array<bool, 4>* swing,
                                   std::array<double, 4>* progress, double speed_extra, double w,
                                   double amplitude, const HipTilt* tilt) const;
  std::array<LegChain, 4> chains_;
  std::array<Eigen::Vector3d, 4> foot_default_H_;  // each foot at the default pose, in H
  std::array<Eigen::Vector3d, 4> foot_default_R_;  // the same in the root frame (waist at 0)
  Eigen::VectorXd default_q_;
};

// Registers backend "tg" (PolicySpec.file: the parameter file). Safe to call more than once.
void RegisterTgBackend();

}  // namespace solobench::policy

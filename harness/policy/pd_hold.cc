// The "pd_hold" backend: holds the default pose with the robot's standing gains (or the spec's).
#include "harness/policy/backends.h"

namespace solobench::policy {

namespace {

// Holds the default pose: the stand-in policy until trained policies exist, and the baseline
// every trained policy must beat.
class PdHold : public episode::Policy {
 public:
  PdHold(const episode::PolicySpec& spec, const sim::RobotModel& model) {
    double kp, kd;
    Gains(spec, model, &kp, &kd);
    for (const auto& j : model.joints) hold_.push_back({j.default_rad, 0.0, kp, kd, 0.0});
  }
  std::string name() const override { return "pd_hold"; }
  std::unique_ptr<episode::PolicyState> NewEpisode() const override {
    return std::make_unique<episode::PolicyState>();
  }
  void Act(episode::PolicyState&, const sim::RobotState&, const episode::CommandSample&,
           std::vector<sim::JointCommand>* out) const override {
    *out = hold_;
  }

 private:
  std::vector<sim::JointCommand> hold_;
};

}  // namespace

std::unique_ptr<episode::Policy> MakePdHold(const episode::PolicySpec& spec,
                                            const sim::RobotModel& model) {
  return std::make_unique<PdHold>(spec, model);
}

void Gains(const episode::PolicySpec& spec, const sim::RobotModel& model, double* kp, double* kd) {
  *kp = spec.kp_Nm_per_rad > 0 ? spec.kp_Nm_per_rad : model.spec.standing_kp_Nm_per_rad;
  *kd = spec.kd_Nm_s_per_rad > 0 ? spec.kd_Nm_s_per_rad : model.spec.standing_kd_Nm_s_per_rad;
}

}  // namespace solobench::policy

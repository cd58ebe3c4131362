#include "harness/episode/policy.h"

#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>

namespace solobench::episode {

namespace {

// Gains: the spec's when given, else the robot's standing gains.
void Gains(const PolicySpec& spec, const sim::RobotModel& model, double* kp, double* kd) {
  *kp = spec.kp_Nm_per_rad > 0 ? spec.kp_Nm_per_rad : model.spec.standing_kp_Nm_per_rad;
  *kd = spec.kd_Nm_s_per_rad > 0 ? spec.kd_Nm_s_per_rad : model.spec.standing_kd_Nm_s_per_rad;
}

// Holds the default pose: the stand-in policy until trained policies exist, and the baseline
// every trained policy must beat.
class PdHold : public Policy {
 public:
  PdHold(const PolicySpec& spec, const sim::RobotModel& model) {
    double kp, kd;
    Gains(spec, model, &kp, &kd);
    for (const auto& j : model.joints) hold_.push_back({j.default_rad, 0.0, kp, kd, 0.0});
  }
  std::string name() const override { return "pd_hold"; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    return std::make_unique<PolicyState>();
  }
  void Act(PolicyState&, const sim::RobotState&, const CommandSample&,
           std::vector<sim::JointCommand>* out) const override {
    *out = hold_;
  }

 private:
  std::vector<sim::JointCommand> hold_;
};

// Plays back joint position targets recorded at the control rate, holding the last row.
// File: JSON {"targets_rad": [[q0, q1, ...], ...]} with one column per joint in joint order;
// or the same array inline in params.targets_rad.
class Replay : public Policy {
 public:
  Replay(const PolicySpec& spec, const sim::RobotModel& model) {
    Gains(spec, model, &kp_, &kd_);
    nlohmann::ordered_json rows =
        spec.params.contains("targets_rad") ? spec.params["targets_rad"] : nlohmann::ordered_json();
    if (rows.is_null()) {
      std::ifstream in(spec.file);
      if (!in) throw std::runtime_error(spec.file + ": cannot read replay file");
      rows = nlohmann::ordered_json::parse(in).at("targets_rad");
    }
    if (!rows.is_array() || rows.empty())
      throw std::invalid_argument("replay: targets_rad must be a non-empty array of rows");
    for (size_t r = 0; r < rows.size(); ++r) {
      if (!rows[r].is_array() || rows[r].size() != static_cast<size_t>(model.num_dofs()))
        throw std::invalid_argument("replay: row " + std::to_string(r) + " must have " +
                                    std::to_string(model.num_dofs()) + " joint targets");
      targets_.push_back(rows[r].get<std::vector<double>>());
    }
  }
  std::string name() const override { return "replay"; }
  struct State : PolicyState {
    size_t row = 0;
  };
  std::unique_ptr<PolicyState> NewEpisode() const override { return std::make_unique<State>(); }
  void Act(PolicyState& state, const sim::RobotState&, const CommandSample&,
           std::vector<sim::JointCommand>* out) const override {
    auto& s = static_cast<State&>(state);
    const auto& q = targets_[std::min(s.row++, targets_.size() - 1)];
    out->resize(q.size());
    for (size_t j = 0; j < q.size(); ++j) (*out)[j] = {q[j], 0.0, kp_, kd_, 0.0};
  }

 private:
  std::vector<std::vector<double>> targets_;
  double kp_ = 0, kd_ = 0;
};

std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}

std::map<std::string, PolicyFactory>& Registry() {
  static std::map<std::string, PolicyFactory> r = {
      {"pd_hold",
       [](const PolicySpec& s, const sim::RobotModel& m) {
         return std::unique_ptr<Policy>(new PdHold(s, m));
       }},
      {"replay", [](const PolicySpec& s, const sim::RobotModel& m) {
         return std::unique_ptr<Policy>(new Replay(s, m));
       }}};
  return r;
}

}  // namespace

void RegisterPolicyBackend(const std::string& name, PolicyFactory factory) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  Registry()[name] = std::move(factory);
}

std::vector<std::string> PolicyBackendNames() {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  std::vector<std::string> names;
  for (const auto& [n, f] : Registry()) names.push_back(n);
  return names;
}

std::unique_ptr<Policy> MakePolicy(const PolicySpec& spec, const sim::RobotModel& model) {
  PolicyFactory factory;
  {
    std::lock_guard<std::mutex> lock(RegistryMutex());
    auto it = Registry().find(spec.backend);
    if (it != Registry().end()) factory = it->second;
  }
  if (!factory) {
    std::string allowed;
    for (const auto& n : PolicyBackendNames()) allowed += (allowed.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown policy backend \"" + spec.backend +
                                "\" (allowed: " + allowed + ")");
  }
  return factory(spec, model);
}

}  // namespace solobench::episode

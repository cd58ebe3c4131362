// The "replay" backend: plays recorded joint targets back, for tests.
#include <fstream>
#include <stdexcept>

#include "harness/core/json_reader.h"
#include "harness/policy/backends.h"

namespace solobench::policy {

namespace {

// Plays back joint position targets recorded at the control rate, holding the last row.
// File: JSON {"targets_rad": [[q0, q1, ...], ...]} with one column per joint in joint order;
// or the same array inline in params.targets_rad.
class Replay : public episode::Policy {
 public:
  Replay(const episode::PolicySpec& spec, const sim::RobotModel& model) {
    Gains(spec, model, &kp_, &kd_);
    nlohmann::ordered_json rows =
        spec.params.contains("targets_rad") ? spec.params["targets_rad"] : nlohmann::ordered_json();
    if (rows.is_null()) {
      const core::Json doc = core::ReadJsonFile(spec.file);
      if (doc.is_object() && doc.contains("targets_rad")) rows = doc["targets_rad"];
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
  struct State : episode::PolicyState {
    size_t row = 0;
  };
  std::unique_ptr<episode::PolicyState> NewEpisode() const override {
    return std::make_unique<State>();
  }
  void Act(episode::PolicyState& state, const sim::RobotState&, const episode::CommandSample&,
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

}  // namespace

std::unique_ptr<episode::Policy> MakeReplay(const episode::PolicySpec& spec,
                                            const sim::RobotModel& model) {
  return std::make_unique<Replay>(spec, model);
}

}  // namespace solobench::policy

// Augmented random search (Mania, Guy, Recht 2018), version V2-t: observation normalization
// and the top-b directions.
//
// Each iteration draws N directions δ_i ~ N(0, I), evaluates θ ± ν δ_i, keeps the b directions
// with the largest max(r+, r−), and steps
//   θ ← θ + α / (b σ_R) Σ_top (r+_i − r−_i) δ_i,
// σ_R the standard deviation of the 2b kept returns. Observations are normalized by the running
// mean and standard deviation of every state seen so far (V2); the statistics used during an
// iteration are those at its start. Everything here is deterministic: directions come from
// core::Rng seeded with DeriveSeed({seed, iteration, kDirectionStream}).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

namespace solobench::train {

struct ArsConfig {
  int num_directions = 8;   // N
  int top_directions = 4;   // b ≤ N
  double step_size = 0.02;  // α
  double noise_std = 0.03;  // ν
};
void ValidateArsConfig(const ArsConfig& c);  // throws std::invalid_argument

inline constexpr uint64_t kDirectionStream = 0x64697273;  // "dirs"

// Standard normal draws from core::Rng (Box–Muller on its documented uniforms).
std::vector<Eigen::VectorXd> SampleDirections(uint64_t seed, int64_t iteration, int count, int dim);

// One ARS step: `directions` and their returns (r_plus[i] for θ + νδ_i, r_minus[i] for θ − νδ_i).
// Returns the new θ; `reward_std` (optional) gets σ_R.
Eigen::VectorXd ArsStep(const Eigen::VectorXd& theta,
                        const std::vector<Eigen::VectorXd>& directions,
                        const std::vector<double>& r_plus, const std::vector<double>& r_minus,
                        const ArsConfig& config, double* reward_std = nullptr);

// Running sums of observations (V2 normalizer). Merging in a fixed order keeps it bit-identical
// whatever thread produced each part.
struct RunningStat {
  double count = 0;
  Eigen::VectorXd sum, sum_sq;

  explicit RunningStat(int dim = 0)
      : sum(Eigen::VectorXd::Zero(dim)), sum_sq(Eigen::VectorXd::Zero(dim)) {}
  void Push(const Eigen::VectorXd& x);
  void Merge(const RunningStat& other);
  Eigen::VectorXd Mean() const;  // zeros before any sample
  // Standard deviation, floored at `min_std`; ones before two samples.
  Eigen::VectorXd Std(double min_std) const;
  nlohmann::ordered_json ToJson() const;
  static RunningStat FromJson(const nlohmann::ordered_json& j);
};

// Plain ARS (no normalizer) on a function to maximise: for tests and toy problems.
// Evaluations within an iteration are independent; returns the final θ.
Eigen::VectorXd ArsMaximize(const std::function<double(const Eigen::VectorXd&)>& f,
                            Eigen::VectorXd theta, const ArsConfig& config, int iterations,
                            uint64_t seed);

}  // namespace solobench::train

#include "harness/train/ars.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "harness/core/rng.h"

namespace solobench::train {

void ValidateArsConfig(const ArsConfig& c) {
  if (c.num_directions < 1) throw std::invalid_argument("ars.num_directions must be >= 1");
  if (c.top_directions < 1 || c.top_directions > c.num_directions)
    throw std::invalid_argument("ars.top_directions must be in [1, num_directions]");
  if (!(c.step_size > 0)) throw std::invalid_argument("ars.step_size must be > 0");
  if (!(c.noise_std > 0)) throw std::invalid_argument("ars.noise_std must be > 0");
}

std::vector<Eigen::VectorXd> SampleDirections(uint64_t seed, int64_t iteration, int count,
                                              int dim) {
  core::Rng rng(core::DeriveSeed({seed, static_cast<uint64_t>(iteration), kDirectionStream}));
  std::vector<Eigen::VectorXd> out(count, Eigen::VectorXd(dim));
  for (auto& d : out) {
    for (int i = 0; i < dim; i += 2) {
      // Box–Muller: 1 − U keeps the logarithm's argument in (0, 1].
      const double u1 = 1.0 - rng.Uniform01(), u2 = rng.Uniform01();
      const double r = std::sqrt(-2.0 * std::log(u1));
      d[i] = r * std::cos(2 * std::numbers::pi * u2);
      if (i + 1 < dim) d[i + 1] = r * std::sin(2 * std::numbers::pi * u2);
    }
  }
  return out;
}

Eigen::VectorXd ArsStep(const Eigen::VectorXd& theta, const std::vector<Eigen::VectorXd>& dirs,
                        const std::vector<double>& r_plus, const std::vector<double>& r_minus,
                        const ArsConfig& c, double* reward_std) {
  const int n = static_cast<int>(dirs.size());
  if (static_cast<int>(r_plus.size()) != n || static_cast<int>(r_minus.size()) != n)
    throw std::invalid_argument("ArsStep: one r+ and one r- per direction");
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Stable sort so ties keep the direction order: the result never depends on anything else.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::max(r_plus[a], r_minus[a]) > std::max(r_plus[b], r_minus[b]);
  });
  const int b = std::min(c.top_directions, n);
  double mean = 0;
  for (int k = 0; k < b; ++k) mean += r_plus[order[k]] + r_minus[order[k]];
  mean /= 2.0 * b;
  double var = 0;
  for (int k = 0; k < b; ++k) {
    var += (r_plus[order[k]] - mean) * (r_plus[order[k]] - mean);
    var += (r_minus[order[k]] - mean) * (r_minus[order[k]] - mean);
  }
  double sd = std::sqrt(var / (2.0 * b));
  if (reward_std) *reward_std = sd;
  if (!(sd > 1e-12)) sd = 1.0;  // all returns equal: no information, a zero step anyway
  Eigen::VectorXd g = Eigen::VectorXd::Zero(theta.size());
  for (int k = 0; k < b; ++k) g += (r_plus[order[k]] - r_minus[order[k]]) * dirs[order[k]];
  return theta + (c.step_size / (b * sd)) * g;
}

void RunningStat::Push(const Eigen::VectorXd& x) {
  count += 1;
  sum += x;
  sum_sq += x.cwiseProduct(x);
}

void RunningStat::Merge(const RunningStat& o) {
  if (o.count == 0) return;
  if (sum.size() == 0) {
    *this = o;
    return;
  }
  count += o.count;
  sum += o.sum;
  sum_sq += o.sum_sq;
}

Eigen::VectorXd RunningStat::Mean() const {
  if (count <= 0) return Eigen::VectorXd::Zero(sum.size());
  return sum / count;
}

Eigen::VectorXd RunningStat::Std(double min_std) const {
  if (count < 2) return Eigen::VectorXd::Ones(sum.size());
  const Eigen::VectorXd mean = Mean();
  Eigen::VectorXd out(sum.size());
  for (int i = 0; i < sum.size(); ++i) {
    const double var = std::max(0.0, sum_sq[i] / count - mean[i] * mean[i]);
    out[i] = std::max(min_std, std::sqrt(var));
  }
  return out;
}

nlohmann::ordered_json RunningStat::ToJson() const {
  return {{"count", count},
          {"sum", std::vector<double>(sum.data(), sum.data() + sum.size())},
          {"sum_sq", std::vector<double>(sum_sq.data(), sum_sq.data() + sum_sq.size())}};
}

RunningStat RunningStat::FromJson(const nlohmann::ordered_json& j) {
  const auto s = j.at("sum").get<std::vector<double>>();
  const auto q = j.at("sum_sq").get<std::vector<double>>();
  if (s.size() != q.size()) throw std::runtime_error("normalizer: sum and sum_sq sizes differ");
  RunningStat r(static_cast<int>(s.size()));
  r.count = j.at("count").get<double>();
  for (size_t i = 0; i < s.size(); ++i) {
    r.sum[i] = s[i];
    r.sum_sq[i] = q[i];
  }
  return r;
}

Eigen::VectorXd ArsMaximize(const std::function<double(const Eigen::VectorXd&)>& f,
                            Eigen::VectorXd theta, const ArsConfig& c, int iterations,
                            uint64_t seed) {
  ValidateArsConfig(c);
  for (int it = 0; it < iterations; ++it) {
    const auto dirs = SampleDirections(seed, it, c.num_directions, static_cast<int>(theta.size()));
    std::vector<double> rp(dirs.size()), rm(dirs.size());
    for (size_t i = 0; i < dirs.size(); ++i) {
      rp[i] = f(theta + c.noise_std * dirs[i]);
      rm[i] = f(theta - c.noise_std * dirs[i]);
    }
    theta = ArsStep(theta, dirs, rp, rm, c);
  }
  return theta;
}

}  // namespace solobench::train

#include "harness/train/checkpoint.h"
#include "harness/core/json_reader.h"
#include "harness/core/output_file.h"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace solobench::train {

using Json = nlohmann::ordered_json;

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
double NumberOrNan(const Json& j) { return j.is_number() ? j.get<double>() : NAN; }

Json VecJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}
Eigen::VectorXd JsonVec(const Json& j) {
  const auto v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Json CurveRowJson(const CurveRow& r) {
  return Json::array({r.iteration, r.mean_reward, r.max_reward, r.reward_std,
                      NumberOrNull(r.eval_reward), NumberOrNull(r.eval_survival), r.rollouts,
                      r.wall_s, r.rollouts_per_s});
}
CurveRow CurveRowFromJson(const Json& j) {
  CurveRow r;
  r.iteration = j.at(0).get<int>();
  r.mean_reward = j.at(1).get<double>();
  r.max_reward = j.at(2).get<double>();
  r.reward_std = j.at(3).get<double>();
  r.eval_reward = NumberOrNan(j.at(4));
  r.eval_survival = NumberOrNan(j.at(5));
  r.rollouts = j.at(6).get<double>();
  r.wall_s = j.at(7).get<double>();
  r.rollouts_per_s = j.at(8).get<double>();
  return r;
}

void WriteCurve(const std::vector<CurveRow>& curve, const std::filesystem::path& file) {
  std::ostringstream o;
  o << std::setprecision(10);
  o << "iteration,mean_reward,max_reward,reward_std,eval_reward,eval_survival,rollouts,wall_s,"
       "rollouts_per_s\n";
  auto opt = [&](double v) {
    if (std::isfinite(v)) o << v;
  };
  for (const auto& r : curve) {
    o << r.iteration << "," << r.mean_reward << "," << r.max_reward << "," << r.reward_std << ",";
    opt(r.eval_reward);
    o << ",";
    opt(r.eval_survival);
    o << "," << r.rollouts << "," << r.wall_s << "," << r.rollouts_per_s << "\n";
  }
  core::WriteFileAtomically(file, o.str());
}

// The fields that decide the result (everything but run length, threads and checkpointing).
Json ResultKey(const TrainConfig& c) {
  Json j = TrainConfigToJson(c);
  j.erase("iterations");
  j.erase("threads");
  j.erase("checkpoint_every");
  // Checkpoints from before the cartesian foot space have no foot_space: joint.
  if (c.foot_space == "joint") j.erase("foot_space");
  return j;
}

Parent LoadParent(const TrainConfig& c, int dim, int in_dim, int bias_size) {
  const std::string& file = c.init_from;
  Json ck;
  try {
    ck = core::ReadJsonFile(file);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string("init_from: ") + e.what());
  }
  if (!ck.is_object() || ck.value("format", "") != "solobench-ars-checkpoint")
    throw std::invalid_argument("init_from: " + file + " is not a solobench training checkpoint");
  Parent p;
  try {
    // Both keys leave out a joint foot space (ResultKey), so a missing one reads as joint.
    const Json& theirs = ck.at("result_key");
    const Json mine = ResultKey(c);
    for (const char* field : {"robot", "gait", "variant", "foot_space"}) {
      const Json a = theirs.value(field, Json("joint")), b = mine.value(field, Json("joint"));
      if (a != b)
        throw std::invalid_argument("init_from: " + file + " was trained for " + field + " " +
                                    a.dump() + ", not " + b.dump());
    }
    const Json& best = ck.at("best");
    p.theta = JsonVec(best.at("theta"));
    p.iteration = best.at("iteration").get<int>();
    p.eval_reward = NumberOrNan(best.at("eval_reward"));
    const Eigen::VectorXd mean = JsonVec(best.at("mean")), sd = JsonVec(best.at("std"));
    if (bias_size > 0 && p.theta.size() == dim - bias_size) {
      p.theta.conservativeResize(dim);
      p.theta.tail(bias_size).setZero();
    }
    if (p.theta.size() != dim || mean.size() != in_dim || sd.size() != in_dim)
      throw std::invalid_argument("init_from: " + file + " holds " +
                                  std::to_string(p.theta.size()) + " parameters and " +
                                  std::to_string(mean.size()) + " inputs, expected " +
                                  std::to_string(dim) + " and " + std::to_string(in_dim));
    const double count = ck.at("normalizer").at("count").get<double>();
    p.stat = RunningStat(in_dim);
    p.stat.count = count;
    p.stat.sum = count * mean;
    p.stat.sum_sq = count * (sd.cwiseProduct(sd) + mean.cwiseProduct(mean));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("init_from: " + file + ": " + e.what());
  }
  return p;
}

}  // namespace solobench::train

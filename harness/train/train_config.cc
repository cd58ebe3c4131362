#include "harness/train/train_config.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/train/tg_policy.h"

namespace solobench::train {

using Json = nlohmann::ordered_json;

Json TrainConfigToJson(const TrainConfig& c) {
  Json j;
  j["robot"] = c.robot;
  j["gait"] = c.gait;
  j["variant"] = c.variant;
  j["foot_space"] = c.foot_space;
  j["seed"] = c.seed;
  j["iterations"] = c.iterations;
  j["threads"] = c.threads;
  j["ars"] = {{"method", "ARS V2-t (Mania et al. 2018): normalized observations, top-b"},
              {"num_directions", c.ars.num_directions},
              {"top_directions", c.ars.top_directions},
              {"step_size", c.ars.step_size},
              {"noise_std", c.ars.noise_std}};
  j["reward"] = RewardConfigToJson(c.reward);
  j["rollout_s"] = c.rollout_s;
  j["vx_min"] = c.vx_min;
  j["vx_max"] = c.vx_max;
  j["yaw_min"] = c.yaw_min;
  j["yaw_max"] = c.yaw_max;
  j["table_i"] = c.table_i;
  j["physics_dt_s"] = c.physics_dt_s;
  j["decimation"] = c.decimation;
  j["eval_every"] = c.eval_every;
  j["eval_episodes"] = c.eval_episodes;
  j["checkpoint_every"] = c.checkpoint_every;
  j["obs_min_std"] = c.obs_min_std;
  j["kp_Nm_per_rad"] = c.kp_Nm_per_rad;
  j["kd_Nm_s_per_rad"] = c.kd_Nm_s_per_rad;
  j["feedback_scale_rad"] = c.feedback_scale_rad;
  j["tg_scale"] = c.tg_scale;
  if (c.eval_s != 0) j["eval_s"] = c.eval_s;
  if (!c.tg_init.empty()) j["tg_init"] = c.tg_init;
  if (c.gait_shape) j["gait_shape"] = GaitShapeToJson(*c.gait_shape);
  if (!c.init_from.empty()) j["init_from"] = c.init_from;
  if (c.feedback_bias) j["feedback_bias"] = true;
  return j;
}

TrainConfig TrainConfigFromJson(const Json& j) {
  TrainConfig c;
  if (!j.is_object()) throw std::invalid_argument("train config must be a JSON object");
  // The keys are those TrainConfigToJson writes, the optional ones set, so the two cannot
  // drift apart.
  static const Json known = [] {
    TrainConfig all;
    all.eval_s = 1;
    all.tg_init = {{"frequency_hz", 0}};
    all.gait_shape = GaitShape{};
    all.init_from = "x";
    all.feedback_bias = true;
    return TrainConfigToJson(all);
  }();
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.contains(it.key()))
      throw std::invalid_argument("train config: unknown key '" + it.key() + "'");
  try {
    c.robot = j.value("robot", c.robot);
    c.gait = j.value("gait", c.gait);
    c.variant = j.value("variant", c.variant);
    c.foot_space = j.value("foot_space", c.foot_space);
    ParseFootSpace(c.foot_space);  // throws, naming the allowed values
    c.seed = j.value("seed", c.seed);
    c.iterations = j.value("iterations", c.iterations);
    c.threads = j.value("threads", c.threads);
    if (j.contains("ars")) {
      const auto& a = j["ars"];
      c.ars.num_directions = a.value("num_directions", c.ars.num_directions);
      c.ars.top_directions = a.value("top_directions", c.ars.top_directions);
      c.ars.step_size = a.value("step_size", c.ars.step_size);
      c.ars.noise_std = a.value("noise_std", c.ars.noise_std);
    }
    if (j.contains("reward")) c.reward = RewardConfigFromJson(j["reward"]);
    c.rollout_s = j.value("rollout_s", c.rollout_s);
    c.vx_min = j.value("vx_min", c.vx_min);
    c.vx_max = j.value("vx_max", c.vx_max);
    c.yaw_min = j.value("yaw_min", c.yaw_min);
    c.yaw_max = j.value("yaw_max", c.yaw_max);
    c.table_i = j.value("table_i", c.table_i);
    c.physics_dt_s = j.value("physics_dt_s", c.physics_dt_s);
    c.decimation = j.value("decimation", c.decimation);
    c.eval_every = j.value("eval_every", c.eval_every);
    c.eval_episodes = j.value("eval_episodes", c.eval_episodes);
    c.eval_s = j.value("eval_s", c.eval_s);
    c.checkpoint_every = j.value("checkpoint_every", c.checkpoint_every);
    c.obs_min_std = j.value("obs_min_std", c.obs_min_std);
    c.kp_Nm_per_rad = j.value("kp_Nm_per_rad", c.kp_Nm_per_rad);
    c.kd_Nm_s_per_rad = j.value("kd_Nm_s_per_rad", c.kd_Nm_s_per_rad);
    c.feedback_scale_rad = j.value("feedback_scale_rad", c.feedback_scale_rad);
    if (j.contains("feedback_bias")) {
      if (!j["feedback_bias"].is_boolean())
        throw std::invalid_argument("train config: feedback_bias must be true or false");
      c.feedback_bias = j["feedback_bias"].get<bool>();
    }
    if (j.contains("tg_scale")) {
      const auto v = j["tg_scale"].get<std::vector<double>>();
      if (v.size() != kNumTgParams)
        throw std::invalid_argument("train config: tg_scale must hold " +
                                    std::to_string(kNumTgParams) + " values, got " +
                                    std::to_string(v.size()));
      std::copy(v.begin(), v.end(), c.tg_scale.begin());
    }
    if (j.contains("tg_init")) {
      c.tg_init = j["tg_init"].get<std::map<std::string, double>>();
      TgParams check;
      try {
        for (const auto& [name, value] : c.tg_init) SetTgParam(&check, name, value);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("train config: tg_init: ") + e.what());
      }
    }
    if (j.contains("gait_shape")) {
      try {
        c.gait_shape = GaitShapeFromJson(j["gait_shape"]);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("train config: gait_shape: ") + e.what());
      }
    }
    if (j.contains("init_from")) {
      if (!j["init_from"].is_string() || j["init_from"].get<std::string>().empty())
        throw std::invalid_argument("train config: init_from must be a checkpoint.json path");
      c.init_from = j["init_from"].get<std::string>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("train config: ") + e.what());
  }
  ValidateArsConfig(c.ars);
  ParseGait(c.gait);
  if (!(c.rollout_s > 0)) throw std::invalid_argument("train config: rollout_s must be > 0");
  if (!(c.eval_s >= 0)) throw std::invalid_argument("train config: eval_s must be >= 0");
  if (c.iterations < 0) throw std::invalid_argument("train config: iterations must be >= 0");
  if (c.eval_every < 1 || c.checkpoint_every < 1 || c.eval_episodes < 0)
    throw std::invalid_argument("train config: eval_every, checkpoint_every >= 1");
  return c;
}

}  // namespace solobench::train

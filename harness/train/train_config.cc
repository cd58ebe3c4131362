#include "harness/train/train_config.h"

#include <stdexcept>
#include <string>

#include "harness/core/json_reader.h"
#include "harness/train/train_fields.h"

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
  if (c.gait_shape) j["gait_shape"] = policy::GaitShapeToJson(*c.gait_shape);
  if (!c.init_from.empty()) j["init_from"] = c.init_from;
  if (c.feedback_bias) j["feedback_bias"] = true;
  return j;
}

TrainConfig TrainConfigFromJson(const Json& j, const std::string& file) {
  core::JsonReader r(file);
  TrainConfig c;
  core::ReadObject(r, j, "", c);
  r.ThrowIfErrors<std::invalid_argument>();
  return c;
}

}  // namespace solobench::train

// The field visitors of the training configuration and the objects inside it: the one place that
// names their keys and the values each may take, for the core reader (core::ReadObject) to read
// them in file order and report every problem with its JSON pointer. The keys are those that
// TrainConfigToJson, RewardConfigToJson and GaitShapeToJson write, in the order they write them;
// every key is optional (missing keeps the default) except where Required says otherwise.
#pragma once

#include <algorithm>
#include <string>

#include "harness/core/json_reader.h"
#include "harness/policy/tg_fields.h"
#include "harness/train/ars.h"
#include "harness/train/reward.h"
#include "harness/train/train_config.h"

namespace solobench::train {

template <class V>
void Visit(ArsConfig& a, V& v) {
  using core::Range;
  v.Skip("method");  // the method's name, written for the file's reader
  v("num_directions", a.num_directions, Range::AtLeast(1));
  v("top_directions", a.top_directions, Range::AtLeast(1));
  v("step_size", a.step_size, Range::Positive());
  v("noise_std", a.noise_std, Range::Positive());
  v.After([&a](core::JsonReader& r, const std::string& ptr) {
    if (a.top_directions > a.num_directions)
      r.Error(core::Pointer(ptr, "top_directions"),
              "integer in [1, num_directions] (" + std::to_string(a.num_directions) + ")",
              std::to_string(a.top_directions));
  });
}

template <class V>
void Visit(RewardConfig& c, V& v) {
  v("tracking_sigma", c.tracking_sigma);
  v("tracking_filter_s", c.tracking_filter_s);
  v("w_vx", c.w_vx);
  v("w_yaw", c.w_yaw);
  v("w_slip", c.w_slip);
  v("w_clearance", c.w_clearance);
  v("clearance_target_m", c.clearance_target_m);
  v("w_action_rate", c.w_action_rate);
  v("w_gait", c.w_gait);
  v("alive", c.alive);
  v("w_pair_sync", c.w_pair_sync);
  v("w_support", c.w_support);
  v("support_min_feet", c.support_min_feet, core::Range::Closed(1, 4));
}

template <class V>
void Visit(TrainConfig& c, V& v) {
  using core::Range;
  v("robot", c.robot);
  v.OneOf("gait", c.gait,
          {ToString(policy::Gait::kTrot), ToString(policy::Gait::kLeap),
           ToString(policy::Gait::kCrawl)});
  v("variant", c.variant);
  v.OneOf("foot_space", c.foot_space,
          {ToString(policy::FootSpace::kJoint), ToString(policy::FootSpace::kCartesian)});
  v("seed", c.seed, Range::AtLeast(0));
  v("iterations", c.iterations, Range::AtLeast(0));
  v("threads", c.threads);
  v("ars", c.ars);
  v("reward", c.reward);
  v("rollout_s", c.rollout_s, Range::Positive());
  v("vx_min", c.vx_min);
  v("vx_max", c.vx_max);
  v("yaw_min", c.yaw_min);
  v("yaw_max", c.yaw_max);
  v("table_i", c.table_i);
  v("physics_dt_s", c.physics_dt_s);
  v("decimation", c.decimation);
  v("eval_every", c.eval_every, Range::AtLeast(1));
  v("eval_episodes", c.eval_episodes, Range::AtLeast(0));
  v("checkpoint_every", c.checkpoint_every, Range::AtLeast(1));
  v("obs_min_std", c.obs_min_std);
  v("kp_Nm_per_rad", c.kp_Nm_per_rad);
  v("kd_Nm_s_per_rad", c.kd_Nm_s_per_rad);
  v("feedback_scale_rad", c.feedback_scale_rad);
  v("tg_scale", c.tg_scale);
  v("eval_s", c.eval_s, Range::AtLeast(0));
  core::JsonReader& r = v.reader();
  v.Custom("tg_init", false, "an object", [&c, &r](const core::Json& j, const std::string& p) {
    r.Map(j, p, [&](const std::string& name, const core::Json& x, const std::string& xp) {
      const auto& names = policy::TgParamNames();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        r.Error(xp, "one of the tg parameters " + core::Join(names, ", "),
                "unknown key " + core::Quote(name));
      } else if (auto value = r.Number(x, xp)) {
        c.tg_init[name] = *value;
      }
    });
  });
  v("gait_shape", c.gait_shape);
  v.Custom("init_from", false, "a checkpoint.json path",
           [&c, &r](const core::Json& j, const std::string& p) {
             const bool ok = j.is_string() && !j.get<std::string>().empty();
             if (r.Is(j, p, ok, "a checkpoint.json path")) c.init_from = j.get<std::string>();
           });
  v("feedback_bias", c.feedback_bias);
}

}  // namespace solobench::train

// The training run's files: checkpoint.json (θ, normalizer, best snapshot, curve; what --resume
// and init_from read), learning_curve.csv, and the JSON forms of their parts. Every file is
// written beside its final name and renamed into place, so a killed run never leaves half a file.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/train/ars.h"
#include "harness/train/train_config.h"
#include "harness/train/trainer.h"

namespace solobench::train {

// A finite number as itself, anything else as null (and back, null as NaN).
nlohmann::ordered_json NumberOrNull(double v);
double NumberOrNan(const nlohmann::ordered_json& j);
nlohmann::ordered_json VecJson(const Eigen::VectorXd& v);
Eigen::VectorXd JsonVec(const nlohmann::ordered_json& j);

// A learning-curve row as the checkpoint's array [iteration, mean, max, std, eval reward, eval
// survival, rollouts, wall_s, rollouts/s].
nlohmann::ordered_json CurveRowJson(const CurveRow& r);
CurveRow CurveRowFromJson(const nlohmann::ordered_json& j);

// learning_curve.csv: a header and one line per row, empty cells for missing evaluations.
void WriteCurve(const std::vector<CurveRow>& curve, const std::filesystem::path& file);

// The config fields that decide the result (everything but run length, threads and
// checkpointing): a checkpoint resumes only a run with the same key.
nlohmann::ordered_json ResultKey(const TrainConfig& c);

// The parent run of config.init_from: its best snapshot's θ, and a normalizer whose mean and
// standard deviation are that snapshot's, weighted as the parent's final sample count. A parent
// trained without the feedback bias that this run trains (bias_size values) starts it at zero.
struct Parent {
  Eigen::VectorXd theta;
  RunningStat stat;
  int iteration = 0;
  double eval_reward = NAN;
};
// Throws std::invalid_argument naming the file for a missing, foreign or mismatched checkpoint.
Parent LoadParent(const TrainConfig& c, int dim, int in_dim, int bias_size);

}  // namespace solobench::train

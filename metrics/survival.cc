#include "metrics/survival.h"

namespace solobench::metrics {

double Survived(const Trajectory& trajectory) {
  return trajectory.status == core::EpisodeStatus::kSurvived ? 1.0 : 0.0;
}

double EndTime(const Trajectory& trajectory) { return trajectory.end_time_s; }

}  // namespace solobench::metrics

// Survival: did the episode reach its time limit, and when did it end.
//
// The mean of Survived over episodes is the paper's survival rate (Tables II and III). Why an
// episode ended (the termination rule, or the error message) stays in the record's `reason`.
#pragma once

#include "metrics/trajectory.h"

namespace solobench::metrics {

// 1 when the episode's status is "survived", 0 for "fell", "diverged" and "error": an episode
// that could not finish counts against the policy in every table rather than dropping out.
double Survived(const Trajectory& trajectory);

// Simulated time when the episode ended, s (the time of its last sample).
double EndTime(const Trajectory& trajectory);

}  // namespace solobench::metrics
